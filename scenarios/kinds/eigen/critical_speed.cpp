#include "scenarios/kinds/eigen/critical_speed.hpp"

#include <algorithm>

#include "vehicle/vehicle_model.hpp"

namespace raildyn::eigen {

CriticalSpeedResult critical_speed(const vehicle::VehicleParams& params, const LinearizationSettings& linearization,
                                   const CriticalSpeedSettings& settings, const LinearStores& stores,
                                   const SpeedProgress& progress) {
  CriticalSpeedResult out;
  auto analyse = [&](double v) {
    SpeedAnalysis a = analyse_speed(params, v, linearization, stores);
    const Mode worst = a.least_stable_mode();
    out.history.push_back({v, worst.eigenvalue.real(), worst.frequency});
    if (progress) progress(a);
    return a;
  };
  std::optional<double> stable;
  for (double v = settings.speed_min;; v = std::min(v + settings.scan_step, settings.speed_max)) {
    SpeedAnalysis a = analyse(v);
    if (!a.stable()) {
      out.unstable_bound = v;
      out.at_unstable = std::move(a);
      break;
    }
    stable = v;
    out.stable_bound = v;
    if (v >= settings.speed_max) return out;
  }
  if (!stable) return out;  // unstable from speed_min on: the crossing is below the scan
  double lo = *stable, hi = out.unstable_bound;
  while (hi - lo > settings.tolerance) {
    const double mid = 0.5 * (lo + hi);
    SpeedAnalysis a = analyse(mid);
    if (a.stable()) {
      lo = mid;
    } else {
      hi = mid;
      out.at_unstable = std::move(a);
    }
  }
  out.stable_bound = lo;
  out.unstable_bound = hi;
  out.speed = 0.5 * (lo + hi);
  out.klingel = klingel_frequencies(vehicle::VehicleModel(params, {}, stores.tables), *out.speed);
  return out;
}

}  // namespace raildyn::eigen
