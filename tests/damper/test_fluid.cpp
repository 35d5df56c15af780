// Fluid model of docs/theory/damper.md#oil-and-air: each expected value is either a
// closed form from the manual's equations, an input that must be reproduced, or
// an independent computation (finite differences, round trips).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "damper/fluid.hpp"

namespace raildyn::damper {
namespace {

constexpr double kRoomTemperature = 293.15;  // [K]

// Pressures inside each region for the defaults (P_sat = 1.01325 bar, P_vap = 0.02 bar).
const std::vector<double> kRegionPressures{2e7, 1e6, 1.5e5,   // I
                                           9e4, 3e4, 5e3,     // II
                                           1.5e3, 200.0, 5.0};  // III

double central_bulk_modulus(const FluidAtTemperature& f, double p) {
  const double h = 1e-5 * p;
  const double drho_dp = (f.density(p + h) - f.density(p - h)) / (2.0 * h);
  return f.density(p) / drho_dp;  // eq. (14)
}

TEST(Fluid, WaltherReproducesItsTwoInputPoints) {
  // Expected: the two supplier points given as parameters (eqs. 36-37 pass through them).
  const FluidParams p;
  const Fluid fluid(p);
  EXPECT_NEAR(fluid.liquid_kinematic_viscosity(p.viscosity_temperature_1), p.viscosity_1,
              1e-12 * p.viscosity_1);
  EXPECT_NEAR(fluid.liquid_kinematic_viscosity(p.viscosity_temperature_2), p.viscosity_2,
              1e-12 * p.viscosity_2);
  // Between the points the viscosity falls monotonically.
  EXPECT_LT(fluid.liquid_kinematic_viscosity(350.0), p.viscosity_1);
  EXPECT_GT(fluid.liquid_kinematic_viscosity(350.0), p.viscosity_2);
}

TEST(Fluid, HaywardRangeMatchesThePaper) {
  // Expected: docs/theory/damper.md#liquid-bulk-modulus, eq. (25), and its note "about 10 000-11 200 bar for ν20 = 10-150 cSt":
  // (1.30 + 0.15 log10 ν20) · 10⁵ psi with 1 psi = 6894.757 Pa.
  const double b10 = hayward_bulk_modulus_20c(10e-6);
  const double b150 = hayward_bulk_modulus_20c(150e-6);
  EXPECT_NEAR(b10, 1.45 * 689.4757e6, 1e3);
  EXPECT_NEAR(b150, (1.30 + 0.15 * std::log10(150.0)) * 689.4757e6, 1e3);
  EXPECT_GT(b10, 0.99e9);
  EXPECT_LT(b10, 1.01e9);
  EXPECT_GT(b150, 1.11e9);
  EXPECT_LT(b150, 1.13e9);
  // The default oil (ν20 from Walther) lies inside that range, and Hayward's
  // temperature factor 10^(−c_T ΔT) applies away from 20 °C.
  const Fluid fluid{FluidParams{}};
  const double b20 = fluid.liquid_bulk_modulus(kRoomTemperature);
  EXPECT_GT(b20, b10);
  EXPECT_LT(b20, b150);
  EXPECT_NEAR(fluid.liquid_bulk_modulus(kRoomTemperature + 30.0), b20 * std::pow(10.0, -0.0019 * 30.0),
              1e-9 * b20);
}

TEST(Fluid, GivenLiquidBulkModulusIsUsedDirectly) {
  FluidParams p;
  p.liquid_bulk_modulus = 1.5e9;
  const Fluid fluid(p);
  EXPECT_EQ(fluid.at(350.0).liquid_bulk_modulus(), 1.5e9);
  EXPECT_EQ(fluid.at(350.0).properties(5e6).bulk_modulus, 1.5e9);  // eq. (24)
}

TEST(Fluid, RegionsFollowTheSaturationAndVapourPressures) {
  const FluidAtTemperature f = Fluid(FluidParams{}).at(kRoomTemperature);
  EXPECT_EQ(f.region(1.5e5), FluidRegion::dissolved);
  EXPECT_EQ(f.region(101325.0), FluidRegion::dissolved);
  EXPECT_EQ(f.region(5e4), FluidRegion::release);
  EXPECT_EQ(f.region(2000.0), FluidRegion::release);
  EXPECT_EQ(f.region(1999.0), FluidRegion::vapour);
}

void expect_consistent_bulk_modulus(const FluidParams& params) {
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  for (double p : kRegionPressures) {
    // Expected: B = ρ dP/dρ (eq. 14) by central differences of ρ(P).
    EXPECT_NEAR(f.properties(p).bulk_modulus, central_bulk_modulus(f, p),
                1e-6 * f.properties(p).bulk_modulus)
        << "P = " << p << " Pa";
    // bulk_modulus() alone, the damper's chamber B: the same law, so bit for bit.
    EXPECT_NEAR(f.bulk_modulus(p), central_bulk_modulus(f, p), 1e-6 * f.bulk_modulus(p)) << "P = " << p << " Pa";
    EXPECT_EQ(f.bulk_modulus(p), f.properties(p).bulk_modulus) << "P = " << p << " Pa";
  }
}

TEST(Fluid, BulkModulusAloneEqualsThePropertiesOneAtEveryPressure) {
  // Also below 1 Pa (evaluated at 1 Pa) and without air release (B_l everywhere).
  FluidParams pure;
  pure.air_release = false;
  for (const FluidParams& params : {FluidParams{}, pure}) {
    const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
    std::vector<double> pressures = kRegionPressures;
    pressures.insert(pressures.end(), {101325.0, 2000.0, 1.0, 0.0, -1e5});
    for (double p : pressures)
      EXPECT_EQ(f.bulk_modulus(p), f.properties(p).bulk_modulus) << "P = " << p << " Pa";
  }
}

TEST(Fluid, BulkModulusIsConsistentWithDensityInAllRegions) {
  expect_consistent_bulk_modulus(FluidParams{});
}

TEST(Fluid, BulkModulusIsConsistentWithDensityWithSmoothRelease) {
  FluidParams p;
  p.smooth_release = true;
  expect_consistent_bulk_modulus(p);
}

TEST(Fluid, BulkModulusIsConsistentWithAPolytropicGas) {
  FluidParams p;
  p.gas_polytropic_index = 1.4;
  expect_consistent_bulk_modulus(p);
}

TEST(Fluid, DensityIsContinuousAtTheRegionBoundaries) {
  // Expected: ρ continuous at P_sat and P_vap (docs/theory/damper.md#pressure-regions): a step ε below the
  // boundary moves ρ only by the slope, ρ ε/B (B = 2000 Pa just below P_vap), plus round-off.
  const FluidParams params;
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  const double eps = 1e-6;  // [Pa]
  for (double boundary : {params.saturation_pressure, params.vapour_pressure}) {
    const double below = f.density(boundary - eps);
    const double at = f.density(boundary);
    const double slope_bound = 1.01 * at * eps / f.properties(boundary - eps).bulk_modulus;
    EXPECT_NEAR(below, at, slope_bound + 1e-13 * at) << "boundary " << boundary << " Pa";
    const double gas_below = f.properties(boundary - 1e-6).gas_fraction;
    EXPECT_NEAR(gas_below, f.properties(boundary).gas_fraction, 1e-9);
  }
  EXPECT_EQ(f.properties(params.saturation_pressure).gas_fraction, 0.0);
}

TEST(Fluid, BulkModulusJumpsAtTheBoundariesAsThePaperModel) {
  // Expected ratios in closed form from eqs. (24), (32) and (35), with V_liq(P_sat = P_atm) = 1:
  // at P_sat: B_l / B_II = 1 + B_l V_g(P_sat)/(P_sat − P_vap);
  // at P_vap: B_II / (n P_vap) = V/(P_vap V_liq/B_l + V_g + P_vap V_g/(P_sat − P_vap)), X = 1,
  // V_g = V_g0 (T/T0) (P_atm/P_vap), V = V_liq + V_g. docs/theory/damper.md#pressure-regions quotes ≈ ×12 and ×19.
  const FluidParams params;
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  const double b_l = f.liquid_bulk_modulus();
  const double range = params.saturation_pressure - params.vapour_pressure;
  const double v_g0 = params.gas_fraction / (1.0 - params.gas_fraction) * kRoomTemperature / kZeroCelsius;
  const double sat_ratio = 1.0 + b_l * v_g0 / range;
  const double v_g = v_g0 * kAtmosphericPressure / params.vapour_pressure;
  const double v_liq = std::exp(-(params.vapour_pressure - kAtmosphericPressure) / b_l);
  const double vap_ratio = (v_liq + v_g) / (params.vapour_pressure * v_liq / b_l + v_g +
                                            params.vapour_pressure * v_g / range);
  const double b_sat_above = f.properties(params.saturation_pressure).bulk_modulus;
  const double b_sat_below = f.properties(params.saturation_pressure - 1e-6).bulk_modulus;
  const double b_vap_above = f.properties(params.vapour_pressure).bulk_modulus;
  const double b_vap_below = f.properties(params.vapour_pressure - 1e-6).bulk_modulus;
  EXPECT_NEAR(b_sat_above / b_sat_below, sat_ratio, 1e-6 * sat_ratio);
  EXPECT_NEAR(b_vap_above / b_vap_below, vap_ratio, 1e-6 * vap_ratio);
  EXPECT_NEAR(b_sat_above / b_sat_below, 12.0, 1.0);
  EXPECT_NEAR(b_vap_above / b_vap_below, 19.0, 1.0);
}

TEST(Fluid, SmoothReleaseMakesTheBulkModulusContinuousAtSaturation) {
  // Expected: with X = 3s² − 2s³, dX/dP = 0 at s = 0, so B → B_l from below.
  FluidParams params;
  params.smooth_release = true;
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  EXPECT_NEAR(f.properties(params.saturation_pressure - 1e-3).bulk_modulus, f.liquid_bulk_modulus(),
              1e-4 * f.liquid_bulk_modulus());
}

void expect_round_trip(const FluidParams& params, double p_min, double p_max) {
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double p = p_min * std::pow(p_max / p_min, static_cast<double>(i) / n);
    EXPECT_NEAR(f.pressure(f.density(p)), p, 1e-10 * p) << "P = " << p << " Pa";
  }
}

TEST(Fluid, PressureOfDensityInvertsDensityInAllRegions) {
  // Expected: P(ρ(P)) = P to 1e-10 relative (the brief), from 2 Pa to 50 MPa.
  expect_round_trip(FluidParams{}, 2.0, 5e7);
  FluidParams smooth;
  smooth.smooth_release = true;
  expect_round_trip(smooth, 2.0, 5e7);
  FluidParams polytropic;
  polytropic.gas_polytropic_index = 1.3;
  polytropic.gas_fraction = 0.002;
  expect_round_trip(polytropic, 2.0, 5e7);
}

TEST(Fluid, ReleaseRegionInverseIsExactToTheRoundingOfTheDensity) {
  // Region II inverts by Newton: expected |P(ρ(P)) − P| within a few ulps of ρ carried
  // through dP/dρ = B/ρ, 4 ε (B + P), P_vap to P_sat, whichever step the iteration stops.
  FluidParams smooth;
  smooth.smooth_release = true;
  FluidParams polytropic;
  polytropic.gas_polytropic_index = 1.3;
  polytropic.gas_fraction = 0.002;
  for (const FluidParams& params : {FluidParams{}, smooth, polytropic}) {
    const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
    const double p_min = 1.0001 * params.vapour_pressure, p_max = 0.9999 * params.saturation_pressure;
    const int n = 1000;
    for (int i = 0; i <= n; ++i) {
      const double p = p_min * std::pow(p_max / p_min, static_cast<double>(i) / n);
      const double tolerance = 4.0 * 2.2e-16 * (f.properties(p).bulk_modulus + p);
      EXPECT_NEAR(f.pressure(f.density(p)), p, tolerance) << "P = " << p << " Pa";
    }
  }
}

TEST(Fluid, PureLiquidWithoutAirReleaseReachesNegativePressures) {
  // Expected: air_release = false is eq. (23)-(24) at every pressure: B = B_l and
  // ρ = m_fluid exp((P − P_atm)/B_l), so P(ρ) may be negative.
  FluidParams params;
  params.air_release = false;
  const FluidAtTemperature f = Fluid(params).at(kRoomTemperature);
  const double m_fluid = params.liquid_density + params.gas_density * params.gas_fraction / (1.0 - params.gas_fraction);
  for (double p : {-5e5, -1e3, 500.0, 1e5, 5e6}) {
    const FluidProperties props = f.properties(p);
    EXPECT_EQ(props.bulk_modulus, f.liquid_bulk_modulus());
    EXPECT_EQ(props.gas_fraction, 0.0);
    EXPECT_NEAR(props.density, m_fluid * std::exp((p - kAtmosphericPressure) / f.liquid_bulk_modulus()),
                1e-12 * props.density);
    EXPECT_NEAR(f.pressure(props.density), p, 1e-6);
  }
}

TEST(Fluid, ViscosityFollowsTheRegions) {
  // Expected: eq. (38) μ = ρ_l0 ν_liq(T) in region I, (41) μ_gas in region III,
  // (39)-(40) a volume-weighted mean in between; ν = μ/ρ.
  const FluidParams params;
  const Fluid fluid(params);
  const FluidAtTemperature f = fluid.at(kRoomTemperature);
  const double mu_liq = params.liquid_density * fluid.liquid_kinematic_viscosity(kRoomTemperature);
  EXPECT_NEAR(f.properties(5e5).dynamic_viscosity, mu_liq, 1e-14);
  EXPECT_EQ(f.properties(100.0).dynamic_viscosity, params.gas_viscosity);
  const FluidProperties mid = f.properties(1e4);
  const double expected_mid = (1.0 - mid.gas_fraction) * mu_liq + mid.gas_fraction * params.gas_viscosity;
  EXPECT_NEAR(mid.dynamic_viscosity, expected_mid, 1e-12);
  EXPECT_NEAR(mid.kinematic_viscosity, mid.dynamic_viscosity / mid.density, 1e-18);
}

TEST(Fluid, PropertiesAreFiniteAtZeroAndNegativePressure) {
  // docs/theory/damper.md#pressure-regions: evaluate with max(P, 1 Pa), never NaN.
  const FluidAtTemperature f = Fluid(FluidParams{}).at(kRoomTemperature);
  for (double p : {0.0, -1e5}) {
    const FluidProperties props = f.properties(p);
    EXPECT_TRUE(std::isfinite(props.density) && props.density > 0.0);
    EXPECT_EQ(props.bulk_modulus, 1.0 * FluidParams{}.gas_polytropic_index);
  }
}

TEST(Fluid, InvalidParametersAreRejectedByName) {
  FluidParams p;
  p.vapour_pressure = 2e5;  // above P_sat
  try {
    Fluid{p};
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fluid.saturation_pressure"), std::string::npos) << e.what();
  }
  FluidParams q;
  q.viscosity_2 = 20e-6;  // more viscous when hotter
  EXPECT_THROW(Fluid{q}, std::invalid_argument);
}

}  // namespace
}  // namespace raildyn::damper
