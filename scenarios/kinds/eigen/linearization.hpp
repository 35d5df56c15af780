#pragma once
// The linear system of a vehicle model at an equilibrium (docs/theory/vehicle.md#linearization,
// rules 1 and 2): the central-difference Jacobian
// with a step per state kind, and the conserved quantities (each hydraulic
// damper's fluid mass) whose gradients are left null vectors of it.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "damper/force_element.hpp"
#include "vehicle/vehicle_model.hpp"

namespace raildyn::eigen {

/// Central-difference steps as fractions of each state's typical magnitude
/// (VehicleModel::state_info), per state kind:
/// - body coordinates (1 mm, 1 mrad, 10 mm/s scales): 1e-5, near the cube root
///   of the double precision's 2.2e-16 (truncation and round-off balanced), far
///   below a bilinear knee (1e-8 m, 1e-7 m/s);
/// - element positions and velocities (a hydraulic damper's end-joint
///   deflection: its 1 mm scale is 10 kN through 10 MN/m): 1e-8, since 1e-7 m
///   of it already changes the chamber pressures by ~1 kPa, the laminar-law
///   switch of a 0.18 mm orifice (with 1e-5, scaling the steps by 10 moved a
///   slow damper eigenvalue by 60 %);
/// - element fluid masses, pressures, volumes, forces, temperatures: 1e-6, where
///   the chamber density, computed from the absolute mass (~0.5 kg), still
///   resolves the step to 1e-6 (at 1e-8 the round-off moved an eigenvalue by 6e-5).
/// The eigen test scales every step by 10 and by 0.1.
double relative_step(bool body_coordinate, damper::StateKind kind);

/// Step of state i [unit of the state] before scaling: relative_step × typical magnitude.
double difference_step(const vehicle::VehicleModel& model, std::size_t i);

/// ∂ẏ/∂y at (op, y), column i by central differences with the step
/// step_scale × difference_step(model, i).
/// Throws std::runtime_error (with the model's reason) if a perturbed state is
/// outside the model's domain.
Eigen::MatrixXd jacobian(const vehicle::VehicleModel& model, const vehicle::Operating& op,
                         const std::vector<double>& y, double step_scale = 1.0);

/// Conserved quantities of the model, one column of `gradient` each: the
/// gradient over y of each hydraulic damper's total fluid mass [kg per state
/// unit] (stroke through the damper's end-point motion), named "<element>/fluid_mass".
struct ConservedQuantities {
  std::vector<std::string> names;
  Eigen::MatrixXd gradient;  ///< size() × names.size()
};

ConservedQuantities conserved_quantities(const vehicle::VehicleModel& model, const vehicle::Operating& op,
                                         const std::vector<double>& y);

}  // namespace raildyn::eigen
