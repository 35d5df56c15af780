// Tread and flange contact on one wheel (docs/theory/vehicle.md#wheel-rail-forces):
// the wheel load is shared between the two points by a common approach d,
// N_p = K_p (d − gap_p)^1.5, and the loads' components along each point's tilted
// normal balance the applied vertical and lateral loads and the roll moment.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "vehicle/wheelset_contact.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;

namespace {

/// A sample by hand: the left wheel on its tread (δ 0.03 rad at y 0.745 m) and its
/// flange (δ 1.2 rad at y 0.705 m, 20 µm clear), the right wheel on its tread only.
/// K_H = 7e10 N/m^1.5 gives an approach of ≈ 0.1 mm at 70 kN, so both points carry load.
ContactSample two_point_sample() {
  ContactSample s;
  auto point = [](double y, double delta, double gap) {
    ContactPointSample p;
    p.present = true;
    p.gap = gap;
    p.y = y;
    p.z = 0.0;
    p.rolling_radius = 0.43;
    p.contact_angle = delta;
    p.stiffness = 7e10;
    p.a_unit = 1e-4;
    p.b_unit = 1e-4;
    return p;
  };
  s.points[0][0] = point(0.745, 0.03, 0.0);
  s.points[0][1] = point(0.705, 1.2, 2e-5);
  s.points[1][0] = point(-0.745, 0.03, 0.0);
  return s;
}

}  // namespace

// A wheelset pushed left by 30 kN under 137.5 kN of vertical load (no creep law, so only
// normal loads act). Checks, each from the statics of the tilted normals n = (0, ∓sin δ, cos δ):
// (1) the two loads of the left wheel share one approach d (to the fixed iteration's
//     accuracy, below); (2) per wheel Q = Σ N_p cos δ_p and Y = ∓Σ N_p sin δ_p (rail on wheel,
//     toward the centre); (3) the wheelset's vertical balance Q_L + Q_R = W (z̈ = 0 here) and
//     lateral balance m ÿ = F_y + Y_L + Y_R; (4) Y/Q of the flanging wheel lies between
//     tan δ_tread and tan δ_flange, as the load-weighted mix of the two.
TEST(FlangeLoadSharing, TreadAndFlangeLoadsBalanceTheWheelLoadAndLateralForce) {
  WheelsetContactSetup setup;
  setup.mass = 1850.0;
  setup.inertia = {967.0, 123.0, 967.0};
  WheelsetState st;  // centred, no rates: the kinematic z̈ and φ̈ are zero
  st.axle_height = 0.43;
  const ContactSample sample = two_point_sample();
  Vector6 applied = Vector6::Zero();
  const double W = 137.5e3, F = 30e3;
  applied[1] = F;
  applied[2] = -W;
  WheelsetResult r;
  wheelset_contact(setup, st, sample, applied, 50.0, 50.0 / 0.43, 0.0, nullptr, r);

  const PointResult &tread = r.wheels[0].points[0], &flange = r.wheels[0].points[1];
  ASSERT_GT(tread.normal_load, 0.0);
  ASSERT_GT(flange.normal_load, 0.0);
  // The split of the final wheel load N by the common approach: K d^1.5 + K (d − gap)^1.5 = N,
  // solved here by bisection. The model takes its shares from the previous pass's load
  // (kLoadIterations = 2 fixed passes, wheelset_contact.hpp), so its flange load is within
  // 2 % of this, not exact (here 1.1 %: the flange's roll arm moves the wheel load by ~1 %
  // from pass to pass).
  const double k = 7e10, gap = 2e-5, total = tread.normal_load + flange.normal_load;
  double lo = gap, hi = std::cbrt(std::pow(total / k, 2.0));
  for (int i = 0; i < 200; ++i) {
    const double d = 0.5 * (lo + hi);
    (k * std::pow(d, 1.5) + k * std::pow(d - gap, 1.5) > total ? hi : lo) = d;
  }
  const double flange_expected = k * std::pow(0.5 * (lo + hi) - gap, 1.5);
  EXPECT_NEAR(flange.normal_load, flange_expected, 0.02 * flange_expected);
  for (std::size_t w = 0; w < 2; ++w) {
    double q = 0.0, y = 0.0;
    const double toward = (w == 0) ? -1.0 : 1.0;
    for (std::size_t p = 0; p < 2; ++p) {
      if (!sample.points[w][p].present) continue;
      const double n = r.wheels[w].points[p].normal_load, d = sample.points[w][p].contact_angle;
      q += n * std::cos(d);
      y += toward * n * std::sin(d);
    }
    EXPECT_NEAR(r.wheels[w].Q, q, 1e-9 * W) << "wheel " << w;
    EXPECT_NEAR(r.wheels[w].Y, y, 1e-9 * W) << "wheel " << w;
  }
  EXPECT_NEAR(r.wheels[0].Q + r.wheels[1].Q, W, 1e-9 * W);
  EXPECT_NEAR(setup.mass * r.y_acc, F + r.wheels[0].Y + r.wheels[1].Y, 1e-9 * W);
  EXPECT_NEAR(r.sum_y, r.wheels[0].Y + r.wheels[1].Y, 1e-9 * W);
  EXPECT_GT(r.wheels[0].y_over_q, std::tan(0.03));
  EXPECT_LT(r.wheels[0].y_over_q, std::tan(1.2));
  const double mix = (tread.normal_load * std::sin(0.03) + flange.normal_load * std::sin(1.2)) /
                     (tread.normal_load * std::cos(0.03) + flange.normal_load * std::cos(1.2));
  EXPECT_NEAR(r.wheels[0].y_over_q, mix, 1e-12);
}

// With the flange 1 mm clear (more than the approach), the flange carries nothing and the
// tread alone holds the wheel: N_t = Q / cos δ_t.
TEST(FlangeLoadSharing, AClearFlangeCarriesNoLoad) {
  WheelsetContactSetup setup;
  setup.mass = 1850.0;
  setup.inertia = {967.0, 123.0, 967.0};
  WheelsetState st;
  st.axle_height = 0.43;
  ContactSample sample = two_point_sample();
  sample.points[0][1].gap = 1e-3;
  Vector6 applied = Vector6::Zero();
  applied[2] = -137.5e3;
  WheelsetResult r;
  wheelset_contact(setup, st, sample, applied, 50.0, 50.0 / 0.43, 0.0, nullptr, r);
  EXPECT_EQ(r.wheels[0].points[1].normal_load, 0.0);
  EXPECT_NEAR(r.wheels[0].points[0].normal_load, r.wheels[0].Q / std::cos(0.03), 1e-9 * 137.5e3);
}

namespace {

/// A creep law that records what the contact evaluation passes it and returns no force.
class RecordingLaw final : public wheelrail::CreepLaw {
 public:
  mutable std::vector<wheelrail::CreepInput> inputs;
  wheelrail::CreepForce evaluate(const wheelrail::CreepInput& in) const override {
    inputs.push_back(in);
    return {};
  }
  std::string_view type() const override { return "recording"; }
};

}  // namespace

// The Hertz semi-axes passed to the creep law are a = a_unit N^(1/3), b = b_unit N^(1/3)
// with N that point's load: wheelset_contact's own cube root (not glibc's cbrt) against
// std::cbrt, to 1e-15, over wheel loads from 20 N to 20 MN on one and two points.
TEST(FlangeLoadSharing, SemiAxesAreTheUnitOnesTimesTheCubeRootOfTheLoad) {
  WheelsetContactSetup setup;
  setup.mass = 1850.0;
  setup.inertia = {967.0, 123.0, 967.0};
  WheelsetState st;
  st.axle_height = 0.43;
  st.y_dot = 0.01;
  ContactSample sample = two_point_sample();
  sample.points[0][0].a_unit = 1.3e-4;
  sample.points[0][1].b_unit = 0.7e-4;
  const RecordingLaw law;
  std::size_t checked = 0;
  for (double w = 20.0; w < 2e7; w *= 1.37) {
    Vector6 applied = Vector6::Zero();
    applied[1] = 0.2 * w;
    applied[2] = -w;
    law.inputs.clear();
    WheelsetResult r;
    wheelset_contact(setup, st, sample, applied, 50.0, 50.0 / 0.43, 0.0, &law, r);
    for (const wheelrail::CreepInput& in : law.inputs) {
      const double c = std::cbrt(in.normal_load);
      const bool found = std::abs(in.a - 1.3e-4 * c) <= 1e-15 * in.a || std::abs(in.a - 1e-4 * c) <= 1e-15 * in.a;
      EXPECT_TRUE(found) << "N = " << in.normal_load << ", a = " << in.a;
      const bool found_b = std::abs(in.b - 0.7e-4 * c) <= 1e-15 * in.b || std::abs(in.b - 1e-4 * c) <= 1e-15 * in.b;
      EXPECT_TRUE(found_b) << "N = " << in.normal_load << ", b = " << in.b;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}
