#pragma once
// A number with its unit as an operator types it ("10mm", "90deg", "200mm/s", "5N"), in SI. One table for every
// command that takes quantities: the planner's goals and shapes, the plant simulator's faults. DDS-free.
#include <string>

namespace mf::config {

enum class Dim { kLength, kAngle, kSpeed, kAngularSpeed, kAcceleration, kForce, kTorque, kCount };

// "a length (m, mm, um)": what an error says a value must be.
const char* dim_name(Dim d);

// `text` ("10mm") as `dim` in SI into `out`. Empty when it parsed; else what is wrong, quoting `token` (what the
// operator typed, e.g. "x=10") and naming `subject` (e.g. "x"): "'x=10': give a unit, x is a length (m, mm, um)".
// `unit_required` false takes a bare number as SI (the sim's fault arguments always did).
std::string parse_quantity(const std::string& text, Dim dim, const std::string& token, const std::string& subject,
                           double& out, bool unit_required = true);

}  // namespace mf::config
