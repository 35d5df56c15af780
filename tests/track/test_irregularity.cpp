#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "track/irregularity.hpp"
#include "track/irregularity_file.hpp"

namespace raildyn::track {
namespace {

Irregularity quadratic_track() {
  // Non-uniform grid; channels quadratic in s, which the not-a-knot spline reproduces.
  std::vector<double> s{0.0, 0.3, 0.5, 1.1, 1.2, 2.0, 2.7};
  std::array<std::vector<double>, channel_count> v;
  for (double x : s) {
    v[0].push_back(1e-3 * (x * x - 2.0 * x));
    v[1].push_back(2e-3 * (0.5 - x * x));
    v[2].push_back(1e-3 * x);
    v[3].push_back(1e-4 * x * x);
  }
  return Irregularity(s, v);
}

TEST(Irregularity, InterpolationExactForQuadratics) {
  const Irregularity irr = quadratic_track();
  for (double x = 0.0; x <= 2.7; x += 0.0917) {
    EXPECT_NEAR(irr.value(Channel::alignment, x), 1e-3 * (x * x - 2.0 * x), 1e-17) << x;
    EXPECT_NEAR(irr.value(Channel::vertical, x), 2e-3 * (0.5 - x * x), 1e-17) << x;
    EXPECT_NEAR(irr.slope(Channel::vertical, x), -4e-3 * x, 1e-15) << x;
    EXPECT_NEAR(irr.slope(Channel::gauge, x), 2e-4 * x, 1e-16) << x;
  }
  EXPECT_THROW(static_cast<void>(irr.value(Channel::vertical, 2.71)), std::out_of_range);
}

// The not-a-knot cubic spline reproduces any cubic on any grid (de Boor, ch. IV), its
// second derivative included; and its second derivative is continuous at every sample
// (C²), which is what a vehicle integrator needs from its inputs.
TEST(Irregularity, SplineExactForCubicsAndTwiceContinuous) {
  std::vector<double> s{0.0, 0.3, 0.5, 1.1, 1.2, 2.0, 2.7, 3.0};
  std::array<std::vector<double>, channel_count> v;
  auto cubic = [](double x) { return 1e-3 * (x * x * x - 2.0 * x * x + 0.5 * x - 0.1); };
  for (double x : s) {
    v[0].push_back(cubic(x));
    v[1].push_back(std::sin(3.0 * x) * 1e-3);  // not a cubic: for the continuity check
    v[2].push_back(0.0);
    v[3].push_back(0.0);
  }
  const Irregularity irr(s, v);
  for (double x = 0.0; x <= 3.0; x += 0.0917) {
    EXPECT_NEAR(irr.value(Channel::alignment, x), cubic(x), 1e-16) << x;
    EXPECT_NEAR(irr.slope(Channel::alignment, x), 1e-3 * (3 * x * x - 4 * x + 0.5), 1e-15) << x;
    EXPECT_NEAR(irr.curvature(Channel::alignment, x), 1e-3 * (6 * x - 4), 1e-14) << x;
  }
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double below = irr.curvature(Channel::vertical, s[i] - 1e-12);
    const double above = irr.curvature(Channel::vertical, s[i] + 1e-12);
    EXPECT_NEAR(below, above, 1e-9 * std::max(1e-3, std::abs(below))) << "node " << i;
  }
}

// at(s) is the one-search form the vehicle uses: the same numbers as value, slope and
// curvature for every channel, on the samples (interval bounds) and between them, the
// cubic reproduced through it too; outside the track it throws like them.
TEST(Irregularity, AtGivesEveryChannelAsTheSingleCalls) {
  const Irregularity irr = quadratic_track();
  for (double x : {0.0, 0.3, 0.31, 0.5, 1.15, 1.2, 2.0, 2.69, 2.7}) {
    const auto all = irr.at(x);
    for (const Channel c : all_channels) {
      EXPECT_EQ(all[index(c)].value, irr.value(c, x)) << channel_name(c) << " at " << x;
      EXPECT_EQ(all[index(c)].slope, irr.slope(c, x)) << channel_name(c) << " at " << x;
      EXPECT_EQ(all[index(c)].curvature, irr.curvature(c, x)) << channel_name(c) << " at " << x;
    }
    EXPECT_NEAR(all[index(Channel::alignment)].curvature, 2e-3, 1e-14) << x;  // d²/ds² of 1e-3 (s² − 2 s)
  }
  EXPECT_THROW(static_cast<void>(irr.at(-0.01)), std::out_of_range);
  EXPECT_THROW(static_cast<void>(irr.at(2.71)), std::out_of_range);
}

// interval() guesses the sample interval from the mean spacing and corrects it a step or
// two, falling back to a binary search: on a uniform grid (the guess path) and on one with a
// dense cluster (the guess many intervals off: the fallback). The data zigzag, so each piece
// is a different cubic and a wrong interval extrapolates the wrong one. Reference: at every
// sample the sample value; inside an interval the Hermite cubic of its two end values and
// the node slopes (which the spline gives at the nodes whichever neighbouring piece is used).
TEST(Irregularity, FindsTheIntervalOnUniformAndClusteredGrids) {
  std::vector<double> uniform, clustered;
  for (int i = 0; i <= 40; ++i) uniform.push_back(0.25 * i);
  for (int i = 0; i <= 30; ++i) clustered.push_back(0.01 * i);  // 0 .. 0.3 m, dense
  for (int i = 1; i <= 10; ++i) clustered.push_back(0.3 + 1.0 * i);  // .. 10.3 m, sparse
  for (const std::vector<double>* grid : {&uniform, &clustered}) {
    std::array<std::vector<double>, channel_count> v;
    for (std::size_t i = 0; i < grid->size(); ++i) {
      v[0].push_back((i % 2 ? 1.0 : -1.0) * 1e-3 * (1.0 + 0.1 * static_cast<double>(i)));  // [m]
      for (std::size_t c = 1; c < channel_count; ++c) v[c].push_back(0.0);
    }
    const Irregularity irr(*grid, v);
    const std::vector<double>& x = *grid;
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(irr.value(Channel::alignment, x[i]), v[0][i], 1e-15) << x[i];
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      const double h = x[i + 1] - x[i];
      const double m0 = irr.slope(Channel::alignment, x[i]), m1 = irr.slope(Channel::alignment, x[i + 1]);
      for (double t : {0.3, 0.5, 0.9}) {
        const double t2 = t * t, t3 = t2 * t;
        const double hermite = (2 * t3 - 3 * t2 + 1) * v[0][i] + (t3 - 2 * t2 + t) * h * m0 +
                               (-2 * t3 + 3 * t2) * v[0][i + 1] + (t3 - t2) * h * m1;
        EXPECT_NEAR(irr.value(Channel::alignment, x[i] + t * h), hermite, 1e-12) << x[i] + t * h;
      }
    }
  }
}

TEST(Irregularity, PerRailFromChannels) {
  const Irregularity irr = quadratic_track();
  const double x = 1.0;
  const RailIrregularity r = irr.rails(x);
  const double ya = 1e-3 * (x * x - 2.0 * x);
  const double zv = 2e-3 * (0.5 - x * x);
  const double th = 1e-3 * x;
  const double g = 1e-4 * x * x;
  EXPECT_NEAR(r.y_left, ya + g / 2, 1e-17);
  EXPECT_NEAR(r.y_right, ya - g / 2, 1e-17);
  EXPECT_NEAR(r.z_left, zv + 0.75 * th, 1e-17);
  EXPECT_NEAR(r.z_right, zv - 0.75 * th, 1e-17);
  EXPECT_NEAR(irr.rail_slopes(x).z_left - irr.rail_slopes(x).z_right, 1.5e-3, 1e-15);
}

TEST(Irregularity, RejectsBadSamples) {
  std::array<std::vector<double>, channel_count> v{std::vector<double>{0, 0, 0}, {0, 0, 0},
                                                   {0, 0, 0}, {0, NAN, 0}};
  EXPECT_THROW(Irregularity({0.0, 1.0, 2.0}, v), std::invalid_argument);
  v[3][1] = 0.0;
  EXPECT_THROW(Irregularity({0.0, 1.0, 1.0}, v), std::invalid_argument);
}

Irregularity parse(const std::string& text) {
  std::istringstream in(text);
  return parse_irregularity_csv(in, "track.csv");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IrregularityFile, ReadsUnitsAndColumnOrder) {
  const Irregularity irr = parse(
      "# measured\n"
      "s [m], vertical [m], alignment [mm], gauge [mm], cross_level [mrad]\r\n"
      "0.0, 0.001, 2, 3, 4\n"
      "\n"
      "0.5, -0.001, -2, -3, -4\n");
  ASSERT_EQ(irr.s().size(), 2U);
  EXPECT_DOUBLE_EQ(irr.samples(Channel::vertical)[0], 0.001);
  EXPECT_DOUBLE_EQ(irr.samples(Channel::alignment)[0], 0.002);
  EXPECT_DOUBLE_EQ(irr.samples(Channel::gauge)[1], -0.003);
  EXPECT_DOUBLE_EQ(irr.samples(Channel::cross_level)[1], -0.004);
}

TEST(IrregularityFile, NaNNamesLineColumnAndField) {
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mrad], gauge [mm]\n"
                     "0, 1, 2, 3, 4\n"
                     "1, 1, nan, 3, 4\n"),
            "track.csv:3:7: vertical: expected a finite number, got 'nan'");
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mrad], gauge [mm]\n"
                     "0, 1, 2, 3, 4\n"
                     "1, 1, 2, x3, 4\n"),
            "track.csv:3:10: cross_level: expected a finite number, got 'x3'");
}

TEST(IrregularityFile, NonIncreasingSNamesBothLines) {
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mrad], gauge [mm]\n"
                     "0, 1, 2, 3, 4\n"
                     "0.5, 1, 2, 3, 4\n"
                     "0.5, 1, 2, 3, 4\n"),
            "track.csv:4:1: s: expected > 0.5 m (line 3), got 0.5");
}

TEST(IrregularityFile, MissingOrWrongUnits) {
  EXPECT_EQ(error_of("s [m], alignment, vertical [mm], cross_level [mrad], gauge [mm]\n0,1,2,3,4\n"),
            "track.csv:1:8: header: alignment: expected a unit [m] or [mm], got 'alignment'");
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mm], gauge [mm]\n"),
            "track.csv:1:39: header: cross_level: expected unit [rad] or [mrad], got [mm]");
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mrad]\n0,1,2,3\n"),
            "track.csv:1: header: expected a column 'gauge', none found");
  EXPECT_EQ(error_of("s [m], alignment [mm], vertical [mm], cross_level [mrad], gauge [mm]\n0, 1, 2, 3\n"),
            "track.csv:2: expected 5 fields, got 4");
}

TEST(IrregularityFile, WriteReadRoundTripAndMissingFile) {
  const Irregularity irr = quadratic_track();
  const auto path = std::filesystem::temp_directory_path() / "raildyn_test_track_roundtrip.csv";
  write_irregularity_csv(path, irr);
  const Irregularity back = read_irregularity_csv(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.s(), irr.s());
  for (const Channel c : all_channels) {
    for (std::size_t i = 0; i < irr.s().size(); ++i) {
      EXPECT_NEAR(back.samples(c)[i], irr.samples(c)[i], 1e-18);
    }
  }
  EXPECT_THROW(read_irregularity_csv("/nonexistent/track.csv"), FileError);
}

}  // namespace
}  // namespace raildyn::track
