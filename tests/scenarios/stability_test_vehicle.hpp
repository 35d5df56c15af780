#pragma once
// The small linear vehicle of the stability tests: one bogie (frame free in y
// and yaw, two wheelsets) on conical wheels (slope 0.1, roll left out of the
// radii), linear Kalker creep without saturation and the reduced options of
// docs/theory/vehicle.md#the-linear-wheelset, with linear springs and dashpots only: primary per axle box,
// and the frame held to the track laterally and in yaw.

#include "../vehicle/builders.hpp"

namespace raildyn::test {

inline vehicle::VehicleParams linear_bogie() {
  using namespace vehicle::testing;
  vehicle::VehicleParams v;
  v.name = "linear bogie";
  vehicle::BodyParams f;
  f.name = "frame";
  f.mass = 2400.0;  // hs_emu frame (docs/theory/vehicle.md#shipped-vehicles)
  f.inertia = {1944.0, 1314.0, 2400.0};
  f.position = {0.0, 0.0, 0.48};
  f.free = {false, true, false, false, false, true};
  v.bodies.push_back(f);
  const double a = 1.25;  // semi-wheelbase [m] (hs_emu)
  v.bodies.push_back(wheelset_body("ws1", a));
  v.bodies.push_back(wheelset_body("ws2", -a));
  for (const char* w : {"ws1", "ws2"}) {
    const double x = std::string(w) == "ws1" ? a : -a;
    for (double side : {1.0, -1.0}) {
      const std::string tag = std::string(w) + (side > 0 ? "_l" : "_r");
      v.markers.push_back({tag + "_box", w, {x, side * 1.0, 0.43}});
      v.markers.push_back({tag + "_frame", "frame", {x, side * 1.0, 0.43}});
      // hs_emu's primary kx, ky (docs/theory/vehicle.md#shipped-vehicles) with linear dashpots
      v.elements.push_back(spring(tag + "_primary", tag + "_frame", tag + "_box", {14.68e6, 6.47e6, 0},
                                  {20e3, 5e3, 0}));
    }
  }
  v.markers.push_back({"ground", vehicle::kTrackBody, {0, 0, 0.48}});
  v.markers.push_back({"frame_centre", "frame", {0, 0, 0.48}});
  v.elements.push_back(spring("secondary", "ground", "frame_centre", {0, 0.3e6, 0}, {0, 30e3, 0}, {0, 0, 0.5e6}));
  v.wheel_rail = cone_wheel_rail(0.1);
  v.options = reduced_options();
  return v;
}

}  // namespace raildyn::test
