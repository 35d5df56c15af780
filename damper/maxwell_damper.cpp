#include "damper/maxwell_damper.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>

namespace raildyn::damper {
namespace {

constexpr double kLinearReferenceVelocity = 0.1;  // [m/s]: scale of the linear law's reference force

void add(ParameterErrors& errors, std::string field, std::string message) {
  errors.emplace_back("Maxwell damper", std::move(field), std::move(message));
}

void require_positive(ParameterErrors& errors, std::string field, double value, std::string_view unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    add(errors, std::move(field), expected_got("> 0 " + std::string(unit), value, unit));
}

std::string indexed(std::string_view field, std::size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

void check_table(const TableDashpotParams& t, ParameterErrors& errors) {
  const std::size_t n = t.velocities.size();
  if (n < 2) {
    add(errors, "table.velocities",
        "expected a list of at least 2 velocities through 0, e.g. [0 m/s, 0.01 m/s, 0.1 m/s], got " +
            std::to_string(n));
    return;
  }
  if (t.forces.size() != n) {
    add(errors, "table.forces",
        "expected as many forces as velocities (" + std::to_string(n) + "), got " + std::to_string(t.forces.size()));
    return;
  }
  // The first entry out of order in each list (entry i, 0-based).
  bool ordered = true;
  for (const auto& [field, values, unit, what] :
       {std::tuple{"table.velocities", &t.velocities, "m/s", "velocities"},
        std::tuple{"table.forces", &t.forces, "N", "forces (a positive minimum slope, so that the dashpot velocity "
                                                   "f^-1(F) is Lipschitz)"}}) {
    for (std::size_t i = 0; i < n; ++i) {
      const double v = (*values)[i];
      if (!std::isfinite(v)) {
        add(errors, indexed(field, i), expected_got(std::string("a finite ") + unit, v));
        ordered = false;
        break;
      }
      if (i > 0 && !(v > (*values)[i - 1])) {
        add(errors, indexed(field, i),
            expected_got(std::string("strictly increasing ") + what + ", > the previous entry " +
                             number((*values)[i - 1]) + " " + unit,
                         v, unit));
        ordered = false;
        break;
      }
    }
  }
  if (!ordered) return;
  std::optional<std::size_t> origin;
  for (std::size_t i = 0; i < n; ++i)
    if (t.velocities[i] == 0.0) origin = i;
  if (!origin) {
    add(errors, "table.velocities",
        expected_got("a point at 0 m/s (f(0) = 0; a table with velocities >= 0 only is mirrored to compression)",
                     t.velocities.front(), "m/s") +
            " as the first velocity");
  } else if (t.forces[*origin] != 0.0) {
    add(errors, indexed("table.forces", *origin), expected_got("0 N at 0 m/s (f(0) = 0)", t.forces[*origin], "N"));
  } else if (!(t.velocities.back() > 0.0)) {
    add(errors, "table.velocities",
        expected_got("a last velocity > 0 m/s (rebound covered)", t.velocities.back(), "m/s"));
  }
}

void check_law(const MaxwellDamperParams& p, ParameterErrors& errors) {
  switch (p.law) {
    case DashpotLawKind::linear: require_positive(errors, "damping", p.damping, "N*s/m"); break;
    case DashpotLawKind::bilinear: {
      const BilinearDashpotParams& b = p.bilinear;
      require_positive(errors, "bilinear.low_speed_damping", b.low_speed_damping, "N*s/m");
      require_positive(errors, "bilinear.blow_off_force", b.blow_off_force, "N");
      require_positive(errors, "bilinear.high_speed_damping", b.high_speed_damping, "N*s/m");
      if (!(b.low_speed_damping > 0.0 && b.blow_off_force > 0.0)) break;  // no v_b
      const double v_b = b.blow_off_force / b.low_speed_damping;
      if (!(b.knee_width >= 0.0 && b.knee_width < 2.0 * v_b))
        add(errors, "bilinear.knee_width",
            expected_got("a knee width 0 <= w < 2 v_b = " + number(2.0 * v_b) +
                             " m/s (the blend spans v_b +- w/2 and must end above v = 0)",
                         b.knee_width, "m/s"));
      break;
    }
    case DashpotLawKind::table: check_table(p.table, errors); break;
  }
}

template <class E>
const MaxwellDamperParams& throw_first(const MaxwellDamperParams& p, const E& errors) {
  if (!errors.empty()) throw errors.front();
  return p;
}

const MaxwellDamperParams& validated_law(const MaxwellDamperParams& p) {
  ParameterErrors errors;
  check_law(p, errors);
  return throw_first(p, errors);
}

const MaxwellDamperParams& validated(const MaxwellDamperParams& p) {
  return throw_first(p, MaxwellDamper::check(p));
}

// Linear interpolation of y(x) on strictly increasing x, extrapolated with the end segments.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto upper = std::upper_bound(x.begin() + 1, x.end() - 1, at);
  const auto i = static_cast<std::size_t>(upper - x.begin()) - 1;
  return y[i] + (y[i + 1] - y[i]) * (at - x[i]) / (x[i + 1] - x[i]);
}

}  // namespace

DashpotLaw::DashpotLaw(const MaxwellDamperParams& params) : params_(validated_law(params)) {
  if (params_.law != DashpotLawKind::table) return;
  const TableDashpotParams& t = params_.table;
  if (t.velocities.front() == 0.0) {  // rebound half only: mirror it, f(−v) = −f(v)
    for (std::size_t i = t.velocities.size() - 1; i > 0; --i) {
      table_v_.push_back(-t.velocities[i]);
      table_f_.push_back(-t.forces[i]);
    }
  }
  table_v_.insert(table_v_.end(), t.velocities.begin(), t.velocities.end());
  table_f_.insert(table_f_.end(), t.forces.begin(), t.forces.end());
}

double DashpotLaw::force(double v) const {
  switch (params_.law) {
    case DashpotLawKind::linear: return params_.damping * v;
    case DashpotLawKind::bilinear: {
      const BilinearDashpotParams& b = params_.bilinear;
      const double c1 = b.low_speed_damping, c2 = b.high_speed_damping, w = b.knee_width;
      const double v_b = b.blow_off_force / c1;
      const double s = std::abs(v);
      const double low = v_b - 0.5 * w;  // blend start (= v_b for a sharp knee)
      double f = 0.0;
      if (s <= low) {
        f = c1 * s;
      } else if (s >= v_b + 0.5 * w) {
        f = b.blow_off_force + c2 * (s - v_b);
      } else {  // slope ramps linearly from c1 to c2 over the blend
        const double d = s - low;
        f = c1 * low + c1 * d - (c1 - c2) * d * d / (2.0 * w);
      }
      return std::copysign(f, v);
    }
    case DashpotLawKind::table: return interpolate(table_v_, table_f_, v);
  }
  return 0.0;
}

double DashpotLaw::velocity(double force) const {
  switch (params_.law) {
    case DashpotLawKind::linear: return force / params_.damping;
    case DashpotLawKind::bilinear: {
      const BilinearDashpotParams& b = params_.bilinear;
      const double c1 = b.low_speed_damping, c2 = b.high_speed_damping, w = b.knee_width;
      const double v_b = b.blow_off_force / c1;
      const double a = std::abs(force);
      const double low = v_b - 0.5 * w;
      const double f_low = c1 * low;
      double s = 0.0;
      if (a <= f_low) {
        s = a / c1;
      } else if (a >= b.blow_off_force + 0.5 * c2 * w) {
        s = v_b + (a - b.blow_off_force) / c2;
      } else {
        // (c1 − c2)/(2w) d² − c1 d + (a − f_low) = 0, the root in [0, w], in the
        // cancellation-free form; the discriminant is >= c2² > 0 over the blend.
        const double r = a - f_low;
        const double disc = c1 * c1 - 2.0 * (c1 - c2) * r / w;
        s = low + 2.0 * r / (c1 + std::sqrt(disc));
      }
      return std::copysign(s, force);
    }
    case DashpotLawKind::table: return interpolate(table_f_, table_v_, force);
  }
  return 0.0;
}

double DashpotLaw::reference_force() const {
  switch (params_.law) {
    case DashpotLawKind::linear: return params_.damping * kLinearReferenceVelocity;
    case DashpotLawKind::bilinear: return params_.bilinear.blow_off_force;
    case DashpotLawKind::table: return std::max(-table_f_.front(), table_f_.back());
  }
  return 1.0;
}

ParameterErrors MaxwellDamper::check(const MaxwellDamperParams& p) {
  ParameterErrors errors;
  require_positive(errors, "series_stiffness", p.series_stiffness, "N/m");
  if (!(p.parallel_stiffness >= 0.0) || !std::isfinite(p.parallel_stiffness))
    add(errors, "parallel_stiffness", expected_got(">= 0 N/m", p.parallel_stiffness, "N/m"));
  check_law(p, errors);
  return errors;
}

MaxwellDamper::MaxwellDamper(const MaxwellDamperParams& params) : params_(validated(params)), law_(params_) {}

std::vector<StateInfo> MaxwellDamper::state_info() const {
  return {{"spring_force", StateKind::force, law_.reference_force()}};
}

void MaxwellDamper::initial_state(std::span<double> z) const { z[0] = 0.0; }

ElementOutput MaxwellDamper::evaluate(const StrokeInput& input, std::span<const double> z, std::span<double> z_dot,
                                      std::span<double> signals) const {
  const double spring_force = z[0];
  if (!std::isfinite(spring_force)) {
    z_dot[0] = 0.0;
    for (double& s : signals) s = 0.0;
    return {0.0, false};
  }
  const double dashpot_velocity = law_.velocity(spring_force);
  z_dot[0] = params_.series_stiffness * (input.stroke_rate - dashpot_velocity);
  const double parallel_force = params_.parallel_stiffness * input.stroke;
  if (!signals.empty()) {
    signals[0] = spring_force;
    signals[1] = parallel_force;
    signals[2] = dashpot_velocity;
    signals[3] = spring_force / params_.series_stiffness;
    signals[4] = spring_force * dashpot_velocity;
  }
  return {spring_force + parallel_force, true};
}

std::vector<SignalInfo> MaxwellDamper::signal_info() const {
  return {{"force_spring", "N"},
          {"force_parallel", "N"},
          {"dashpot_velocity", "m/s"},
          {"spring_deflection", "m"},
          {"dissipation_power", "W"}};
}

std::string MaxwellDamper::domain_error(const StrokeInput&, std::span<const double> z) const {
  if (std::isfinite(z[0])) return {};
  std::ostringstream message;
  message << "Maxwell damper spring force is " << z[0] << " N (not finite)";
  return message.str();
}

}  // namespace raildyn::damper
