#include "scenarios/kinds/ride/ride_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace raildyn::ride {

namespace {

double rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return x.empty() ? 0.0 : std::sqrt(s / static_cast<double>(x.size()));
}

double max_of(const std::vector<double>& x) { return x.empty() ? 0.0 : *std::max_element(x.begin(), x.end()); }

/// The samples from `first` on of a channel.
std::vector<double> tail(const std::vector<double>& x, std::size_t first) {
  return first < x.size() ? std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(first), x.end())
                          : std::vector<double>{};
}

PositionComfort evaluate(const RideScenario& sc, const std::string& name, std::vector<double> a_x,
                         std::vector<double> a_y, std::vector<double> a_z) {
  using criteria::SperlingDirection;
  const double fs = sc.sample_rate, df = sc.sperling_resolution;
  PositionComfort p;
  p.name = name;
  p.rms_lateral = rms(a_y);
  p.rms_vertical = rms(a_z);
  p.wz_lateral = criteria::sperling_discrete(a_y, fs, SperlingDirection::lateral, df).wz;
  p.wz_vertical = criteria::sperling_discrete(a_z, fs, SperlingDirection::vertical, df).wz;
  p.wz_lateral_continuous = criteria::sperling_continuous(a_y, fs, SperlingDirection::lateral, df).wz;
  p.wz_vertical_continuous = criteria::sperling_continuous(a_z, fs, SperlingDirection::vertical, df).wz;
  p.psd_lateral = criteria::welch_psd(a_y, fs, df);
  p.psd_vertical = criteria::welch_psd(a_z, fs, df);
  p.n_mv = std::numeric_limits<double>::quiet_NaN();
  if (static_cast<double>(a_x.size()) / fs >= kMeanComfortZone) {
    p.zones = criteria::mean_comfort(a_x, a_y, a_z, fs);
    p.n_mv = 0.0;
    for (const auto& z : p.zones) p.n_mv = std::max(p.n_mv, z.n_mv);
  }
  p.continuous = criteria::continuous_comfort(a_x, a_y, a_z, fs);
  p.cc_lateral_max = max_of(p.continuous.cc_y);
  p.cc_vertical_max = max_of(p.continuous.cc_z);
  p.a_x = std::move(a_x);
  p.a_y = std::move(a_y);
  p.a_z = std::move(a_z);
  return p;
}

}  // namespace

time_domain::TimeDomainScenario case_setup(const RideScenario& sc, const RideVehicle& v, double speed) {
  time_domain::TimeDomainScenario td;
  td.description = sc.description;
  td.vehicle_name = sc.vehicle_name + " (" + v.variant + ")";
  td.vehicle = v.params;
  td.layout = sc.layout;
  td.irregularity = sc.irregularity;
  td.speed.initial_speed = speed;
  td.speed.start = sc.start;
  td.duration = sc.settling_time + sc.duration;
  td.sample_rate = sc.sample_rate;
  td.floor_points = sc.floor_points;
  td.solver = sc.solver;
  return td;
}

RideResult run_ride(const RideScenario& sc, vehicle::ContactTableStore& tables, const RideProgress& progress) {
  RideResult out;
  const std::size_t count = sc.vehicles.size() * sc.speeds.size();
  for (const RideVehicle& v : sc.vehicles) {
    for (double speed : sc.speeds) {
      if (progress) progress(out.cases.size(), count, v.variant + " " + speed_label(speed));
      const time_domain::TimeDomainResult run = time_domain::run_time_domain(case_setup(sc, v, speed), tables);
      RideCase c;
      c.variant = v.variant;
      c.speed = speed;
      c.simulated_time = run.time.empty() ? 0.0 : run.time.back();
      c.wall_time = run.wall_time;
      c.stats = run.stats;
      c.failure = run.failure;
      if (!c.failure) {
        std::map<std::string, const std::vector<double>*> by_path;
        for (const auto& ch : run.channels) by_path[ch.path] = &ch.values;
        // The evaluated record: the samples from settling_time on.
        const auto first = static_cast<std::size_t>(std::llround(sc.settling_time * sc.sample_rate));
        for (const time_domain::FloorPoint& fp : sc.floor_points) {
          const std::string g = "floor_points/" + fp.name + "/";
          c.positions.push_back(evaluate(sc, fp.name, tail(*by_path.at(g + "longitudinal_acceleration"), first),
                                         tail(*by_path.at(g + "lateral_acceleration"), first),
                                         tail(*by_path.at(g + "vertical_acceleration"), first)));
        }
      }
      const bool failed = c.failure.has_value();
      out.cases.push_back(std::move(c));
      if (failed) return out;
    }
  }
  return out;
}

}  // namespace raildyn::ride
