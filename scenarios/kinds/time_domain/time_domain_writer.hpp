#pragma once
// HDF5 layout of a `time_domain` result (the caller writes the root attributes
// and commits): /time [s], /track/s [m], /track/speed [m/s], then every
// Channel at its path (bodies/<body>/<dof>[_velocity|_acceleration],
// floor_points/<point>/<axis>_acceleration, wheelsets/<ws>/sum_y and
// wheelsets/<ws>/<left|right>/{Q, Y, y_over_q, <tread|flange>/...},
// dampers/<element>/{force, stroke, stroke_rate, states/<state>}), each with its
// `units`; /solver attributes: steps, rhs_evaluations, jacobian_evaluations,
// wall_time [s], equilibrium_iterations.

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/time_domain/time_domain_runner.hpp"

namespace raildyn::time_domain {

void write_time_domain_results(io::ResultFile& file, const TimeDomainScenario& scenario, const TimeDomainResult& result);

}  // namespace raildyn::time_domain
