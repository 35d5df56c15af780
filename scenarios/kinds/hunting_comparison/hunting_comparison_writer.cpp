#include "scenarios/kinds/hunting_comparison/hunting_comparison_writer.hpp"

#include "scenarios/kinds/stability/stability_writer.hpp"

namespace raildyn::hunting_comparison {

void write_hunting_comparison(io::ResultFile& file, const HuntingComparisonScenario& scenario,
                              const HuntingComparisonResult& result) {
  std::vector<std::string> names;
  for (const VariantResult& v : result.variants) names.push_back(v.name);
  file.write_strings("variants_order", names);
  file.set_attribute("/", "vehicle", scenario.vehicle_name);
  file.set_attribute("/", "sample_rate", scenario.study.run.sample_rate, "Hz");
  for (const VariantResult& v : result.variants) {
    const std::string g = "variants/" + v.name;
    stability::write_study(file, g, scenario.study, v.study, scenario.history_speed.value_or(0.0));
    if (v.linear) {
      const std::string gl = g + "/linear";
      file.set_attribute(gl, "found", v.linear->critical_speed ? "true" : "false");
      file.set_attribute(gl, "critical_speed", v.linear->critical_speed.value_or(0.0), "m/s");
      file.set_attribute(gl, "hunting_frequency", v.linear->hunting_frequency, "Hz");
      file.set_attribute(gl, "mode", v.linear->mode);
      file.set_attribute(gl, "note", v.linear->note);
    }
  }
}

}  // namespace raildyn::hunting_comparison
