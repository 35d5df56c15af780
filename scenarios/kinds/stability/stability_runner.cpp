#include "scenarios/kinds/stability/stability_runner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "scenarios/kinds/time_domain/time_domain_runner.hpp"
#include "scenarios/kinds/time_domain/time_domain_summary.hpp"

namespace raildyn::stability {

namespace {

const std::vector<double>& channel(const time_domain::TimeDomainResult& r, const std::string& path) {
  for (const time_domain::Channel& c : r.channels)
    if (c.path == path) return c.values;
  throw std::invalid_argument("stability: the run has no channel " + path);
}

/// One run on perfect tangent track with every wheelset displaced by `disturbance` at t = 0.
time_domain::TimeDomainResult run_on_tangent(const vehicle::VehicleParams& vehicle, double speed, double acceleration,
                                             double duration, double disturbance, const RunSettings& run,
                                             vehicle::ContactTableStore& tables) {
  time_domain::TimeDomainScenario sc;
  sc.vehicle = vehicle;
  sc.speed = {speed, acceleration, 0.0};
  sc.duration = duration;
  sc.sample_rate = run.sample_rate;
  sc.lateral_disturbance = disturbance;
  sc.solver = run.solver;
  return time_domain::run_time_domain(sc, tables);
}

Histories histories(const time_domain::TimeDomainResult& r, const StudyResult& names) {
  Histories h;
  h.time = r.time;
  h.speed = r.speed;
  for (const std::string& w : names.wheelsets) h.lateral.push_back(channel(r, "bodies/" + w + "/y"));
  for (const std::string& d : names.yaw_dampers) {
    h.force.push_back(channel(r, "dampers/" + d + "/force"));
    h.stroke.push_back(channel(r, "dampers/" + d + "/stroke"));
  }
  return h;
}

std::optional<StudyFailure> failure_of(const time_domain::TimeDomainResult& r, const std::string& run) {
  if (!r.failure) return std::nullopt;
  return StudyFailure{run, r.failure->time, r.failure->element, r.failure->state, r.failure->reason};
}

BifurcationPoint measure(const Histories& h, double speed, double disturbance, const BifurcationSettings& s) {
  BifurcationPoint p;
  p.speed = speed;
  p.disturbance = disturbance;
  const auto a = static_cast<std::size_t>(std::lower_bound(h.time.begin(), h.time.end(), s.settling_time - 1e-9) -
                                          h.time.begin());
  auto window = [&](const std::vector<double>& x) {
    return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(std::min(a, x.size())), x.end());
  };
  for (const std::vector<double>& y : h.lateral) {
    const std::vector<double> w = window(y);
    const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
    p.amplitude.push_back(w.empty() ? 0.0 : 0.5 * (*hi - *lo));
    p.max_amplitude = std::max(p.max_amplitude, p.amplitude.back());
  }
  for (std::size_t d = 0; d < h.force.size(); ++d) {
    const std::vector<double> f = window(h.force[d]), x = window(h.stroke[d]);
    for (double v : f) p.damper_force_peak = std::max(p.damper_force_peak, std::abs(v));
    for (double v : x) p.damper_stroke_peak = std::max(p.damper_stroke_peak, std::abs(v));
    p.damper_force_rms = std::max(p.damper_force_rms, time_domain::rms(f));
  }
  return p;
}

}  // namespace

std::vector<std::string> yaw_damper_names(const vehicle::VehicleParams& vehicle) {
  std::vector<std::string> out;
  for (const vehicle::ElementParams& e : vehicle.elements)
    if (std::holds_alternative<vehicle::LineDamperParams>(e.params)) out.push_back(e.name);
  return out;
}

std::string speed_label(double speed) { return fmt::format("{}kmh", std::lround(speed * 3.6)); }

StudyResult run_study(const vehicle::VehicleParams& vehicle, const StudySettings& settings,
                      vehicle::ContactTableStore& tables, std::optional<double> history_speed,
                      const StudyProgress& progress) {
  StudyResult out;
  out.wheelsets = time_domain::wheelset_names(vehicle);
  out.yaw_dampers = yaw_damper_names(vehicle);
  auto attempt = [&](const std::string& what, auto&& body) {
    if (progress) progress(what);
    try {
      body();
    } catch (const std::exception& e) {  // the static equilibrium, an output outside the model's tables, ...
      out.failure = StudyFailure{what, 0.0, "vehicle", "-", e.what()};
    }
    return !out.failure;
  };

  if (const auto& ramp = settings.ramp) {
    const bool ok = attempt("ramp", [&] {
      const time_domain::TimeDomainResult r = run_on_tangent(vehicle, ramp->initial_speed, -ramp->deceleration,
                                                             ramp->duration(), ramp->lateral_disturbance, settings.run, tables);
      RampResult rr;
      rr.run = histories(r, out);
      rr.wall_time = r.wall_time;
      out.failure = failure_of(r, "ramp");
      if (out.failure) {
        rr.detection.note = "the ramp run stopped early (solver failure): no detection";
      } else {
        rr.detection = detect_ramp_end(rr.run.time, rr.run.speed, rr.run.lateral, settings.run.sample_rate, *ramp);
        rr.en14363 = time_domain::evaluate_run_stability(vehicle, r, settings.run.sample_rate, ramp->settling_time,
                                                         rr.en14363_note);
      }
      out.ramp = std::move(rr);
    });
    if (!ok) return out;
  }
  if (const auto& bif = settings.bifurcation) {
    out.bifurcation.emplace();
    for (const double v : bif->speeds)
      for (const bool large : {true, false}) {
        const double disturbance = large ? bif->large_disturbance : bif->small_disturbance;
        const std::string what = fmt::format("bifurcation {:.0f} km/h {}", v * 3.6, large ? "large" : "small");
        const bool ok = attempt(what, [&] {
          const time_domain::TimeDomainResult r =
              run_on_tangent(vehicle, v, 0.0, bif->settling_time + bif->measure_time, disturbance, settings.run, tables);
          out.failure = failure_of(r, what);
          if (out.failure) return;
          const Histories h = histories(r, out);
          BifurcationPoint p = measure(h, v, disturbance, *bif);
          p.wall_time = r.wall_time;
          (large ? out.bifurcation->large : out.bifurcation->small).push_back(p);
          if (large && history_speed && std::abs(*history_speed - v) < 1e-9) out.history = h;
        });
        if (!ok) return out;
      }
  }
  return out;
}

}  // namespace raildyn::stability
