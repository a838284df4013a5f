// The installation loader: the committed files load; each kind of mistake gets one error naming file, line, field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/config/field_path.hpp"
#include "common/config/loader.hpp"

namespace mf::config {
namespace {

const std::filesystem::path kConfigDir = std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / "deploy" / "config";

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 1-based line and column of the first occurrence of `needle`.
std::pair<int, int> position_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < at; ++i)
    if (text[i] == '\n') { ++line; line_start = i + 1; }
  return {line, static_cast<int>(at - line_start) + 1};
}

// The prototype file with `from` replaced by `to`, written to a temporary file.
struct Broken {
  std::filesystem::path file;
  std::string text;
  Broken(const std::string& name, const std::string& from, const std::string& to) {
    text = read(kConfigDir / "prototype64-camera.textproto");
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    file = std::filesystem::temp_directory_path() / ("mf_config_test_" + name + ".textproto");
    std::ofstream(file) << text;
  }
  ~Broken() { std::filesystem::remove(file); }
  std::string error() const {
    try {
      load_installation_file(file);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(loaded without error)";
  }
  std::string at(const std::string& needle) const {
    const auto [line, column] = position_of(text, needle);
    return file.string() + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

TEST(ConfigLoader, CommittedInstallationsLoad) {
  for (const char* name : {"prototype64-camera", "prototype64-laser", "magfloor-camera"}) {
    const Installation inst = load_installation_file(find_installation(name, {kConfigDir}));
    EXPECT_EQ(inst.name(), name);
  }
}

TEST(ConfigLoader, PrototypeCarriesTheThesisValues) {
  const Installation inst = load_installation_file(kConfigDir / "prototype64-camera.textproto");
  ASSERT_EQ(inst.stator().sections_size(), 1);
  EXPECT_EQ(inst.stator().sections(0).rows() * inst.stator().sections(0).cols(), 64u);
  EXPECT_DOUBLE_EQ(inst.stator().sections(0).grid().pitch_x_m(), 0.0762);
  EXPECT_DOUBLE_EQ(inst.movers(0).mass_kg(), 6.6);
  EXPECT_DOUBLE_EQ(inst.controller().gains().kp().x(), 10000);   // Table 4.1
  EXPECT_DOUBLE_EQ(inst.controller().gains().kd().gamma(), 6.5);
  EXPECT_DOUBLE_EQ(inst.controller().allocation().current_limit_a(), 9);   // default-equal, §4.3.1
  EXPECT_DOUBLE_EQ(inst.amplifier().ticks_per_a(), 1496);
}

TEST(ConfigLoader, MagFloorHas768CoilsInEightSections) {
  const Installation inst = load_installation_file(kConfigDir / "magfloor-camera.textproto");
  ASSERT_EQ(inst.stator().sections_size(), 8);
  uint32_t coils = 0;
  for (const auto& s : inst.stator().sections()) coils += s.rows() * s.cols();
  EXPECT_EQ(coils, 768u);
  EXPECT_DOUBLE_EQ(inst.controller().gains().ki().x(), 35000);
  EXPECT_DOUBLE_EQ(inst.controller().derivative().filter_time_constant_s(), 0.004);
  EXPECT_EQ(inst.stator().power_supplies_size(), 4);
}

TEST(ConfigLoader, DefaultsAreTheThesisValues) {
  const Controller c;
  EXPECT_DOUBLE_EQ(c.fz_bias_n(), 62);
  EXPECT_EQ(c.safety().stale_frames(), 5u);
  EXPECT_DOUBLE_EQ(c.safety().max_xy_error_m(), 0.025);
  EXPECT_EQ(c.allocation().max_saturated_coils(), 8u);
  EXPECT_EQ(c.estimator().delay_steps(), 7u);
}

TEST(ConfigErrors, UnknownFieldNamesFileLineAndField) {
  const Broken b("unknown", "fz_bias_n: 62", "fz_bias: 62");
  EXPECT_EQ(b.error(), b.at("fz_bias: 62") + ": field 'controller.fz_bias': unknown field 'fz_bias' (not in mf.config.Controller)");
}

TEST(ConfigErrors, WrongTypeNamesTheField) {
  const Broken b("wrongtype", "rows: 8 cols: 8", "rows: eight cols: 8");
  const auto [line, column] = position_of(b.text, "rows: eight");
  EXPECT_EQ(b.error(), b.file.string() + ":" + std::to_string(line) + ":" + std::to_string(column + 6) +
                           ": field 'stator.sections[0].rows': wrong type: expected integer, got eight");
}

TEST(ConfigErrors, NegativeMassIsOutOfRange) {
  const Broken b("mass", "mass_kg: 6.6", "mass_kg: -6.6");
  EXPECT_EQ(b.error(), b.at("mass_kg: -6.6") + ": field 'movers[0].mass_kg': value -6.6 kg must be greater than 0");
}

TEST(ConfigErrors, SectionWithNoCoils) {
  const Broken b("nocoils", "rows: 8 cols: 8", "rows: 0 cols: 8");
  EXPECT_EQ(b.error(), b.at("rows: 0") + ": field 'stator.sections[0].rows': value 0 is below the minimum 1");
}

TEST(ConfigErrors, ValueAboveMaximumCarriesItsUnit) {
  const Broken b("limit", "current_limit_a: 9", "current_limit_a: 12");
  EXPECT_EQ(b.error(), b.at("current_limit_a: 12") +
                           ": field 'controller.allocation.current_limit_a': value 12 A is above the maximum 10 A");
}

TEST(ConfigErrors, NotANumberIsRefused) {
  const Broken b("nan", "fz_bias_n: 62", "fz_bias_n: nan");
  EXPECT_EQ(b.error(), b.at("fz_bias_n: nan") + ": field 'controller.fz_bias_n': value nan is not a finite number");
}

TEST(ConfigErrors, MissingRequiredFieldNamesTheEnclosingMessage) {
  const Broken b("required", "id: 0 name: \"mover0\" mass_kg: 6.6", "id: 0 name: \"mover0\"");
  EXPECT_EQ(b.error(), b.at("movers {") + ": field 'movers[0].mass_kg': is required but missing");
}

TEST(ConfigErrors, DuplicateSectionId) {
  const Broken b("dupsection", "  power_supplies {",
                 "  sections { id: 0 rows: 1 cols: 1 grid { origin { x_m: 1 y_m: 0 z_m: 0 } } }\n  power_supplies {");
  EXPECT_EQ(b.error(), b.at("sections { id: 0 rows: 1") .substr(0, b.at("sections { id: 0 rows: 1").rfind(':')) + ":" +
                           std::to_string(position_of(b.text, "id: 0 rows: 1 cols: 1").second) +
                           ": field 'stator.sections[1].id': section id 0 is used twice");
}

TEST(ConfigErrors, SectionTooLargeForOneSample) {
  const Broken b("toolarge", "rows: 8 cols: 8", "rows: 12 cols: 12");
  EXPECT_EQ(b.error(), b.at("rows: 12") + ": field 'stator.sections[0].rows': section has 144 coils (12 x 12); at most "
                                          "128 fit one section's DDS sample, split it into more sections");
}

TEST(ConfigErrors, SyntaxErrorNamesTheLine) {
  const Broken b("syntax", "turns: 972 }", "turns: 972");
  const std::string e = b.error();
  EXPECT_NE(e.find(b.file.string() + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("field 'stator"), std::string::npos) << e;
}

TEST(ConfigErrors, UnreadableFile) {
  try {
    load_installation_file("/nonexistent/x.textproto");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.textproto: cannot be read (missing or not permitted)");
  }
}

TEST(ConfigErrors, UnknownInstallationName) {
  try {
    find_installation("prototype65", {kConfigDir});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "prototype65: no such installation (searched " + kConfigDir.string() + ")");
  }
}

TEST(FieldPath, FindsRepeatedIndicesAndNesting) {
  const std::string text = "stator {\n  sections { id: 0 }\n  sections {\n    id: 1 rows: x\n  }\n}\n";
  EXPECT_EQ(field_path_at(text, Installation::descriptor(), 4, 19), "stator.sections[1].rows");
  EXPECT_EQ(field_path_at(text, Installation::descriptor(), 2, 18), "stator.sections[0].id");
}

}  // namespace
}  // namespace mf::config

#include <cmath>

#include "common/config/parameters.hpp"

namespace mf::config {
namespace {

TEST(Parameters, SetsAValueWithinItsBounds) {
  Installation inst = load_installation_file(kConfigDir / "prototype64-camera.textproto");
  EXPECT_EQ(set_parameter(inst, "planner.max_speed_m_per_s", 0.5), "");
  EXPECT_DOUBLE_EQ(inst.planner().max_speed_m_per_s(), 0.5);
  EXPECT_EQ(set_parameter(inst, "planner.ilc.kp.x", 2000), "");
  EXPECT_DOUBLE_EQ(inst.planner().ilc().kp().x(), 2000);
}

TEST(Parameters, GetsAValueWithItsUnitAndBounds) {
  Installation inst = load_installation_file(kConfigDir / "prototype64-camera.textproto");
  std::string text;
  EXPECT_EQ(get_parameter(inst, "planner.max_speed_m_per_s", text), "");
  EXPECT_EQ(text, "planner.max_speed_m_per_s = 0.3 m/s (max 5 m/s, above 0, default 0.3 m/s)");
  ASSERT_EQ(set_parameter(inst, "planner.max_speed_m_per_s", 0.5), "");
  EXPECT_EQ(get_parameter(inst, "planner.max_speed_m_per_s", text), "");
  EXPECT_EQ(text.rfind("planner.max_speed_m_per_s = 0.5 m/s", 0), 0u) << text;
  EXPECT_EQ(get_parameter(inst, "controller.gains.kp.z", text), "");
  EXPECT_EQ(text.rfind("controller.gains.kp.z = 11000", 0), 0u) << text;
  EXPECT_EQ(get_parameter(inst, "planner.max_sped", text), "no parameter 'planner.max_sped' in the installation schema");
}

TEST(Parameters, RefusesWithTheReasonAndLeavesTheInstallationAlone) {
  Installation inst = load_installation_file(kConfigDir / "prototype64-camera.textproto");
  EXPECT_EQ(set_parameter(inst, "planner.max_speed_m_per_s", 9),
            "field 'planner.max_speed_m_per_s': value 9 m/s is above the maximum 5 m/s");
  EXPECT_DOUBLE_EQ(inst.planner().max_speed_m_per_s(), 0.3);
  EXPECT_EQ(set_parameter(inst, "planner.max_sped", 1), "no parameter 'planner.max_sped' in the installation schema");
  EXPECT_EQ(set_parameter(inst, "planner", 1), "'planner' is a group of parameters, not one");
  EXPECT_EQ(set_parameter(inst, "planner.max_step_m", std::nan("")), "'planner.max_step_m': value is not a finite number");
  EXPECT_EQ(set_parameter(inst, "planner.acceleration_m_per_s2", -1),
            "field 'planner.acceleration_m_per_s2': value -1 m/s^2 must be greater than 0");
}

}  // namespace
}  // namespace mf::config
