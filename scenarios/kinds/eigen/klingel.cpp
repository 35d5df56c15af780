#include "scenarios/kinds/eigen/klingel.hpp"

#include <cmath>
#include <numbers>

namespace raildyn::eigen {

std::optional<KlingelFrequencies> klingel_frequencies(const vehicle::VehicleModel& model, double speed) {
  if (model.wheelsets().empty()) return std::nullopt;
  const wheelrail::ContactTable& t = model.contact_tables().nominal_table();
  const std::size_t c = t.rows.size() / 2;  // the centred row (the lateral grid is symmetric)
  if (c == 0 || c + 1 >= t.rows.size()) return std::nullopt;
  KlingelFrequencies k;
  k.conicity = (t.rows[c + 1].delta_r() - t.rows[c - 1].delta_r()) / (2.0 * (t.rows[c + 1].y - t.rows[c - 1].y));
  k.rolling_radius = model.spin_radius();
  k.contact_semi_spacing = std::abs(t.rows[c].wheels[0].contact().y);
  if (!(k.conicity > 0.0) || !(k.contact_semi_spacing > 0.0)) return std::nullopt;
  const double base = k.conicity / (k.contact_semi_spacing * k.rolling_radius);
  k.wheelset = speed / (2.0 * std::numbers::pi) * std::sqrt(base);
  const auto& ws = model.wheelsets();
  if (ws.size() >= 2) {
    const double a = 0.5 * std::abs(model.body_position(ws[0]).x() - model.body_position(ws[1]).x());
    if (a > 0.0) {
      k.semi_wheelbase = a;
      const double ratio = a / k.contact_semi_spacing;
      k.bogie = speed / (2.0 * std::numbers::pi) * std::sqrt(base / (1.0 + ratio * ratio));
    }
  }
  return k;
}

}  // namespace raildyn::eigen
