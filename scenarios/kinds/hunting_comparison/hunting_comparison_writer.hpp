#pragma once
// HDF5 layout of a `comparison` result (the caller writes the root attributes
// and commits): /variants_order (names, in order); per variant /variants/<v>/ the
// stability study's layout (stability_writer.hpp: ramp/, bifurcation/, history/)
// and /variants/<v>/linear attributes found, critical_speed [m/s],
// hunting_frequency [Hz], mode, note.

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_runner.hpp"

namespace raildyn::hunting_comparison {

void write_hunting_comparison(io::ResultFile& file, const HuntingComparisonScenario& scenario,
                              const HuntingComparisonResult& result);

}  // namespace raildyn::hunting_comparison
