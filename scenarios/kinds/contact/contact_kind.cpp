#include "scenarios/kinds/contact/contact_kind.hpp"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/kinds/contact/contact_loader.hpp"
#include "scenarios/kinds/contact/contact_report.hpp"
#include "scenarios/kinds/contact/contact_runner.hpp"
#include "scenarios/kinds/contact/contact_summary.hpp"
#include "scenarios/kinds/contact/contact_writer.hpp"
#include "scenarios/run/run_support.hpp"

namespace raildyn::contact {

Kind::Scenario Kind::load(input::Reader& root, const run::LoadContext&) { return load_contact_setup(root); }

std::vector<std::string> Kind::summary_keys(const Scenario& scenario) { return contact::summary_keys(scenario); }

int Kind::check(const run::RunContext& context, const Scenario& setup) {
  std::cout << fmt::format("{}: valid {} scenario\n", context.file.string(), context.kind);
  std::cout << fmt::format("  {} lateral shifts, {} conicity amplitude(s){}\n", setup.lateral_shifts.count,
                           setup.amplitudes.size(), setup.gauge_deviations ? ", 2-D in gauge deviation" : "");
  return run::kSuccess;
}

// `raildyn run` on a file with `kind: contact` (and so `raildyn regress`): the same
// computation as `raildyn contact`, reported like every scenario kind (expectations included).
int Kind::run(const run::RunContext& context, const Scenario& setup) {
  const ContactResult result = run_contact(setup);
  std::optional<run::FailureReport> failure;
  if (result.failure) failure = run::FailureReport{0.0, "contact", "tables", "-", *result.failure};
  run::RunReport report;
  report.write = [&](io::ResultFile& file) { write_contact_results(file, setup, result); };
  report.json = [&] {
    nlohmann::json j = contact_json(setup, result);
    j["summary"] = summary_json(setup, result);
    return j;
  };
  report.text = [&] {
    return fmt::format("raildyn {}: {} (contact)\n", run::version(), context.file.string()) +
           format_contact_summary(setup, result);
  };
  return run::finish_run(context, failure, report);
}

}  // namespace raildyn::contact
