#pragma once
// HDF5 layout of a `curving` result (the caller writes the root attributes and
// commits): the run as time_domain_writer.hpp writes it (/time, /track, bodies/,
// wheelsets/, dampers/), plus wheelsets/<ws>/sum_y_2m [N] (2 m sliding mean) and
// /safety: attributes speed [m/s], cant_deficiency [m], unbalanced_acceleration
// [m/s²], radius [m], cant [m], turn, flange_angle [rad], nadal_friction,
// nadal_limit, prudhomme_alpha, prudhomme_limit [N], section_from, section_to,
// arc_begin, arc_end [m] (s of T's origin), steady_state_iterations; per wheel (row
// names in `wheel`, "ws1/left" ...) static_load, q_, y_, y_over_q_, wear_number_
// {quasi_static, steady_state}, max_y_over_q, max_q, max_delta_q_over_q,
// max_wear_number; per wheelset (`wheelset`) static_axle_load, sum_y_quasi_static,
// sum_y_steady_state, max_sum_y_2m.

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/curving/curving_runner.hpp"

namespace raildyn::curving {

void write_curving_results(io::ResultFile& file, const CurvingScenario& scenario, const CurvingResult& result);

}  // namespace raildyn::curving
