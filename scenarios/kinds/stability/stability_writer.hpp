#pragma once
// HDF5 layout of a stability study under `group` ("" for the file's root; the
// caller writes the root attributes and commits):
//   <g>/ramp/  time [s], speed [m/s], envelope [m], growth_rate [1/s] (growth-rate
//       criterion), lateral/<ws> [m], dampers/<d>/{force [N], stroke [m]};
//       attributes initial_speed, final_speed [m/s], deceleration [m/s^2],
//       lateral_disturbance, threshold [m], criterion, settling_time [s],
//       found, critical_speed [m/s], detection_time [s], hunting_frequency,
//       window_frequency [Hz], note; <g>/ramp/en14363/ (en14363_report.hpp)
//   <g>/bifurcation/  per branch (large, small): <branch>_speed [m/s],
//       <branch>_amplitude [m] (max over the wheelsets), <branch>/<ws> [m],
//       damper_force_peak_<branch> [N], damper_stroke_peak_<branch> [m]; attributes large_disturbance,
//       small_disturbance [m], settling_time, measure_time [s]
//   <g>/history/  (when kept) speed attribute [m/s], time, lateral/<ws>, dampers/<d>/{force, stroke}

#include <string>

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/stability/stability_runner.hpp"

namespace raildyn::stability {

void write_study(io::ResultFile& file, const std::string& group, const StudySettings& settings,
                 const StudyResult& result, double history_speed = 0.0);

}  // namespace raildyn::stability
