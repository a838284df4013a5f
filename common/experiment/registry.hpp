#pragma once
// The experiment functions behind experiment_list(); each fills its Lab's result.
#include "common/experiment/lab.hpp"

namespace mf::experiment {

void precision(Lab& lab);
void latency(Lab& lab);
void step_x(Lab& lab);
void step_z(Lab& lab);
void step_yaw(Lab& lab);
void square(Lab& lab);
void xramp(Lab& lab);
void rectangle(Lab& lab);
void yaw_spin(Lab& lab);
void circle(Lab& lab);
void figure_eight(Lab& lab);
void max_speed(Lab& lab);
void estimator(Lab& lab);
void ilc(Lab& lab);

}  // namespace mf::experiment
