#include "common/launch/launch_plan.hpp"

namespace mf::launch {
namespace {

ProcessSpec spec(const std::string& instance, const std::string& executable, const LaunchOptions& o,
                 std::vector<std::string> extra = {}) {
  ProcessSpec p{instance, executable,
                {"--config", o.config_file, "--domain", std::to_string(o.domain_id), "--log-level", o.log_level,
                 "--instance", instance}};
  if (!o.security_dir.empty()) p.args.insert(p.args.end(), {"--security-dir", o.security_dir});
  p.args.insert(p.args.end(), extra.begin(), extra.end());
  return p;
}

}  // namespace

std::vector<ProcessSpec> launch_plan(const mf::config::Installation& inst, const LaunchOptions& o) {
  std::vector<ProcessSpec> plan;
  plan.push_back(spec("supervisor", "magfloor-supervisor", o));
  plan.push_back(spec("sim", "magfloor-sim", o));
  for (const auto& section : inst.stator().sections())
    plan.push_back(spec("amplifier/" + std::to_string(section.id()), "magfloor-amplifier", o,
                        {"--section", std::to_string(section.id())}));
  if (inst.sensors().has_camera()) plan.push_back(spec("camera-gw", "magfloor-camera-gw", o));
  if (inst.sensors().has_laser()) plan.push_back(spec("laser-gw", "magfloor-laser-gw", o));
  plan.push_back(spec("pose-fusion", "magfloor-pose-fusion", o));
  for (const auto& mover : inst.movers()) {
    const std::string id = std::to_string(mover.id());
    plan.push_back(spec("controller/" + id, "magfloor-controller", o, {"--mover", id}));
    plan.push_back(spec("planner/" + id, "magfloor-planner", o, {"--mover", id}));
  }
  return plan;
}

}  // namespace mf::launch
