#pragma once
// The `time_domain` scenario from YAML (the field list in the .cpp is its schema).


#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"

namespace raildyn::time_domain {

/// Reads every key from `root`; the vehicle is read once, `yaw_damper:` substitutes
/// one of its variants (vehicle_input.hpp). Errors are recorded in the reader.
TimeDomainScenario load_time_domain_scenario(input::Reader& root);

/// `solver:` (relative_tolerance, absolute_tolerance_factor, max_step,
/// max_steps_per_output), the same block in every kind that runs a vehicle.
void read_solver_settings(input::Reader& root, SolverSettings& solver);

}  // namespace raildyn::time_domain
