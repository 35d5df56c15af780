// Bad vehicle data fails at construction with a message naming the entry.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "builders.hpp"
#include "vehicle/vehicle_model.hpp"

using namespace raildyn::vehicle;
using namespace raildyn::vehicle::testing;

namespace {

void expect_error(const VehicleParams& p, const std::string& needle) {
  try {
    const VehicleModel m(p);
    FAIL() << "no error; expected one containing '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

VehicleParams base() { return restrained_wheelset(cone_wheel_rail(0.05), 1e6, 1e6, reduced_options()); }

}  // namespace

TEST(BadInput, MarkerOnUnknownBody) {
  VehicleParams p = base();
  p.markers.push_back({"stray", "bogie9", {0, 0, 0}});
  expect_error(p, "markers.stray.body: unknown body 'bogie9'");
}

TEST(BadInput, ElementFromABodyToItself) {
  VehicleParams p = base();
  p.markers.push_back({"ws_other", "ws", {0, 0.5, 0.43}});
  p.elements.push_back(spring("loop", "ws_centre", "ws_other", {1, 1, 1}));
  expect_error(p, "elements.loop.to: element 'loop' connects body 'ws' to itself");
}

TEST(BadInput, MissingMass) {
  VehicleParams p = base();
  p.bodies[0].mass = 0.0;
  expect_error(p, "bodies.ws.mass: expected a mass > 0 kg, got 0 kg");
}

TEST(BadInput, AtRestWithoutFixedWheelsets) {
  const VehicleModel m(base());
  EXPECT_THROW(m.check_speed(0.0), std::invalid_argument);
  EXPECT_NO_THROW(m.check_speed(1.0));
  VehicleParams p = base();
  p.options.fixed_wheelsets = true;
  const VehicleModel fixed(p);
  EXPECT_NO_THROW(fixed.check_speed(0.0));
}
