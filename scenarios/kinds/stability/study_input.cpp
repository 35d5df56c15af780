#include "scenarios/kinds/stability/study_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "scenarios/input/vehicle_loader.hpp"
#include "scenarios/kinds/time_domain/time_domain_loader.hpp"
#include "scenarios/kinds/stability/stability_runner.hpp"

namespace raildyn::stability {

namespace {

using input::Check;
using input::Kind;

}  // namespace

vehicle::VehicleParams read_study_vehicle(input::Reader& root) {
  (void)root.add_overrides("vehicle_overrides", "vehicle");  // before `vehicle:` is read
  input::Reader vr = root.component("vehicle");
  vehicle::VehicleParams p;
  input::read_vehicle(vr, p);
  return p;
}

std::optional<RampSettings> read_ramp(input::Reader& root, const vehicle::VehicleParams& vehicle) {
  if (!root.has("ramp")) return std::nullopt;
  input::Reader r = root.child("ramp");
  RampSettings s;
  r.field("initial_speed", s.initial_speed, Kind::velocity, Check::positive());
  r.field("final_speed", s.final_speed, Kind::velocity, Check::at_least(vehicle::kMinRollingSpeed));
  r.field("deceleration", s.deceleration, Kind::acceleration, Check::positive());
  r.optional("lateral_disturbance", s.lateral_disturbance, Kind::length);
  r.optional("threshold", s.threshold, Kind::length, Check::positive());
  r.choice("criterion", s.criterion,
           std::array{input::Choice<RampCriterion>{"threshold", RampCriterion::threshold},
                      input::Choice<RampCriterion>{"growth_rate", RampCriterion::growth_rate}});
  r.optional("settling_time", s.settling_time, Kind::time, Check::non_negative());
  r.optional("growth_window_periods", s.growth_window_periods, Kind::dimensionless, Check::at_least(1.0));
  if (!(s.final_speed < s.initial_speed))
    r.error("final_speed", fmt::format("expected < initial_speed ({}), got {}",
                                       input::format_quantity(s.initial_speed, Kind::velocity),
                                       input::format_quantity(s.final_speed, Kind::velocity)));
  else if (s.deceleration > 0.0 && !(s.duration() > s.settling_time + 1.0))
    r.error("deceleration", fmt::format("the ramp lasts {:.3g} s, expected more than settling_time + 1 s ({:.3g} s): "
                                        "decelerate less or widen the speeds",
                                        s.duration(), s.settling_time + 1.0));
  if (vehicle.options.fixed_wheelsets) r.error("initial_speed", "needs free wheelsets: fixed wheelsets cannot hunt");
  return s;
}

std::optional<BifurcationSettings> read_bifurcation(input::Reader& root, const vehicle::VehicleParams& vehicle) {
  if (!root.has("bifurcation")) return std::nullopt;
  input::Reader r = root.child("bifurcation");
  BifurcationSettings s;
  if (!r.has("speeds")) r.error("speeds", "missing: expected a list of speeds, e.g. [300 km/h, 350 km/h]");
  r.optional("speeds", s.speeds, Kind::velocity, Check::at_least(vehicle::kMinRollingSpeed));
  for (std::size_t i = 0; i < s.speeds.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (speed_label(s.speeds[i]) == speed_label(s.speeds[j]))
        r.error("speeds", fmt::format("speeds[{}] and speeds[{}] are both {}: expected speeds 1 km/h apart or more", j,
                                      i, speed_label(s.speeds[i])));
  r.optional("large_disturbance", s.large_disturbance, Kind::length, Check::positive());
  r.optional("small_disturbance", s.small_disturbance, Kind::length, Check::positive());
  r.optional("settling_time", s.settling_time, Kind::time, Check::positive());
  r.optional("measure_time", s.measure_time, Kind::time, Check::positive());
  if (!(s.small_disturbance < s.large_disturbance))
    r.error("small_disturbance", fmt::format("expected < large_disturbance ({}), got {}",
                                             input::format_quantity(s.large_disturbance, Kind::length),
                                             input::format_quantity(s.small_disturbance, Kind::length)));
  if (vehicle.options.fixed_wheelsets) r.error("speeds", "needs free wheelsets: fixed wheelsets cannot hunt");
  return s;
}

RunSettings read_run_settings(input::Reader& root) {
  RunSettings s;
  root.optional("sample_rate", s.sample_rate, Kind::frequency, Check::positive());
  time_domain::read_solver_settings(root, s.solver);
  return s;
}

}  // namespace raildyn::stability
