#include "scenarios/kinds/stability/stability_kind.hpp"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/run/run_support.hpp"
#include "wheelrail/contact_table_store.hpp"
#include "scenarios/kinds/stability/stability_loader.hpp"
#include "scenarios/kinds/stability/stability_report.hpp"
#include "scenarios/kinds/stability/stability_writer.hpp"

namespace raildyn::stability {

std::optional<run::FailureReport> study_failure_report(const std::optional<StudyFailure>& f,
                                                  const std::string& prefix) {
  if (!f) return std::nullopt;
  return run::FailureReport{f->time, f->element, prefix + f->run, f->state, f->reason};
}

bool vehicle_is_valid(const run::RunContext& context, const vehicle::VehicleParams& params, const std::string& name,
                      vehicle::ContactTableStore& tables) {
  try {
    const vehicle::VehicleModel model(params, {}, tables);
  } catch (const std::invalid_argument& e) {
    (void)run::report_bad_input(context, "vehicle " + name + ": " + e.what());
    return false;
  }
  return true;
}

int Kind::run(const run::RunContext& context, const Scenario& scenario) {
  vehicle::ContactTableStore tables;  // this run's: the tables the check builds serve the study
  if (!vehicle_is_valid(context, scenario.vehicle, scenario.vehicle_name, tables)) return run::kBadInput;
  const std::size_t count =
      (scenario.study.ramp ? 1 : 0) + (scenario.study.bifurcation ? 2 * scenario.study.bifurcation->speeds.size() : 0);
  std::size_t index = 0;
  const StudyResult result = run_study(
      scenario.vehicle, scenario.study, tables, std::nullopt,
      [&](const std::string& what) { run::progress_line(scenario.vehicle_name, what, index++, count); });
  run::end_progress();
  const run::RunReport report{
      [&](io::ResultFile& file) {
        file.set_attribute("/", "vehicle", scenario.vehicle_name);
        file.set_attribute("/", "sample_rate", scenario.study.run.sample_rate, "Hz");
        write_study(file, "", scenario.study, result);
      },
      [&] { return stability_json(scenario, result); },
      [&] {
        return fmt::format("raildyn {}: {} ({}), {}\n", run::version(), context.file.string(),
                           context.kind, scenario.vehicle_name) +
               format_study(scenario.study, result, "  ");
      }};
  return run::finish_run(context, study_failure_report(result.failure, ""), report);
}


Kind::Scenario Kind::load(input::Reader& root, const run::LoadContext&) {
  return load_stability_scenario(root);
}

std::vector<std::string> Kind::summary_keys(const Scenario& scenario) { return stability::summary_keys(scenario); }

int Kind::check(const run::RunContext& context, const Scenario& st) {
  std::cout << fmt::format("{}: valid {} scenario\n", context.file.string(), context.kind);
  std::cout << fmt::format("  vehicle {}: {} bodies, {} force elements; {}{}\n", st.vehicle_name,
                           st.vehicle.bodies.size(), st.vehicle.elements.size(),
                           st.study.ramp ? fmt::format("ramp {:.1f} -> {:.1f} km/h at {:g} m/s^2 ({:.1f} s)",
                                                       st.study.ramp->initial_speed * 3.6,
                                                       st.study.ramp->final_speed * 3.6, st.study.ramp->deceleration,
                                                       st.study.ramp->duration())
                                         : "no ramp",
                           st.study.bifurcation ? fmt::format("; bifurcation at {} speeds x 2 disturbances",
                                                              st.study.bifurcation->speeds.size())
                                                : "");
  return run::kSuccess;
}

}  // namespace raildyn::stability
