#include "scenarios/kinds/damper_comparison/comparison_runner.hpp"

#include <cmath>

namespace raildyn::damper_comparison {
namespace {

const rig::RigDamperOutcome* find(const rig::RigRunResult& run, const std::string& name) {
  for (const auto& d : run.dampers)
    if (d.name == name) return &d;
  return nullptr;
}

}  // namespace

std::vector<PairResult> compare_pairs(const rig::RigRunResult& run, const std::vector<ComparisonPair>& pairs) {
  std::vector<PairResult> out;
  for (const auto& pair : pairs) {
    const auto* reference = find(run, pair.reference);
    const auto* candidate = find(run, pair.candidate);
    if (!reference || !candidate) continue;
    PairResult result{pair, {}};
    for (std::size_t i = 0; i < reference->cases.size() && i < candidate->cases.size(); ++i) {
      const auto& r = reference->cases[i];
      const auto& c = candidate->cases[i];
      if (!r.summary || !c.summary) continue;
      result.cases.push_back({r.spec, r.summary->outside_working_stage, compare_case(r, c)});
    }
    out.push_back(std::move(result));
  }
  return out;
}

ComparisonResult run_comparison(const ComparisonScenario& scenario, const rig::RigProgress& progress) {
  ComparisonResult result;
  result.run = rig::run_rig(scenario.rig, progress);
  result.pairs = compare_pairs(result.run, scenario.pairs);
  return result;
}

void write_comparison_results(io::ResultFile& file, const ComparisonResult& result) {
  rig::write_rig_results(file, result.run);
  for (const auto& p : result.pairs) {
    const std::string group = "/comparison/" + p.pair.reference + "/" + p.pair.candidate;
    std::vector<std::string> names;
    std::vector<double> amplitudes, frequencies, speeds, outside;
    std::vector<std::vector<double>> columns(comparison_fields().size());
    for (const auto& c : p.cases) {
      names.push_back(c.spec.name);
      amplitudes.push_back(c.spec.type == rig::MotionType::file ? NAN : c.spec.amplitude);
      frequencies.push_back(c.spec.type == rig::MotionType::sine ? c.spec.frequency : NAN);
      speeds.push_back(c.spec.type == rig::MotionType::triangle ? c.spec.speed : NAN);
      outside.push_back(c.outside_working_stage ? 1.0 : 0.0);
      for (std::size_t k = 0; k < comparison_fields().size(); ++k)
        columns[k].push_back(c.metrics.*(comparison_fields()[k].member));
    }
    file.set_attribute(group, "reference", p.pair.reference);
    file.set_attribute(group, "candidate", p.pair.candidate);
    file.write_strings(group + "/case", names);
    file.write_dataset(group + "/amplitude", amplitudes, "m");
    file.write_dataset(group + "/frequency", frequencies, "Hz");
    file.write_dataset(group + "/speed", speeds, "m/s");
    file.write_dataset(group + "/outside_working_stage", outside, "1");
    for (std::size_t k = 0; k < comparison_fields().size(); ++k)
      file.write_dataset(group + "/" + comparison_fields()[k].name, columns[k], comparison_fields()[k].unit);
  }
}

}  // namespace raildyn::damper_comparison
