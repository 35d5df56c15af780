// `raildyn regress DIR`: every scenario under DIR with an `expect:` block, run as
// `raildyn run FILE --json` child processes (-j at once, see run_sweep.cpp for why
// processes), each expectation checked against the run's JSON summary.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "scenarios/run/child_processes.hpp"
#include "scenarios/cli/commands.hpp"
#include "scenarios/run/exit_codes.hpp"
#include "scenarios/run/run_support.hpp"
#include "scenarios/registry/scenario_file.hpp"

namespace raildyn::cli {
namespace {

namespace fs = std::filesystem;

// Whether a YAML file has a top-level `expect:` (a syntax error counts: loading reports it).
bool has_expect_block(const fs::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    return root.IsMap() && root["expect"];
  } catch (const YAML::Exception&) {
    return true;
  }
}

std::vector<fs::path> candidates(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml" && has_expect_block(entry.path()))
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct Scenario {
  LoadedScenario loaded;
  std::string name;  ///< path relative to DIR
  fs::path result;   ///< its result file in the output folder
  std::optional<run::ChildExit> exit;
  std::vector<ExpectationOutcome> outcomes;
  std::string problem;  ///< why its run failed, else empty
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

run::ChildCommand scenario_command(const Scenario& s) {
  run::ChildCommand c;
  c.args = {"run", s.loaded.file.string(), "--json", "-o", s.result.string()};
  c.stdout_file = s.result;
  c.stdout_file.replace_extension(fmt::format(".json.partial-{}", static_cast<long>(getpid())));
  c.stderr_file = s.result;
  c.stderr_file.replace_extension(".log");
  return c;
}

}  // namespace

int regress_command(const RegressOptions& options) {
  const fs::path dir(options.dir);
  if (!fs::is_directory(dir)) {
    std::cerr << "error: " << options.dir << ": not a directory\n";
    return run::kBadInput;
  }
  // Load every scenario before anything runs: bad input anywhere stops the suite.
  std::vector<Scenario> scenarios;
  bool bad = false;
  for (const auto& file : candidates(dir)) {
    try {
      LoadedScenario loaded = load_scenario(file, {});
      if (!options.label.empty() && std::find(loaded.labels.begin(), loaded.labels.end(), options.label) == loaded.labels.end())
        continue;
      scenarios.push_back({std::move(loaded), fs::relative(file, dir).string(), {}, {}, {}, {}});
    } catch (const input::InputError& e) {
      for (const auto& d : e.diagnostics()) std::cerr << "error: " << d.text() << '\n';
      bad = true;
    }
  }
  if (bad) {
    std::cerr << "raildyn regress: invalid input, nothing was run\n";
    return run::kBadInput;
  }
  if (scenarios.empty()) {
    std::cerr << "error: " << options.dir << ": no scenario with an expect: block"
              << (options.label.empty() ? "" : " and label " + options.label) << '\n';
    return run::kBadInput;
  }

  const bool keep = !options.output.empty();
  const fs::path out = keep ? fs::path(options.output)
                            : fs::temp_directory_path() / fmt::format("raildyn_regress_{}", static_cast<long>(getpid()));
  for (auto& s : scenarios) {
    s.result = out / s.name;
    s.result.replace_extension(".h5");
    fs::create_directories(s.result.parent_path());
  }

  const auto start = std::chrono::steady_clock::now();
  std::size_t finished = 0;
  run::run_children(
      scenarios.size(), options.jobs, [&](std::size_t i) { return scenario_command(scenarios[i]); },
      [&](std::size_t i) { run::progress_line("regress", scenarios[i].name, finished, scenarios.size()); },
      [&](std::size_t i, const run::ChildExit& exit) {
        ++finished;
        Scenario& s = scenarios[i];
        s.exit = exit;
        const run::ChildCommand command = scenario_command(s);
        nlohmann::json report;
        if (exit.code == run::kSuccess || exit.code == run::kSolverFailure)
          report = nlohmann::json::parse(read_file(command.stdout_file), nullptr, /*allow_exceptions=*/false);
        if (exit.code != run::kSuccess || report.is_discarded())
          s.problem = fmt::format("{} (log: {})", exit.describe(), command.stderr_file.string());
        s.outcomes = check_expectations(s.loaded.expectations,
                                        report.is_object() ? report.value("summary", nlohmann::json()) : nlohmann::json());
        std::error_code ec;
        if (keep && report.is_object()) {
          fs::path json_file = s.result;
          run::write_text_file_atomically(json_file.replace_extension(".json").string(), report.dump(2) + "\n");
        }
        fs::remove(command.stdout_file, ec);
      });
  run::end_progress();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::pair<std::string, ExpectationOutcome>> rows;
  std::size_t passed = 0, failed = 0, run_failures = 0;
  for (const auto& s : scenarios) {
    run_failures += s.problem.empty() ? 0 : 1;
    for (const auto& o : s.outcomes) {
      (o.passed ? passed : failed) += 1;
      rows.emplace_back(s.name, o);
    }
  }
  std::cout << format_expectation_table(rows, "scenario");
  for (const auto& s : scenarios)
    if (!s.problem.empty()) std::cout << fmt::format("run failed: {}: {}\n", s.name, s.problem);
  std::cout << fmt::format("regress {}{}: {} scenario(s), {} expectation(s): {} passed, {} failed; {} run failure(s); "
                           "{:.3g} s wall on -j {}\n",
                           options.dir, options.label.empty() ? "" : " --label " + options.label, scenarios.size(),
                           rows.size(), passed, failed, run_failures, wall, options.jobs);
  if (keep) {
    std::cout << "results: " << out.string() << '\n';
  } else {
    std::error_code ec;
    fs::remove_all(out, ec);
  }
  if (run_failures > 0) return run::kSolverFailure;
  return failed > 0 ? run::kCheckFailed : run::kSuccess;
}

}  // namespace raildyn::cli
