#include "scenarios/kinds/time_domain/time_domain_writer.hpp"

namespace raildyn::time_domain {

void write_time_domain_results(io::ResultFile& file, const TimeDomainScenario& scenario, const TimeDomainResult& r) {
  file.set_attribute("/", "vehicle", scenario.vehicle_name);
  file.set_attribute("/", "sample_rate", scenario.sample_rate, "Hz");
  file.set_attribute("/", "gauge_tables", scenario.vehicle.options.gauge_tables ? "true" : "false");
  file.write_dataset("time", r.time, "s");
  file.write_dataset("track/s", r.s, "m");
  file.write_dataset("track/speed", r.speed, "m/s");
  for (const Channel& c : r.channels) file.write_dataset(c.path, c.values, c.unit);
  file.set_attribute("solver", "steps", static_cast<double>(r.stats.steps), "1");
  file.set_attribute("solver", "rhs_evaluations", static_cast<double>(r.stats.rhs_evaluations), "1");
  file.set_attribute("solver", "jacobian_evaluations", static_cast<double>(r.stats.jacobian_evaluations), "1");
  file.set_attribute("solver", "wall_time", r.wall_time, "s");
  file.set_attribute("solver", "equilibrium_iterations", static_cast<double>(r.equilibrium_iterations), "1");
  file.set_attribute("solver", "relative_tolerance", scenario.solver.relative_tolerance, "1");
  file.set_attribute("solver", "method", scenario.solver.method == sim::IntegrationMethod::adams ? "adams" : "bdf");
}

}  // namespace raildyn::time_domain
