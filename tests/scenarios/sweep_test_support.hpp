#pragma once
// Scenario files the sweep, expect and regress tests write: a one-case rig run of a
// shipped damper (2 cycles at 100 samples: about 50 ms), and reading the sweep's CSV.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/scenarios/input_test_support.hpp"

namespace raildyn::test {

inline const std::string kShippedDampers = std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/dampers/";

/// A damper_rig scenario: damper `d` = paper_d04 at ±5 mm, 0.5 Hz; `extra` is appended at the root.
inline std::filesystem::path write_small_rig(const std::filesystem::path& file, const std::string& extra = "") {
  return write(file, "kind: damper_rig\n"
                     "dampers:\n  d: " + kShippedDampers + "paper_d04.yaml\n"
                     "motion:\n  type: sine\n  cases:\n    - {amplitudes: [5 mm], frequencies: [0.5 Hz]}\n"
                     "  cycles: 2\n  samples_per_cycle: 100\n" + extra);
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace raildyn::test
