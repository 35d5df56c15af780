#pragma once
// Runs a `ride` scenario: for every yaw-damper variant and speed one time-domain
// run (time_domain_runner) of settling_time + duration, then Sperling's Wz and
// EN 12299 comfort of the floor accelerations over the evaluated record.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/criteria/ride_comfort.hpp"
#include "scenarios/criteria/spectrum.hpp"
#include "scenarios/kinds/ride/ride_scenario.hpp"
#include "scenarios/kinds/time_domain/time_domain_runner.hpp"

namespace raildyn::ride {

/// Comfort at one floor point over the evaluated record.
struct PositionComfort {
  std::string name;                   ///< e.g. "floor_centre"
  std::vector<double> a_x, a_y, a_z;  ///< longitudinal, lateral, vertical acceleration [m/s²]
  double rms_lateral = 0.0, rms_vertical = 0.0;  ///< [m/s²]
  double wz_lateral = 0.0, wz_vertical = 0.0;    ///< Sperling, discrete (Welch, Δf = sperling_resolution) [-]
  double wz_lateral_continuous = 0.0, wz_vertical_continuous = 0.0;  ///< 4.42 a_w^0.3 [-]
  std::vector<criteria::MeanComfortZone> zones;  ///< EN 12299 N_MV per complete 300 s zone
  double n_mv = 0.0;  ///< largest zone N_MV [-]; NaN without a complete zone
  criteria::ContinuousComfort continuous;        ///< C_c(t) per axis
  double cc_lateral_max = 0.0, cc_vertical_max = 0.0;  ///< max C_cy, C_cz [m/s²]
  criteria::Spectrum psd_lateral, psd_vertical;  ///< the Welch spectra of Wz [m²/s⁴/Hz]
};

struct RideCase {
  std::string variant;
  double speed = 0.0;  ///< [m/s]
  std::vector<PositionComfort> positions;  ///< empty if the run failed
  double simulated_time = 0.0, wall_time = 0.0;  ///< [s]
  sim::IntegratorStats stats;
  std::optional<time_domain::TimeDomainFailure> failure;
};

struct RideResult {
  std::vector<RideCase> cases;  ///< variant-major, speeds in input order; stops after a failed case
};

/// Called before each case: index, count, "variant speed".
using RideProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

/// The time-domain run of one case (floor points, settling + evaluated record).
time_domain::TimeDomainScenario case_setup(const RideScenario& scenario, const RideVehicle& vehicle, double speed);

/// Throws std::invalid_argument for parameters the model rejects and
/// std::runtime_error when a static equilibrium fails.
RideResult run_ride(const RideScenario& scenario, vehicle::ContactTableStore& tables,
                    const RideProgress& progress = {});

}  // namespace raildyn::ride
