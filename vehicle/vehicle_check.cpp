#include "vehicle/vehicle_check.hpp"

#include <cmath>
#include <map>
#include <set>
#include <string>

namespace raildyn::vehicle {

namespace {

constexpr std::string_view kModel = "vehicle";

void add(damper::ParameterErrors& errors, std::string field, std::string message) {
  errors.emplace_back(kModel, std::move(field), std::move(message));
}

}  // namespace

damper::ParameterErrors check_vehicle(const VehicleParams& params) {
  damper::ParameterErrors errors;
  if (!(params.options.gravity > 0.0) || !std::isfinite(params.options.gravity))
    add(errors, "options.gravity", damper::expected_got("> 0 m/s^2", params.options.gravity, "m/s^2"));

  std::map<std::string, std::string> body_of_name;  // name -> itself, for the markers
  for (const BodyParams& b : params.bodies) {
    const std::string at = "bodies." + b.name + ".";
    if (b.name.empty() || b.name == kTrackBody)
      add(errors, at + "name", "expected a body name other than '' and '" + std::string(kTrackBody) + "'");
    else if (!body_of_name.emplace(b.name, b.name).second)
      add(errors, at + "name", "body '" + b.name + "' is defined twice");
    if (!(b.mass > 0.0) || !std::isfinite(b.mass))
      add(errors, at + "mass", damper::expected_got("a mass > 0 kg", b.mass, "kg"));
    for (int k = 0; k < 3; ++k)
      if (!(b.inertia[k] > 0.0) || !std::isfinite(b.inertia[k]))
        add(errors, at + "inertia[" + std::to_string(k) + "]",
            damper::expected_got("an inertia > 0 kg*m^2", b.inertia[k], "kg*m^2"));
  }

  std::map<std::string, std::string> body_of_marker;
  for (const MarkerParams& m : params.markers) {
    const std::string at = "markers." + m.name + ".";
    if (body_of_marker.contains(m.name)) add(errors, at + "name", "marker '" + m.name + "' is defined twice");
    if (m.body != kTrackBody && !body_of_name.contains(m.body))
      add(errors, at + "body", "unknown body '" + m.body + "'");
    body_of_marker.emplace(m.name, m.body);
  }

  std::set<std::string> element_names;
  for (const ElementParams& e : params.elements) {
    const std::string at = "elements." + e.name + ".";
    if (!element_names.insert(e.name).second) add(errors, at + "name", "force element '" + e.name + "' is defined twice");
    const auto i = body_of_marker.find(e.marker_i), j = body_of_marker.find(e.marker_j);
    if (i == body_of_marker.end()) add(errors, at + "from", "unknown marker '" + e.marker_i + "'");
    if (j == body_of_marker.end()) add(errors, at + "to", "unknown marker '" + e.marker_j + "'");
    if (i != body_of_marker.end() && j != body_of_marker.end() && i->second == j->second)
      add(errors, at + "to",
          "element '" + e.name + "' connects body '" + i->second + "' to itself (markers '" + e.marker_i + "' and '" +
              e.marker_j + "'): a force element joins two bodies");
  }
  return errors;
}

}  // namespace raildyn::vehicle
