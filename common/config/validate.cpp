#include "common/config/validate.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "common/config/stator_limits.hpp"

namespace mf::config {
namespace {

namespace pb = google::protobuf;
using Tree = pb::TextFormat::ParseInfoTree;

// Where a field stands in the file: its own line if present, else the line of the message that lacks it.
struct Site {
  const Tree* tree;     // may be null for messages that were not in the file
  int fallback_line;    // 1-based line of the enclosing message, 0 if none
  int fallback_column;
};

struct Context {
  const std::string& file;
  [[noreturn]] void fail(const Site& site, const pb::FieldDescriptor* field, int index, const std::string& path,
                         const std::string& message) const {
    int line = site.fallback_line;
    int column = site.fallback_column;
    if (site.tree && field) {
      const auto loc = site.tree->GetLocation(field, field->is_repeated() ? std::max(index, 0) : -1);
      if (loc.line >= 0) {
        line = loc.line + 1;
        column = loc.column + 1;
      }
    }
    throw ConfigError(file, line, column, path, message);
  }
};

std::string join(const std::string& prefix, const std::string& name) { return prefix.empty() ? name : prefix + "." + name; }

double numeric_value(const pb::Message& m, const pb::FieldDescriptor* f, int index) {
  const pb::Reflection* r = m.GetReflection();
  const bool rep = f->is_repeated();
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE: return rep ? r->GetRepeatedDouble(m, f, index) : r->GetDouble(m, f);
    case pb::FieldDescriptor::CPPTYPE_FLOAT: return rep ? r->GetRepeatedFloat(m, f, index) : r->GetFloat(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT32: return rep ? r->GetRepeatedInt32(m, f, index) : r->GetInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_INT64:
      return static_cast<double>(rep ? r->GetRepeatedInt64(m, f, index) : r->GetInt64(m, f));
    case pb::FieldDescriptor::CPPTYPE_UINT32: return rep ? r->GetRepeatedUInt32(m, f, index) : r->GetUInt32(m, f);
    case pb::FieldDescriptor::CPPTYPE_UINT64:
      return static_cast<double>(rep ? r->GetRepeatedUInt64(m, f, index) : r->GetUInt64(m, f));
    default: return 0.0;
  }
}

bool is_numeric(const pb::FieldDescriptor* f) {
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_DOUBLE:
    case pb::FieldDescriptor::CPPTYPE_FLOAT:
    case pb::FieldDescriptor::CPPTYPE_INT32:
    case pb::FieldDescriptor::CPPTYPE_INT64:
    case pb::FieldDescriptor::CPPTYPE_UINT32:
    case pb::FieldDescriptor::CPPTYPE_UINT64: return true;
    default: return false;
  }
}

std::string bound_text(double v) { return fmt::format("{:g}", v); }

void check_value(const Context& ctx, const Site& site, const pb::Message& m, const pb::FieldDescriptor* f, int index,
                 const std::string& path) {
  if (!is_numeric(f)) return;
  const pb::FieldOptions& o = f->options();
  const double v = numeric_value(m, f, index);
  const std::string unit_text = o.HasExtension(unit) ? " " + o.GetExtension(unit) : "";
  if (!std::isfinite(v)) ctx.fail(site, f, index, path, fmt::format("value {} is not a finite number", v));
  if (o.GetExtension(positive) && !(v > 0))
    ctx.fail(site, f, index, path, fmt::format("value {}{} must be greater than 0", bound_text(v), unit_text));
  if (o.HasExtension(min) && v < o.GetExtension(min))
    ctx.fail(site, f, index, path,
             fmt::format("value {}{} is below the minimum {}{}", bound_text(v), unit_text, bound_text(o.GetExtension(min)), unit_text));
  if (o.HasExtension(max) && v > o.GetExtension(max))
    ctx.fail(site, f, index, path,
             fmt::format("value {}{} is above the maximum {}{}", bound_text(v), unit_text, bound_text(o.GetExtension(max)), unit_text));
}

void check_message(const Context& ctx, const pb::Message& m, const Site& site, const std::string& prefix) {
  const pb::Descriptor* d = m.GetDescriptor();
  const pb::Reflection* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const pb::FieldDescriptor* f = d->field(i);
    const pb::FieldOptions& o = f->options();
    const std::string path = join(prefix, f->name());
    if (f->is_repeated()) {
      const int n = r->FieldSize(m, f);
      if (o.HasExtension(min_count) && n < static_cast<int>(o.GetExtension(min_count)))
        ctx.fail(site, n > 0 ? f : nullptr, 0, path,
                 fmt::format("needs at least {} entr{}, has {}", o.GetExtension(min_count),
                             o.GetExtension(min_count) == 1 ? "y" : "ies", n));
      if (o.HasExtension(max_count) && n > static_cast<int>(o.GetExtension(max_count)))
        ctx.fail(site, f, static_cast<int>(o.GetExtension(max_count)), path,
                 fmt::format("has {} entries, at most {} allowed", n, o.GetExtension(max_count)));
      for (int k = 0; k < n; ++k) {
        const std::string item = fmt::format("{}[{}]", path, k);
        if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
          const Tree* nested = site.tree ? site.tree->GetTreeForNested(f, k) : nullptr;
          int line = site.fallback_line, col = site.fallback_column;
          if (site.tree) {
            const auto loc = site.tree->GetLocation(f, k);
            if (loc.line >= 0) { line = loc.line + 1; col = loc.column + 1; }
          }
          check_message(ctx, r->GetRepeatedMessage(m, f, k), Site{nested, line, col}, item);
        } else {
          check_value(ctx, site, m, f, k, item);
        }
      }
      continue;
    }
    if (!r->HasField(m, f)) {
      if (o.GetExtension(required_field)) ctx.fail(site, nullptr, -1, path, "is required but missing");
      if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) continue;  // defaults need no check
      if (!f->has_default_value()) continue;
    }
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      const Tree* nested = site.tree ? site.tree->GetTreeForNested(f, -1) : nullptr;
      int line = site.fallback_line, col = site.fallback_column;
      if (site.tree) {
        const auto loc = site.tree->GetLocation(f, -1);
        if (loc.line >= 0) { line = loc.line + 1; col = loc.column + 1; }
      }
      check_message(ctx, r->GetMessage(m, f), Site{nested, line, col}, path);
    } else {
      check_value(ctx, site, m, f, -1, path);
    }
  }
}

// Cross-field rules that the per-field bounds cannot say.
void check_relations(const Context& ctx, const Installation& inst, const Tree& root) {
  const Site top{&root, 1, 1};
  const auto* stator_f = Installation::descriptor()->FindFieldByName("stator");
  const Tree* stator_tree = root.GetTreeForNested(stator_f, -1);
  const Site stator_site{stator_tree, 1, 1};
  const auto* sections_f = Stator::descriptor()->FindFieldByName("sections");
  const auto& stator = inst.stator();

  std::set<uint32_t> supply_ids;
  for (const auto& s : stator.power_supplies()) supply_ids.insert(s.id());
  std::set<uint32_t> section_ids;
  for (int k = 0; k < stator.sections_size(); ++k) {
    const Section& s = stator.sections(k);
    const std::string path = fmt::format("stator.sections[{}]", k);
    const Tree* t = stator_tree ? stator_tree->GetTreeForNested(sections_f, k) : nullptr;
    const Site site{t, 1, 1};
    auto fail_here = [&](const char* field, const std::string& msg) {
      const auto* fd = Section::descriptor()->FindFieldByName(field);
      if (t && fd && t->GetLocation(fd, -1).line >= 0) ctx.fail(site, fd, -1, path + "." + field, msg);
      ctx.fail(stator_site, sections_f, k, path, msg);
    };
    if (!section_ids.insert(s.id()).second) fail_here("id", fmt::format("section id {} is used twice", s.id()));
    const uint32_t coils = s.rows() * s.cols();
    if (coils > kMaxCoilsPerSection)
      fail_here("rows", fmt::format("section has {} coils ({} x {}); at most {} fit one section's DDS sample, "
                                    "split it into more sections", coils, s.rows(), s.cols(), kMaxCoilsPerSection));
    if (s.placement_case() == Section::PLACEMENT_NOT_SET)
      fail_here("id", "section has no coil placement: give one of grid, corners or measured");
    if (s.has_measured() && static_cast<uint32_t>(s.measured().coil_size()) != coils)
      fail_here("measured", fmt::format("measured lists {} coils but the section has rows x cols = {}",
                                        s.measured().coil_size(), coils));
    if (!supply_ids.count(s.power_supply()))
      fail_here("power_supply", fmt::format("power supply {} is not among stator.power_supplies", s.power_supply()));
  }
  const auto& coil = stator.coil();
  if (coil.inner_width_m() >= coil.outer_width_m())
    ctx.fail(stator_site, nullptr, -1, "stator.coil.inner_width_m",
             fmt::format("inner width {:g} m must be smaller than the outer width {:g} m", coil.inner_width_m(),
                         coil.outer_width_m()));

  std::set<uint32_t> mover_ids;
  std::set<std::string> mover_names;
  const auto* movers_f = Installation::descriptor()->FindFieldByName("movers");
  for (int k = 0; k < inst.movers_size(); ++k) {
    const auto& m = inst.movers(k);
    if (!mover_ids.insert(m.id()).second)
      ctx.fail(top, movers_f, k, fmt::format("movers[{}].id", k), fmt::format("mover id {} is used twice", m.id()));
    if (!mover_names.insert(m.name()).second)
      ctx.fail(top, movers_f, k, fmt::format("movers[{}].name", k), fmt::format("mover name '{}' is used twice", m.name()));
    if (m.name().empty() || m.name().size() > 24)
      ctx.fail(top, movers_f, k, fmt::format("movers[{}].name", k),
               "name must be 1 to 24 characters (the Vicon object name field is 24 bytes)");
  }
  if (!inst.sensors().has_camera() && !inst.sensors().has_laser())
    ctx.fail(top, Installation::descriptor()->FindFieldByName("sensors"), -1, "sensors",
             "an installation needs a camera system or a laser system");
  if (inst.sensors().has_camera() && inst.sensors().has_laser() &&
      inst.sensors().camera().port() == inst.sensors().laser().port())
    ctx.fail(top, Installation::descriptor()->FindFieldByName("sensors"), -1, "sensors.laser.port",
             "camera and laser gateways cannot share a UDP port");
  const auto& safety = inst.controller().safety();
  if (safety.model_cz_min_m() >= safety.model_cz_max_m())
    ctx.fail(top, Installation::descriptor()->FindFieldByName("controller"), -1, "controller.safety.model_cz_min_m",
             "model_cz_min_m must be below model_cz_max_m");
  if (inst.sensors().has_laser()) {
    for (int k = 0; k < inst.sensors().laser().heads_size(); ++k) {
      const auto& d = inst.sensors().laser().heads(k).direction_in_frame();
      const double n = std::sqrt(d.x_m() * d.x_m() + d.y_m() * d.y_m() + d.z_m() * d.z_m());
      if (std::abs(n - 1.0) > 1e-6)
        ctx.fail(top, Installation::descriptor()->FindFieldByName("sensors"), -1,
                 fmt::format("sensors.laser.heads[{}].direction_in_frame", k),
                 fmt::format("beam direction must be a unit vector (its length is {:g})", n));
    }
  }
}

}  // namespace

void validate_installation(const Installation& installation, const Tree& where, const std::string& file_label) {
  const Context ctx{file_label};
  check_message(ctx, installation, Site{&where, 1, 1}, "");
  check_relations(ctx, installation, where);
}

}  // namespace mf::config
