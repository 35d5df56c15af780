#pragma once
// The vehicle model as the FirstOrderSystem CVODE integrates (style lesson 2: the
// model computes derivatives, the simulator advances time): T moves along the
// track with a speed profile, constant or a ramp.

#include <span>
#include <string>
#include <vector>

#include "scenarios/sim/first_order_system.hpp"
#include "vehicle/vehicle_model.hpp"

namespace raildyn::vehicle_run {

/// V(t) = initial_speed + acceleration · t; s(t) = start + ∫V dt.
struct SpeedProfile {
  double initial_speed = 0.0;  ///< V(0) [m/s]
  double acceleration = 0.0;   ///< dV/dt [m/s²]; 0: constant speed
  double start = 0.0;          ///< s(0), arc length of T's origin [m]
  double speed(double t) const { return initial_speed + acceleration * t; }
  double position(double t) const { return start + initial_speed * t + 0.5 * acceleration * t * t; }
};

class VehicleSystem final : public sim::FirstOrderSystem {
 public:
  VehicleSystem(const vehicle::VehicleModel& model, SpeedProfile profile)
      : model_(model), profile_(profile), ws_(model.make_workspace()), base_{{}, model.make_workspace(), {}, {}, {}} {}
  std::size_t size() const override { return model_.size(); }
  sim::RhsStatus rhs(double t, std::span<const double> y, std::span<double> y_dot) const override {
    return model_.rhs(op(t), y, y_dot, ws_) ? sim::RhsStatus::ok : sim::RhsStatus::recoverable;
  }
  std::string state_name(std::size_t i) const override { return model_.state_name(i); }
  std::string domain_error(double t, std::span<const double> y) const override {
    return model_.domain_error(op(t), y);
  }
  std::vector<std::pair<std::size_t, std::size_t>> jacobian_pattern() const override {
    return model_.jacobian_pattern();
  }
  /// The force elements' own states (yaw-damper pressures, masses, joint states).
  std::vector<std::size_t> fast_states() const override {
    std::vector<std::size_t> states;
    for (std::size_t i = model_.z_offset(); i < model_.size(); ++i) states.push_back(i);
    return states;
  }
  /// q̇ = v: y = [q | v | z] (VehicleModel).
  std::size_t kinematic_pairs() const override { return model_.num_q(); }
  /// Local path when every state-carrying element joins rigid bodies (yaw dampers between
  /// bogie frame and carbody): a perturbed damper state then re-evaluates that damper only.
  bool begin_fast_perturbations(double t, std::span<const double> y) const override;
  sim::RhsStatus rhs_fast_perturbed(std::span<const double> y_perturbed, std::span<double> y_dot) const override;
  vehicle::Operating op(double t) const { return {t, profile_.position(t), profile_.speed(t)}; }

 private:
  const vehicle::VehicleModel& model_;
  SpeedProfile profile_;
  mutable vehicle::Workspace ws_;  // scratch only: every rhs overwrites it
  // The evaluation begin_fast_perturbations() keeps for rhs_fast_perturbed().
  struct PerturbationBase {
    vehicle::Operating op;
    vehicle::Workspace ws;
    std::vector<double> y, y_dot;
    std::vector<std::size_t> changed;  // scratch: elements whose states differ from y
  };
  mutable PerturbationBase base_;
};

/// CVODE absolute tolerance of each state: factor × rtol × its typical magnitude
/// (VehicleModel::state_info: positions 1 mm, angles 1 mrad, rates 10 mm/s or
/// mrad/s, each damper state its own scale: pressures, fluid masses, ...).
std::vector<double> absolute_tolerances(const vehicle::VehicleModel& model, double relative_tolerance, double factor);

}  // namespace raildyn::vehicle_run
