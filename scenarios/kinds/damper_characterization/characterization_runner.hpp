#pragma once
// Runs the characterization tests of one damper on the simulated bench
// (rig::simulate_rig_case) and reduces them to the peak force–velocity
// characteristic and the first-harmonic dynamic stiffness and damping.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "damper/force_element.hpp"
#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/damper_characterization/characterization_scenario.hpp"
#include "scenarios/kinds/damper_rig/rig_runner.hpp"

namespace raildyn::characterization {

/// One point of the peak force–velocity characteristic (one sine test).
struct CharacteristicPoint {
  double amplitude;      ///< X [m]
  double frequency;      ///< f [Hz]
  double peak_velocity;  ///< nominal v̂ = 2π f X [m/s]
  double rebound_force;      ///< peak force, max F over the evaluated period [N]
  double compression_force;  ///< −min F, a magnitude [N]
  /// |ẋ| at the instant of the rebound (compression) peak force [m/s]. There Ḟ = 0,
  /// so a series spring carries no rate: the dashpot moves at ẋ and the peak force
  /// is the dashpot law at this velocity, F = f(ẋ), whatever k_s.
  double rebound_velocity;
  double compression_velocity;
};

/// One small-amplitude test: first harmonic of F against x = X sin(ωt).
struct DynamicPoint {
  double amplitude;          ///< X [m]
  double frequency;          ///< f [Hz]
  double dynamic_stiffness;  ///< k′ [N/m]
  double dynamic_damping;    ///< c′ [N·s/m]; K* = k′ + iωc′
};

/// Re(1/K*) = k′ / (k′² + ω² c′²): the in-phase compliance [m/N], 1/k_s for a Maxwell element.
double in_phase_compliance(const DynamicPoint& point);

enum class TestKind { characteristic, dynamic };

/// One test as run: its motion, evaluated window, time histories and rig summary.
struct TestOutcome {
  TestKind kind;
  rig::RigCase spec;  ///< sine; name "fv_<X>mm_<v>mmps" (characteristic) or "sine_<X>mm_<f>Hz" (dynamic)
  rig::EvaluationWindow window;
  rig::RigCaseResult result;
  std::optional<rig::CaseSummary> summary;  ///< empty if the test failed
};

struct CharacterizationResult {
  std::string damper;  ///< the damper's name in the scenario
  std::vector<damper::SignalInfo> signals;
  std::vector<damper::StateInfo> states;
  std::vector<CharacteristicPoint> characteristic;  ///< in plan order, amplitude-major
  std::vector<DynamicPoint> dynamic;                ///< in plan order, amplitude-major
  std::vector<TestOutcome> tests;                   ///< characteristic tests first
  sim::IntegratorStats stats;                       ///< summed over the tests
  std::optional<rig::RigFailure> failure;           ///< the first failed test stops the run
  std::string failed_test;                          ///< its name, when failure is set
};

/// Called before each test: (damper name, test name, index of the test, tests per damper).
using Progress = std::function<void(const std::string&, const std::string&, std::size_t, std::size_t)>;

/// Runs every test of `plan` on `element` (any damper model). Never throws for
/// a solver failure: it is returned in `failure`.
CharacterizationResult characterize(const damper::ForceElement& element, const std::string& name,
                                    const TestPlan& plan, const rig::RigSolverSettings& solver,
                                    const Progress& progress = {});

/// Makes the damper model of a parameter set (e.g. rig::make_damper).
using DamperFactory = std::function<std::unique_ptr<damper::ForceElement>(const rig::NamedDamper&)>;

/// Characterizes every damper of the scenario, in order, stopping after a failed
/// one. Throws std::invalid_argument for parameters a model rejects.
std::vector<CharacterizationResult> run_characterization(const CharacterizationScenario& scenario,
                                                         const DamperFactory& make_damper,
                                                         const Progress& progress = {});

/// Writes, per damper, /cases/<damper>/<test>/... and /summary/<damper>/... as the
/// damper_rig kind does, and /characterization/<damper>/characteristic/<column> and
/// /characterization/<damper>/dynamic/<column> (the caller writes the root
/// attributes and commits the file).
void write_characterization_results(io::ResultFile& file, const std::vector<CharacterizationResult>& results);

}  // namespace raildyn::characterization
