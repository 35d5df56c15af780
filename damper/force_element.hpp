#pragma once
// The one interface every damper model offers to a rig or a vehicle: given
// time, the stroke kinematics and the element's slice of the state vector,
// return the force and the state derivatives. No hidden mutable state: the
// same inputs always give the same outputs, so an integrator may call it in
// any order (finite-difference Jacobians, step retries).

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace raildyn::damper {

/// What a state measures, so the integrator can choose an absolute tolerance
/// per kind (a fluid mass of 0.3 kg and a position of 1e-3 m need different ones).
enum class StateKind { fluid_mass, pressure, gas_volume, position, velocity, force, temperature };

/// The SI unit of a state kind, as written in result files ("kg", "Pa", "m^3", ...).
constexpr const char* state_unit(StateKind kind) {
  switch (kind) {
    case StateKind::fluid_mass: return "kg";
    case StateKind::pressure: return "Pa";
    case StateKind::gas_volume: return "m^3";
    case StateKind::position: return "m";
    case StateKind::velocity: return "m/s";
    case StateKind::force: return "N";
    case StateKind::temperature: return "K";
  }
  return "1";
}

/// One element state: its name, kind and typical magnitude in SI units
/// (the integrator scales its absolute tolerance by this magnitude).
struct StateInfo {
  std::string name;
  StateKind kind;
  double typical_magnitude;  ///< [unit of the state] > 0
};

/// One reported signal: name and SI unit string (written as the HDF5 `units` attribute).
struct SignalInfo {
  std::string name;
  std::string unit;
};

/// Relative kinematics of the element's two mounting points along its line.
struct StrokeInput {
  double time;         ///< [s]
  double stroke;       ///< mounting-point elongation from mid-stroke [m], > 0 in extension
  double stroke_rate;  ///< d(stroke)/dt [m/s]
};

/// Result of one evaluation.
struct ElementOutput {
  double force = 0.0;  ///< axial force [N], tension positive
  /// False when the states are outside the model's domain (e.g. a fluid mass
  /// driven below zero by a trial step): the integrator must retry with a
  /// smaller step. Derivatives are then unspecified but finite.
  bool valid = true;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;

  /// Number of internal states; fixed for the element's lifetime.
  std::size_t num_states() const { return state_info().size(); }
  /// Description of each state, in the order of the element's slice of z.
  virtual std::vector<StateInfo> state_info() const = 0;
  /// Initial (assembled, at rest, mid-stroke) values of the states.
  virtual void initial_state(std::span<double> z) const = 0;

  /// Force and state derivatives. `z` and `z_dot` have num_states() entries.
  /// `signals`, if not empty, has signal_info().size() entries and receives
  /// the reported signals of this evaluation (same order as signal_info()).
  virtual ElementOutput evaluate(const StrokeInput& input, std::span<const double> z,
                                 std::span<double> z_dot,
                                 std::span<double> signals = {}) const = 0;

  /// Names and units of the signals evaluate() can report.
  virtual std::vector<SignalInfo> signal_info() const = 0;

  /// Why evaluate() would return valid = false for these states, in words a
  /// user can act on (e.g. "rebound-chamber absolute pressure -3.2 bar with
  /// air release off"); empty when the states are valid. Used for the
  /// solver-failure report, never in the hot path.
  virtual std::string domain_error(const StrokeInput& input, std::span<const double> z) const = 0;

  /// The fluid mass [kg] the element's equations conserve (ż keeps it constant to
  /// round-off) at states `z` and mounting stroke `stroke` [m]; empty when the element
  /// conserves none. With a conserved mass the states at rest are not an isolated root
  /// of ż = 0 but a family indexed by the mass: a static equilibrium takes them from
  /// rest_state() instead of solving for them, and a linearization reports the mass's
  /// gradient. Default: none (the Maxwell damper).
  virtual std::optional<double> conserved_fluid_mass(std::span<const double> /*z*/, double /*stroke*/) const {
    return std::nullopt;
  }
  /// Sets `z` to the states at rest (stroke rate 0) at mounting stroke `stroke` [m]
  /// holding the conserved fluid mass `fluid_mass` [kg] (ignored by an element that
  /// conserves none); states the rest leaves free (a temperature) keep their value in
  /// `z`. Throws std::runtime_error when no rest state holds that mass. Default: every
  /// state 0 (the Maxwell damper: no series-spring force at rest).
  virtual void rest_state(double /*stroke*/, double /*fluid_mass*/, std::span<double> z) const {
    std::fill(z.begin(), z.end(), 0.0);
  }
};

}  // namespace raildyn::damper
