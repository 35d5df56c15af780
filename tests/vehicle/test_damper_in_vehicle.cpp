// The hydraulic yaw damper inside the vehicle gives the same force as on the
// rig for the same stroke history. The vehicle: one body, free in x only, on a
// spring to the track and the production damper (scenarios/data/dampers/production.yaml)
// between the track and the body along x, so the stroke is the body's x. The
// body is so heavy (1e12 kg, k = m ω²) that the damper's force barely moves it:
// x(t) = X sin ωt to within 2e-9 m (checked). The rig: the same damper
// integrated alone with that sine as its stroke.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "damper/hydraulic_damper.hpp"
#include "helpers.hpp"
#include "scenarios/input/damper_loader.hpp"
#include "scenarios/sim/cvode_integrator.hpp"

using namespace raildyn;
using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

constexpr double kAmplitude = 5e-3;                     // X [m]: the ±5 mm of the EN 13802 test (docs/theory/vehicle.md#yaw-damper-target)
constexpr double kOmega = 2.0 * std::numbers::pi * 2.0;  // ω [rad/s]: 2 Hz, peak 63 mm/s, beyond the knee
constexpr double kMass = 1e12;                          // [kg]

/// The damper alone, stroke X sin ωt.
class Rig final : public sim::FirstOrderSystem {
 public:
  explicit Rig(const damper::HydraulicDamper& d) : d_(d) {}
  static damper::StrokeInput stroke(double t) {
    return {t, kAmplitude * std::sin(kOmega * t), kAmplitude * kOmega * std::cos(kOmega * t)};
  }
  std::size_t size() const override { return d_.num_states(); }
  sim::RhsStatus rhs(double t, std::span<const double> z, std::span<double> z_dot) const override {
    return d_.evaluate(stroke(t), z, z_dot).valid ? sim::RhsStatus::ok : sim::RhsStatus::recoverable;
  }
  std::string state_name(std::size_t i) const override { return d_.state_info()[i].name; }
  std::string domain_error(double t, std::span<const double> z) const override { return d_.domain_error(stroke(t), z); }

 private:
  const damper::HydraulicDamper& d_;
};

}  // namespace

TEST(DamperInVehicle, SameForceAsOnTheRigForTheSameStroke) {
  const auto loaded = input::load_damper_file(std::string(RAILDYN_SOURCE_DIR) + "/scenarios/data/dampers/production.yaml");
  const auto& hp = std::get<damper::HydraulicDamperParams>(loaded.params);

  VehicleParams p;
  p.name = "damper on a heavy slider";
  BodyParams b;
  b.name = "slider";
  b.mass = kMass;
  b.inertia = {1.0, 1.0, 1.0};  // no rotation is free
  b.position = {0.0, 0.0, 1.0};
  b.free = {true, false, false, false, false, false};
  p.bodies.push_back(b);
  p.markers.push_back({"anchor", kTrackBody, {-0.5, 0.0, 1.0}});
  p.markers.push_back({"end", "slider", {0.0, 0.0, 1.0}});
  SpringDamperParams spring;
  spring.stiffness = {kMass * kOmega * kOmega, 0.0, 0.0};
  p.elements.push_back({"spring", "spring_damper", "anchor", "end", spring});
  p.elements.push_back({"yaw_damper", "yaw_damper", "anchor", "end", LineDamperParams{hp}});
  const VehicleModel m(p);
  const std::size_t e = 1;
  const StateBlock& blk = m.element_blocks()[e];

  ConstantSpeedSystem vehicle(m, 10.0);
  std::vector<double> y = m.initial_state();  // damper at rest at mid-stroke
  y[m.v_offset()] = kAmplitude * kOmega;      // x = 0, ẋ = Xω: x(t) = X sin ωt
  const damper::HydraulicDamper rig_damper(hp);
  const Rig rig(rig_damper);
  std::vector<double> z(rig_damper.num_states()), z_dot(z.size());
  rig_damper.initial_state(z);

  sim::IntegratorOptions ov, orig;
  // Tight: at rtol 1e-8 and atol 1e-6 of the typical magnitudes the two
  // integrations differ by up to 5 N near the valve openings (integration error:
  // 0.02 N at atol 1e-8, 0.001 N at 1e-10, where it stops falling).
  ov.relative_tolerance = orig.relative_tolerance = 1e-10;
  ov.absolute_tolerances = tolerances(m, 1e-10);
  for (const damper::StateInfo& s : rig_damper.state_info()) orig.absolute_tolerances.push_back(1e-10 * s.typical_magnitude);
  sim::CvodeIntegrator iv(vehicle, 0.0, y, ov), ir(rig, 0.0, z, orig);
  std::vector<double> y_dot(m.size());
  double worst_force = 0.0, worst_stroke = 0.0, peak = 0.0;
  for (int k = 1; k <= 200; ++k) {  // 1 s, two periods, every 5 ms
    const double t = 0.005 * k;
    iv.advance_to(t, y);
    ir.advance_to(t, z);
    m.rhs(vehicle.op(t), y, y_dot, vehicle.workspace());
    const ElementLoad& l = vehicle.workspace().elements[e];
    const double f_rig = rig_damper.evaluate(Rig::stroke(t), z, z_dot).force;
    worst_stroke = std::max(worst_stroke, std::abs(l.stroke - Rig::stroke(t).stroke));
    worst_force = std::max(worst_force, std::abs(l.force - f_rig));
    peak = std::max(peak, std::abs(f_rig));
  }
  std::printf("damper in vehicle vs rig: peak force %.4g N, largest force difference %.3g N, stroke difference %.3g m "
              "(%zu damper states)\n", peak, worst_force, worst_stroke, blk.z_count);
  EXPECT_GT(peak, 10e3);  // beyond the 12 kN knee region of the target (docs/theory/vehicle.md#yaw-damper-target): the nonlinear range is exercised
  // The slider's deviation from the sine: the damper's work per cycle, π F X, over the
  // spring energy ½ k X², is 2πF/(kX) ~ 1e-7 of X per cycle: 1e-9 m in two periods.
  EXPECT_LT(worst_stroke, 2e-9);
  // That stroke difference times the stiffest path from stroke to force (the end
  // joints' 10 MN/m, production.yaml) is 0.02 N; the integrations at rtol 1e-10
  // add ~1e-10 of the force. Bound 0.02 N, 1.4e-6 of the peak.
  EXPECT_LT(worst_force, 0.02);
}
