#pragma once
// HDF5 layout of a `ride` result (the caller writes the root attributes and
// commits). Root attributes vehicle, sample_rate [Hz], settling_time [s],
// duration [s], sperling_resolution [Hz]. Per case /cases/<variant>/<speed>kmh/
// with attributes speed [m/s], simulated_time, wall_time [s], steps, status
// ("complete" | "solver_failure"), and per floor point <position>/ with datasets
// longitudinal_, lateral_, vertical_acceleration [m/s²] (the evaluated record,
// time from 0 at settling_time), cc_time [s], cc_x, cc_y, cc_z [m/s²],
// psd_frequency [Hz], psd_lateral, psd_vertical [m^2/s^4/Hz] and attributes
// wz_lateral, wz_vertical, wz_lateral_continuous, wz_vertical_continuous,
// rms_lateral, rms_vertical, cc_lateral_max, cc_vertical_max, n_mv (NaN
// without a 300 s zone), zones. /summary/<key>: every summary value (ride_summary.hpp)
// as a one-element dataset.

#include "scenarios/results/result_file.hpp"
#include "scenarios/kinds/ride/ride_runner.hpp"

namespace raildyn::ride {

void write_ride_results(io::ResultFile& file, const RideScenario& scenario, const RideResult& result);

}  // namespace raildyn::ride
