#pragma once
// One speed of an `eigen` scenario: the small-signal vehicle (small_signal.hpp)
// at its static equilibrium on tangent track, linearized (modal_analysis.hpp),
// with the equivalent yaw dampers iterated to the frequency of the hunting mode
// (ModalAnalysis::hunting: the least stable oscillatory running-gear mode).

#include <vector>

#include "scenarios/kinds/eigen/eigen_settings.hpp"
#include "scenarios/kinds/eigen/modal_analysis.hpp"
#include "scenarios/kinds/eigen/small_signal.hpp"
#include "vehicle/vehicle_params.hpp"

namespace raildyn::vehicle {
class ContactTableStore;  // wheelrail/contact_table_store.hpp
}  // namespace raildyn::vehicle

namespace raildyn::eigen {

struct SpeedAnalysis {
  double speed = 0.0;  ///< V [m/s]
  ModalAnalysis modal;
  /// Equivalent linearization only (empty without nonlinear yaw dampers or with zero_amplitude).
  std::vector<EquivalentDamper> equivalents;
  double equivalent_frequency = 0.0;  ///< frequency the equivalents were fitted at [Hz]
  int iterations = 0;                 ///< frequency iterations made
  bool converged = true;              ///< the frequency settled within the tolerance
};

/// Whether `params` has a yaw damper that is not a linear Maxwell element.
bool has_nonlinear_yaw_damper(const vehicle::VehicleParams& params);

/// `params` as given by the user (small_signal_params is applied here); the models
/// take their contact tables from `tables` (the run's store). Throws
/// std::invalid_argument for bad parameters or a speed below 1 m/s with free
/// wheelsets, std::runtime_error if the equilibrium or a rig test fails, or the
/// model has no oscillatory mode when an equivalent frequency is needed.
SpeedAnalysis analyse_speed(const vehicle::VehicleParams& params, double speed, const LinearizationSettings& settings,
                            vehicle::ContactTableStore& tables);

}  // namespace raildyn::eigen
