#pragma once
// What the simulator integrates: a first-order system y' = f(t, y) that a
// scenario assembles from its models. The system computes derivatives; the
// simulator (CvodeIntegrator) advances time.

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace raildyn::sim {

/// Result of one right-hand-side evaluation.
enum class RhsStatus {
  ok,
  recoverable,  ///< states outside a model's domain: the integrator retries with a smaller step
};

class FirstOrderSystem {
 public:
  virtual ~FirstOrderSystem() = default;
  /// Number of states; fixed.
  virtual std::size_t size() const = 0;
  /// y' = f(t, y). Must be deterministic and free of hidden mutable state.
  virtual RhsStatus rhs(double t, std::span<const double> y, std::span<double> y_dot) const = 0;
  /// "element/state" name of state i, for failure reports.
  virtual std::string state_name(std::size_t i) const = 0;
  /// Why the states are outside a model's domain at t (empty if they are not).
  virtual std::string domain_error(double t, std::span<const double> y) const = 0;
  /// Structural nonzeros (row i, column j) of ∂f_i/∂y_j, the same at every (t, y).
  /// Empty (the default): unknown, and the integrator uses a dense Jacobian.
  virtual std::vector<std::pair<std::size_t, std::size_t>> jacobian_pattern() const { return {}; }
  /// States whose Jacobian columns change fast (switching valves, friction): after
  /// a failed Newton iteration the sparse path refreshes only their columns, the
  /// others every few hundred steps. Empty (the default): every refresh is full.
  virtual std::vector<std::size_t> fast_states() const { return {}; }
  /// k > 0: the first k states are positions whose derivatives are exactly the next k
  /// states (f_i = y_{k+i}, i < k). The BDF Newton solve then eliminates them
  /// (kinematic_reduction.hpp). 0 (the default): no such structure.
  virtual std::size_t kinematic_pairs() const { return 0; }
  /// Optional cheap path for the Jacobian columns of fast_states(). A system that can
  /// update f locally when only fast states change overrides both: after
  /// begin_fast_perturbations(t, y) returned true, rhs_fast_perturbed(y_p, f) gives
  /// f(t, y_p) for any y_p that differs from y only in fast states, computing only what
  /// those states change (the vehicle re-evaluates the force elements that own them).
  /// begin_ evaluates f(t, y) once and keeps what it needs; false (the default): no local
  /// path at this (t, y), use rhs(). Results equal rhs()'s up to rounding.
  virtual bool begin_fast_perturbations(double /*t*/, std::span<const double> /*y*/) const { return false; }
  virtual RhsStatus rhs_fast_perturbed(std::span<const double> y_perturbed, std::span<double> y_dot) const;
};

inline RhsStatus FirstOrderSystem::rhs_fast_perturbed(std::span<const double>, std::span<double>) const {
  throw std::logic_error("FirstOrderSystem::rhs_fast_perturbed called without a local path (begin_fast_perturbations "
                         "returned false)");
}

}  // namespace raildyn::sim
