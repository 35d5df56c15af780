#pragma once
// `raildyn run` for each scenario kind; each returns its exit code.

#include <filesystem>
#include <optional>
#include <string>

#include "scenarios/kinds/damper_characterization/characterization_scenario.hpp"
#include "scenarios/kinds/damper_comparison/comparison_scenario.hpp"
#include "scenarios/kinds/damper_rig/rig_scenario.hpp"
#include "scenarios/kinds/eigen/eigen_scenario.hpp"
#include "scenarios/cli/run_support.hpp"
#include "scenarios/kinds/stability/stability_runner.hpp"
#include "scenarios/kinds/stability/stability_scenario.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_scenario.hpp"
#include "scenarios/kinds/time_domain/time_domain_scenario.hpp"
#include "scenarios/kinds/curving/curving_scenario.hpp"
#include "scenarios/kinds/ride/ride_scenario.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace raildyn::cli {

int run_damper_rig(const LoadedScenario& loaded, const rig::RigScenario& scenario,
                   const std::filesystem::path& output, bool json);

/// Also writes each fitted Maxwell element as a damper file: to `fit_output`
/// when given (a .yaml path for one damper, else a folder), else beside `output`
/// as <output stem>_<damper>_maxwell.yaml.
int run_damper_characterization(const LoadedScenario& loaded, const characterization::CharacterizationScenario& scenario,
                                const std::filesystem::path& output, bool json,
                                const std::optional<std::filesystem::path>& fit_output);

int run_damper_comparison(const LoadedScenario& loaded, const comparison::ComparisonScenario& scenario,
                          const std::filesystem::path& output, bool json);

/// Linearized vehicles at a list of speeds and the linear critical speed.
int run_eigen(const LoadedScenario& loaded, const eigen::EigenScenario& scenario, const std::filesystem::path& output,
              bool json);

/// The vehicle on its track over the duration, sampled at the fixed rate.
int run_time_domain(const LoadedScenario& loaded, const time_domain::TimeDomainScenario& scenario,
                    const std::filesystem::path& output, bool json);

/// The vehicle through a canted curve: EN 14363 running-safety quantities per wheel.
int run_curving(const LoadedScenario& loaded, const curving::CurvingScenario& scenario,
                const std::filesystem::path& output, bool json);

/// Ride comfort (Sperling, EN 12299) of the carbody floor per speed and yaw-damper variant.
int run_ride(const LoadedScenario& loaded, const ride::RideScenario& scenario, const std::filesystem::path& output,
             bool json);

/// Nonlinear critical speed by the ramp method and the bifurcation diagram of one vehicle.
int run_stability(const LoadedScenario& loaded, const stability::StabilityScenario& scenario,
                  const std::filesystem::path& output, bool json);

/// Every case of the sweep not finished before, `jobs` at once, then the sweep's table.
int run_sweep(const LoadedScenario& loaded, const sweep::SweepScenario& scenario, const std::filesystem::path& output,
              bool json, int jobs);

/// Each yaw-damper variant's nonlinear and linear critical speeds, limit cycles and EN 14363 margins side by side.
int run_hunting_comparison(const LoadedScenario& loaded, const hunting_comparison::HuntingComparisonScenario& scenario,
                           const std::filesystem::path& output, bool json);

/// A study's failure as reported; `prefix` names the vehicle variant ("" for one vehicle).
std::optional<FailureReport> study_failure_report(const std::optional<stability::StudyFailure>& failure,
                                                  const std::string& prefix);

/// Builds the vehicle model once: parameters it rejects are bad input, reported
/// before anything runs. Returns false (after printing) on error.
bool vehicle_is_valid(const LoadedScenario& loaded, const vehicle::VehicleParams& params, const std::string& name);

/// A contact setup (`kind: contact`): the tables and conicities of `raildyn contact`.
int run_contact_setup(const LoadedScenario& loaded, const contact::ContactSetup& setup,
                      const std::filesystem::path& output, bool json);

}  // namespace raildyn::cli
