#include "scenarios/vehicle_run/vehicle_system.hpp"

#include <algorithm>
#include <stdexcept>

namespace raildyn::vehicle_run {

bool VehicleSystem::begin_fast_perturbations(double t, std::span<const double> y) const {
  const auto& blocks = model_.element_blocks();
  for (std::size_t e = 0; e < blocks.size(); ++e)
    if (blocks[e].z_count > 0 && !model_.element_on_rigid_bodies(e)) return false;
  base_.op = op(t);
  base_.y.assign(y.begin(), y.end());
  base_.y_dot.resize(y.size());
  return model_.rhs(base_.op, y, base_.y_dot, base_.ws);
}

sim::RhsStatus VehicleSystem::rhs_fast_perturbed(std::span<const double> y_perturbed, std::span<double> y_dot) const {
  if (base_.y.size() != y_perturbed.size())
    throw std::logic_error("VehicleSystem::rhs_fast_perturbed before begin_fast_perturbations");
  const auto& blocks = model_.element_blocks();
  base_.changed.clear();
  for (std::size_t e = 0; e < blocks.size(); ++e) {
    const auto begin = y_perturbed.begin() + static_cast<std::ptrdiff_t>(blocks[e].z_begin);
    if (blocks[e].z_count > 0 &&
        !std::equal(begin, begin + static_cast<std::ptrdiff_t>(blocks[e].z_count),
                    base_.y.begin() + static_cast<std::ptrdiff_t>(blocks[e].z_begin)))
      base_.changed.push_back(e);
  }
  return model_.rhs_after_element_states(base_.op, base_.ws, base_.y_dot, y_perturbed, base_.changed, y_dot)
             ? sim::RhsStatus::ok
             : sim::RhsStatus::recoverable;
}

std::vector<double> absolute_tolerances(const vehicle::VehicleModel& model, double relative_tolerance, double factor) {
  std::vector<double> a(model.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = factor * relative_tolerance * model.state_info(i).typical_magnitude;
  return a;
}

}  // namespace raildyn::vehicle_run
