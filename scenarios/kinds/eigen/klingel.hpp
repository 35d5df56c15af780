#pragma once
// Klingel's kinematic frequencies, the yardstick of a hunting frequency: a free
// conical wheelset rolling at V oscillates at f = V/(2π) √(λ/(b r0)), a rigid bogie
// of semi-wheelbase a at f = V/(2π) √(λ/(b r0 (1 + a²/b²))) (Klingel 1883; e.g.
// Wickens, Fundamentals of Rail Vehicle Dynamics, 2003, ch. 2). λ is the centred
// slope of Δr/2 from the contact tables, b the centred contact point's lateral
// position, r0 the centred rolling radius. The linear critical speed's mode is
// reported against them.

#include <optional>

#include "vehicle/vehicle_model.hpp"

namespace raildyn::eigen {

struct KlingelFrequencies {
  double conicity = 0.0;               ///< λ [-]
  double rolling_radius = 0.0;         ///< r0 [m]
  double contact_semi_spacing = 0.0;   ///< b [m]
  double wheelset = 0.0;               ///< free wheelset [Hz]
  std::optional<double> semi_wheelbase;  ///< a [m]: half the x distance of the first two wheelsets
  std::optional<double> bogie;           ///< rigid bogie of that wheelbase [Hz]
};

/// At speed V [m/s] for the model's contact tables; empty for a model without
/// wheelsets or a zero conicity.
std::optional<KlingelFrequencies> klingel_frequencies(const vehicle::VehicleModel& model, double speed);

}  // namespace raildyn::eigen
