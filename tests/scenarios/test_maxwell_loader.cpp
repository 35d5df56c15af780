// `type: maxwell` damper files: the shipped components, the alternative
// blow-off form, the saver, and bad input reported with file, line and key.

#include "scenarios/input/maxwell_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace raildyn::input {
namespace {

namespace d = raildyn::damper;

// Reads a whole Maxwell damper file as the damper dispatch will: `type`, then the field list.
d::MaxwellDamperParams load(Reader r) {
  std::string type;
  r.field("type", type);
  d::MaxwellDamperParams p;
  read_maxwell_damper(r, p);
  r.finish();
  return p;
}

d::MaxwellDamperParams load_text(const std::string& yaml) { return load(Reader::parse(yaml, "bad.yaml")); }

d::MaxwellDamperParams load_shipped(const std::string& name) {
  return load(Reader::open(std::filesystem::path(RAILDYN_SOURCE_DIR) / "scenarios" / "data" / "dampers" / name));
}

std::string error_of(const std::string& yaml) {
  try {
    load_text(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The message starts with "bad.yaml:line:column: key.path: " and contains `part`.
void expect_error(const std::string& yaml, const std::string& where, const std::string& part) {
  const std::string e = error_of(yaml);
  EXPECT_EQ(e.rfind("bad.yaml:" + where + ": ", 0), 0u) << e;
  EXPECT_NE(e.find(part), std::string::npos) << e;
}

TEST(MaxwellLoader, ShippedComponentsHoldTheSpecValues) {
  const auto typical = load_shipped("maxwell_typical.yaml");  // docs/theory/damper.md#maxwell-baseline
  EXPECT_EQ(typical.law, d::DashpotLawKind::bilinear);
  EXPECT_EQ(typical.series_stiffness, 10e6);
  EXPECT_EQ(typical.bilinear.low_speed_damping, 300e3);
  EXPECT_EQ(typical.bilinear.blow_off_force, 3e3);
  EXPECT_EQ(typical.bilinear.high_speed_damping, 20e3);
  EXPECT_EQ(typical.bilinear.knee_width, 0.0);
  const auto equivalent = load_shipped("maxwell_equivalent.yaml");  // docs/theory/vehicle.md#yaw-damper-target
  EXPECT_EQ(equivalent.series_stiffness, 10e6);
  EXPECT_EQ(equivalent.bilinear.low_speed_damping, 750e3);
  EXPECT_EQ(equivalent.bilinear.blow_off_force, 12e3);
  EXPECT_DOUBLE_EQ(equivalent.bilinear.blow_off_force / equivalent.bilinear.low_speed_damping, 0.016);
  EXPECT_EQ(equivalent.bilinear.high_speed_damping, 40e3);
}

TEST(MaxwellLoader, AcceptsTheBlowOffVelocityInstead) {
  const auto p = load_text("type: maxwell\ndashpot:\n  law: bilinear\n  low_speed_damping: 750 kN*s/m\n"
                           "  blow_off_velocity: 16 mm/s\n");
  EXPECT_DOUBLE_EQ(p.bilinear.blow_off_force, 12e3);  // F_b = c1 v_b = 750 kN·s/m · 0.016 m/s
  expect_error("type: maxwell\ndashpot:\n  blow_off_force: 3 kN\n  blow_off_velocity: 0.01 m/s\n", "4:22",
               "not both");
}

TEST(MaxwellLoader, SaverWritesEveryFieldOfTheLawAndReadsBack) {
  d::MaxwellDamperParams p;
  p.law = d::DashpotLawKind::table;
  p.table = {{0.0, 0.01, 0.1}, {0.0, 3e3, 4.8e3}};
  p.parallel_stiffness = 0.5e6;
  const std::string yaml = maxwell_damper_yaml(p);
  EXPECT_NE(yaml.find("type: maxwell"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("blow_off_force"), std::string::npos) << yaml;  // only the chosen law's keys
  const auto back = load(Reader::parse(yaml, "saved.yaml"));
  EXPECT_EQ(back.law, p.law);
  EXPECT_EQ(back.table.velocities, p.table.velocities);
  EXPECT_EQ(back.table.forces, p.table.forces);
  EXPECT_EQ(back.parallel_stiffness, p.parallel_stiffness);
  EXPECT_EQ(back.series_stiffness, p.series_stiffness);
}

TEST(MaxwellLoader, BadInputNamesFileLineAndKey) {
  // Line and column are those of the offending value in the text (1-based).
  expect_error("type: maxwell\nseries_stiffness: -10 MN/m\n", "2:19", "series_stiffness: expected");
  expect_error("type: maxwell\nparallel_stiffness: -1 N/m\n", "2:21", "parallel_stiffness: expected");
  expect_error("type: maxwell\ndashpot:\n  law: bilinear\n  blow_off_velocity: 0 m/s\n", "4:22",
               "dashpot.blow_off_velocity: expected");
  expect_error("type: maxwell\ndashpot:\n  law: bilinear\n  blow_off_velocity: -0.01 m/s\n", "4:22",
               "dashpot.blow_off_velocity: expected");
  expect_error("type: maxwell\ndashpot:\n  law: bilinear\n  blow_off_force: 0 kN\n", "4:19",
               "dashpot.blow_off_force: expected");
  // v_b = 3 kN / 300 kN·s/m = 0.01 m/s, so the knee must be narrower than 0.02 m/s.
  expect_error("type: maxwell\ndashpot:\n  knee_width: 25 mm/s\n", "3:15", "dashpot.knee_width: expected a knee");
  expect_error("type: maxwell\ndashpot:\n  law: table\n  velocities: [0 m/s, 0.01 m/s, 0.1 m/s]\n"
               "  forces: [0 N, 3 kN, 2.5 kN]\n",
               "5:11", "dashpot.forces: expected strictly increasing forces");
  expect_error("type: maxwell\ndashpot:\n  law: table\n  velocities: [0 m/s, 0.1 m/s, 0.05 m/s]\n"
               "  forces: [0 N, 3 kN, 4 kN]\n",
               "4:15", "dashpot.velocities: expected strictly increasing velocities");
  expect_error("type: maxwell\ndashpot:\n  law: table\n  velocities: [0 m/s, 0.1 m/s]\n  forces: [100 N, 3 kN]\n",
               "5:11", "expected 0 N at 0 m/s");
  expect_error("type: maxwell\ndashpot:\n  law: table\n  velocities: [0.01 m/s, 0.1 m/s]\n  forces: [1 kN, 3 kN]\n",
               "4:15", "expected a point at 0 m/s");
  expect_error("type: maxwell\ndashpot:\n  law: table\n  velocities: [0 m/s, 0.1 m/s]\n  forces: [0 N]\n", "5:11",
               "as many forces as velocities");
  // A key of another law is unknown to this one.
  expect_error("type: maxwell\ndashpot:\n  law: linear\n  blow_off_force: 3 kN\n", "4:3", "dashpot.blow_off_force");
}

}  // namespace
}  // namespace raildyn::input
