#include "scenarios/cli/commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/cli/exit_codes.hpp"
#include "scenarios/cli/run_kinds.hpp"
#include "scenarios/cli/run_support.hpp"
#include "scenarios/cli/setup_commands.hpp"
#include "scenarios/kinds/eigen/eigen_report.hpp"
#include "scenarios/registry/scenario_file.hpp"
#include "scenarios/registry/summary_keys.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace raildyn::cli {
namespace {

namespace fs = std::filesystem;

void print_diagnostics(const std::vector<input::Diagnostic>& list, const char* prefix) {
  for (const auto& d : list) std::cerr << prefix << d.text() << '\n';
}

// Loads a scenario; on bad input prints every problem and returns nothing.
std::optional<LoadedScenario> load(const std::string& file, const std::vector<std::string>& sets) {
  try {
    std::vector<input::Override> overrides;
    for (const auto& s : sets) overrides.push_back(input::parse_override(s));
    auto loaded = load_scenario(file, overrides);
    print_diagnostics(loaded.warnings, "warning: ");
    return loaded;
  } catch (const input::InputError& e) {
    print_diagnostics(e.diagnostics(), "error: ");
    std::cerr << "raildyn: " << file << ": invalid input, nothing was run\n";
    return std::nullopt;
  }
}

}  // namespace

int run_command(const RunOptions& options) {
  const auto loaded = load(options.scenario, options.sets);
  if (!loaded) return kBadInput;
  const fs::path output = result_file_path(options.output, options.scenario);
  std::optional<fs::path> fit_output;
  if (options.fit_output) fit_output = fs::path(*options.fit_output);
  if (const auto* rig = std::get_if<rig::RigScenario>(&loaded->scenario))
    return run_damper_rig(*loaded, *rig, output, options.json);
  if (const auto* compared = std::get_if<comparison::ComparisonScenario>(&loaded->scenario))
    return run_damper_comparison(*loaded, *compared, output, options.json);
  if (const auto* e = std::get_if<eigen::EigenScenario>(&loaded->scenario))
    return run_eigen(*loaded, *e, output, options.json);
  if (const auto* td = std::get_if<time_domain::TimeDomainScenario>(&loaded->scenario))
    return run_time_domain(*loaded, *td, output, options.json);
  if (const auto* cv = std::get_if<curving::CurvingScenario>(&loaded->scenario))
    return run_curving(*loaded, *cv, output, options.json);
  if (const auto* rd = std::get_if<ride::RideScenario>(&loaded->scenario))
    return run_ride(*loaded, *rd, output, options.json);
  if (const auto* st = std::get_if<stability::StabilityScenario>(&loaded->scenario))
    return run_stability(*loaded, *st, output, options.json);
  if (const auto* hc = std::get_if<hunting_comparison::HuntingComparisonScenario>(&loaded->scenario))
    return run_hunting_comparison(*loaded, *hc, output, options.json);
  if (const auto* sw = std::get_if<sweep::SweepScenario>(&loaded->scenario))
    return run_sweep(*loaded, *sw, output, options.json, options.jobs);
  if (const auto* ct = std::get_if<contact::ContactSetup>(&loaded->scenario))
    return run_contact_setup(*loaded, *ct, output, options.json);
  return run_damper_characterization(*loaded, std::get<characterization::CharacterizationScenario>(loaded->scenario),
                                     output, options.json, fit_output);
}

int fit_command(const RunOptions& options) {
  const auto loaded = load(options.scenario, options.sets);  // to check the kind before forcing the fit on
  if (!loaded) return kBadInput;
  if (loaded->kind != ScenarioKind::damper_characterization) {
    std::cerr << "error: " << options.scenario << ": raildyn fit needs a damper_characterization scenario, got kind "
              << scenario_kind_name(loaded->kind) << '\n';
    return kBadInput;
  }
  RunOptions forced = options;
  forced.sets.push_back("fit.enabled=true");
  return run_command(forced);
}

int check_command(const std::string& file, const std::vector<std::string>& sets, bool list_summary_keys) {
  const auto loaded = load(file, sets);
  if (!loaded) return kBadInput;
  if (list_summary_keys) {
    for (const auto& key : summary_keys(*loaded)) std::cout << key << '\n';
    return kSuccess;
  }
  if (const auto* sw = std::get_if<sweep::SweepScenario>(&loaded->scenario)) {
    std::cout << fmt::format("{}: valid sweep of {} ({}): {} case(s), {} parameter(s)\n", file, sw->base.string(),
                             sw->cases.empty() ? "-" : sw->cases.front().kind, sw->cases.size(), sw->parameters.size());
    return kSuccess;
  }
  std::cout << fmt::format("{}: valid {} scenario\n", file, scenario_kind_name(loaded->kind));
  if (const auto* ct = std::get_if<contact::ContactSetup>(&loaded->scenario)) {
    std::cout << fmt::format("  {} lateral shifts, {} conicity amplitude(s){}\n", ct->lateral_shifts.count,
                             ct->amplitudes.size(), ct->gauge_deviations ? ", 2-D in gauge deviation" : "");
    return kSuccess;
  }
  if (const auto* e = std::get_if<eigen::EigenScenario>(&loaded->scenario)) {
    for (const auto& v : e->vehicles)
      std::cout << fmt::format("  vehicle {}: {} bodies, {} force elements, wheelsets {}\n", v.name, v.params.bodies.size(),
                               v.params.elements.size(), v.params.options.fixed_wheelsets ? "fixed" : "free");
    std::cout << fmt::format("  {} speed(s); critical speed {}; yaw damper linearization {}\n", e->speeds.size(),
                             e->critical_speed ? "on" : "off", eigen::describe_linearization(e->linearization));
    return kSuccess;
  }
  if (const auto* c = std::get_if<characterization::CharacterizationScenario>(&loaded->scenario)) {
    if (!dampers_are_valid(*loaded, c->dampers)) return kBadInput;
    for (const auto& d : c->dampers) std::cout << "  damper " << d.name << ": " << describe_damper(d.params) << '\n';
    const auto& p = c->plan;
    std::cout << fmt::format("  F-v tests: {} amplitude(s) x {} peak velocities; dynamic tests: {} amplitude(s) x {} "
                             "frequencies; Maxwell fit {}\n",
                             p.characteristic_amplitudes.size(), p.peak_velocities.size(), p.dynamic_amplitudes.size(),
                             p.frequencies.size(), c->fit ? "on" : "off");
    return kSuccess;
  }
  if (const auto* hc = std::get_if<hunting_comparison::HuntingComparisonScenario>(&loaded->scenario)) {
    for (const auto& v : hc->variants)
      std::cout << fmt::format("  variant {}: {} bodies, {} force elements\n", v.name, v.vehicle.bodies.size(),
                               v.vehicle.elements.size());
    std::cout << fmt::format("  linear critical speed {}; ramp {}; bifurcation at {} speed(s)\n", hc->linear ? "on" : "off",
                             hc->study.ramp ? fmt::format("{:.1f} s", hc->study.ramp->duration()) : "off",
                             hc->study.bifurcation ? hc->study.bifurcation->speeds.size() : 0);
    return kSuccess;
  }
  if (const auto* st = std::get_if<stability::StabilityScenario>(&loaded->scenario)) {
    std::cout << fmt::format("  vehicle {}: {} bodies, {} force elements; {}{}\n", st->vehicle_name,
                             st->vehicle.bodies.size(), st->vehicle.elements.size(),
                             st->study.ramp ? fmt::format("ramp {:.1f} -> {:.1f} km/h at {:g} m/s^2 ({:.1f} s)",
                                                          st->study.ramp->initial_speed * 3.6,
                                                          st->study.ramp->final_speed * 3.6,
                                                          st->study.ramp->deceleration, st->study.ramp->duration())
                                            : "no ramp",
                             st->study.bifurcation
                                 ? fmt::format("; bifurcation at {} speeds x 2 disturbances",
                                               st->study.bifurcation->speeds.size())
                                 : "");
    return kSuccess;
  }
  if (const auto* td = std::get_if<time_domain::TimeDomainScenario>(&loaded->scenario)) {
    std::cout << fmt::format("  vehicle {}: {} bodies, {} force elements; {:g} s at {:.1f} km/h{}, {:g} Hz output\n",
                             td->vehicle_name, td->vehicle.bodies.size(), td->vehicle.elements.size(), td->duration,
                             td->speed.initial_speed * 3.6,
                             td->speed.acceleration != 0.0 ? fmt::format(" ramped at {:g} m/s^2", td->speed.acceleration) : "",
                             td->sample_rate);
    return kSuccess;
  }
  if (const auto* cv = std::get_if<curving::CurvingScenario>(&loaded->scenario)) {
    std::cout << fmt::format("  vehicle {}: curve R {:g} m, cant {:g} mm, V {:.1f} km/h\n", cv->vehicle_name,
                             cv->curve.radius, cv->curve.cant * 1e3, cv->speed * 3.6);
    return kSuccess;
  }
  if (const auto* rd = std::get_if<ride::RideScenario>(&loaded->scenario)) {
    std::cout << fmt::format("  vehicle {}: {} variant(s) x {} speed(s), {:g} s evaluated per case\n", rd->vehicle_name,
                             rd->vehicles.size(), rd->speeds.size(), rd->duration);
    return kSuccess;
  }
  const auto* compared = std::get_if<comparison::ComparisonScenario>(&loaded->scenario);
  const auto& s = compared ? compared->rig : std::get<rig::RigScenario>(loaded->scenario);
  if (!dampers_are_valid(*loaded, s.dampers)) return kBadInput;
  for (const auto& d : s.dampers) std::cout << "  damper " << d.name << ": " << describe_damper(d.params) << '\n';
  if (compared)
    for (const auto& p : compared->pairs) std::cout << "  compare " << p.candidate << " against " << p.reference << '\n';
  std::cout << fmt::format("  {} case(s), {} cycle(s) each, the last {} evaluated, rtol {:g}:\n", s.cases.size(),
                           s.cycles, s.evaluate_last_cycles, s.solver.relative_tolerance);
  std::string line = "   ";
  for (const auto& c : s.cases) {
    if (line.size() + c.name.size() > 96) {
      std::cout << line << '\n';
      line = "   ";
    }
    line += " " + c.name;
  }
  std::cout << line << '\n';
  return kSuccess;
}

int plot_command(const std::string& result, const std::string& output_dir) {
  const char* override_script = std::getenv("RAILDYN_PLOT_SCRIPT");
  const std::string script = override_script ? override_script : RAILDYN_PLOT_SCRIPT;
  const std::string dir = output_dir.empty() ? fs::path(result).replace_extension("").string() + "_plots" : output_dir;
  if (!fs::exists(script)) {
    std::cerr << "raildyn plot: plotting script not found: " << script << '\n';
    return kBadInput;
  }
  std::vector<std::string> args = {"/usr/bin/python3", script, result, "-o", dir};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    std::cerr << "raildyn plot: cannot start /usr/bin/python3 (install python3-matplotlib and python3-h5py)\n";
    return kBadInput;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return kSuccess;
  return kBadInput;
}

}  // namespace raildyn::cli
