#pragma once
// Test helpers: a central-difference Jacobian of the model and an FirstOrderSystem
// adapter at constant speed (s = V t) for CVODE.

#include <Eigen/Dense>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/sim/first_order_system.hpp"
#include "vehicle/vehicle_model.hpp"

namespace raildyn::vehicle::testing {

/// ∂ẏ/∂y by central differences with steps h_i = rel · typical magnitude of state i.
inline Eigen::MatrixXd jacobian(const VehicleModel& m, const Operating& op, const std::vector<double>& y0,
                                double rel = 1e-4) {
  const auto n = static_cast<Eigen::Index>(m.size());
  Eigen::MatrixXd j(n, n);
  Workspace ws = m.make_workspace();
  std::vector<double> y = y0, fp(m.size()), fm(m.size());
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const double h = rel * m.state_info(ku).typical_magnitude;
    y[ku] = y0[ku] + h;
    if (!m.rhs(op, y, fp, ws)) throw std::runtime_error("jacobian: " + m.domain_error(op, y));
    y[ku] = y0[ku] - h;
    if (!m.rhs(op, y, fm, ws)) throw std::runtime_error("jacobian: " + m.domain_error(op, y));
    y[ku] = y0[ku];
    for (Eigen::Index r = 0; r < n; ++r)
      j(r, k) = (fp[static_cast<std::size_t>(r)] - fm[static_cast<std::size_t>(r)]) / (2 * h);
  }
  return j;
}

/// The model at constant speed V on the track from s0: s = s0 + V t.
class ConstantSpeedSystem final : public sim::FirstOrderSystem {
 public:
  ConstantSpeedSystem(const VehicleModel& m, double speed, double s0 = 0.0)
      : m_(m), v_(speed), s0_(s0), ws_(m.make_workspace()) {}
  std::size_t size() const override { return m_.size(); }
  sim::RhsStatus rhs(double t, std::span<const double> y, std::span<double> y_dot) const override {
    return m_.rhs(op(t), y, y_dot, ws_) ? sim::RhsStatus::ok : sim::RhsStatus::recoverable;
  }
  std::string state_name(std::size_t i) const override { return m_.state_name(i); }
  std::string domain_error(double t, std::span<const double> y) const override { return m_.domain_error(op(t), y); }
  Operating op(double t) const { return {t, s0_ + v_ * t, v_}; }
  Workspace& workspace() const { return ws_; }

 private:
  const VehicleModel& m_;
  double v_, s0_;
  mutable Workspace ws_;  // scratch only: every rhs overwrites it
};

/// Absolute tolerances per state: atol_rel × typical magnitude.
inline std::vector<double> tolerances(const VehicleModel& m, double atol_rel) {
  std::vector<double> a(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) a[i] = atol_rel * m.state_info(i).typical_magnitude;
  return a;
}

}  // namespace raildyn::vehicle::testing
