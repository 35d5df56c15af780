#include "scenarios/input/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tests/scenarios/input_test_support.hpp"

namespace raildyn::input {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() { return test::temp_dir("raildyn_test_yaml_reader"); }
using test::error_of;
using test::write;

/// A small schema: the kind of loader the reader serves.
struct Orifice {
  double diameter = 0.4e-3;
  double length = 0.4e-3;
};
enum class Law { linear, paper_sqrt };
constexpr std::array<Choice<Law>, 2> kLaws{{{"linear", Law::linear}, {"paper_sqrt", Law::paper_sqrt}}};

struct Thing {
  double mass = 0.0;  // required
  Orifice orifice;
  Law law = Law::linear;
  bool enabled = false;
  int count = 2;
  std::string name = "unnamed";
  std::optional<double> modulus;
  std::vector<double> frequencies{0.2, 0.5};
};

void read_thing(Reader& r, Thing& t) {
  r.field("mass", t.mass, Kind::mass, Check::positive());
  Reader o = r.child("orifice");
  o.optional("diameter", t.orifice.diameter, Kind::length, Check::positive());
  o.optional("length", t.orifice.length, Kind::length, Check::non_negative());
  r.choice("law", t.law, kLaws);
  r.optional("enabled", t.enabled);
  r.optional("count", t.count, Check::at_least(1.0));
  r.optional("name", t.name);
  r.optional("modulus", t.modulus, Kind::modulus, Check::positive(), "hayward");
  r.optional("frequencies", t.frequencies, Kind::frequency, Check::positive());
}

Thing load(std::string_view yaml, std::vector<Override> overrides = {}) {
  Reader r = Reader::parse(yaml, "thing.yaml", std::move(overrides));
  Thing t;
  read_thing(r, t);
  r.finish();
  return t;
}

std::string load_error(std::string_view yaml, std::vector<Override> overrides = {}) {
  return error_of([&] { load(yaml, std::move(overrides)); });
}

TEST(YamlReader, ReadsValuesAndKeepsDefaults) {
  const Thing t = load("mass: 3 kg\norifice:\n  diameter: 0.5 mm\nlaw: paper_sqrt\nenabled: true\n"
                       "modulus: 1100 MPa\nfrequencies: [1 Hz, 2 Hz]\n");
  EXPECT_EQ(t.mass, 3.0);
  EXPECT_EQ(t.orifice.diameter, 0.5e-3);
  EXPECT_EQ(t.orifice.length, 0.4e-3);
  EXPECT_EQ(t.law, Law::paper_sqrt);
  EXPECT_TRUE(t.enabled);
  EXPECT_EQ(t.count, 2);
  EXPECT_EQ(t.name, "unnamed");
  EXPECT_EQ(t.modulus, 1.1e9);
  EXPECT_EQ(t.frequencies, (std::vector<double>{1.0, 2.0}));
  EXPECT_FALSE(load("mass: 3 kg\nmodulus: hayward\n").modulus.has_value());
  EXPECT_FALSE(load("mass: 3 kg\nmodulus: ~\n").modulus.has_value());
}

TEST(YamlReader, ResolvedYamlHasEveryValueInSiAndReadsBack) {
  Reader r = Reader::parse("mass: 3000 g\norifice: {length: 1.8 mm}\nname: damper A\n", "thing.yaml");
  Thing t;
  read_thing(r, t);
  r.finish();
  const std::string resolved = r.resolved_yaml();
  EXPECT_EQ(resolved,
            "mass: 3 kg\n"
            "orifice:\n"
            "  diameter: 0.0004 m\n"
            "  length: 0.0018 m\n"
            "law: linear\n"
            "enabled: false\n"
            "count: 2\n"
            "name: damper A\n"
            "modulus: hayward\n"
            "frequencies: [0.2 Hz, 0.5 Hz]\n");
  Reader again = Reader::parse(resolved, "resolved.yaml");
  Thing u;
  read_thing(again, u);
  again.finish();
  EXPECT_EQ(again.resolved_yaml(), resolved);
  EXPECT_EQ(u.orifice.length, t.orifice.length);
  EXPECT_EQ(u.name, t.name);
}

TEST(YamlReader, UnknownKeySuggestsTheNearest) {
  EXPECT_EQ(load_error("mass: 3 kg\norifice:\n  diamter: 0.5 mm\n"),
            "thing.yaml:3:3: orifice.diamter: unknown key (did you mean 'diameter'?)");
  EXPECT_EQ(load_error("mass: 3 kg\nlwa: linear\n"), "thing.yaml:2:1: lwa: unknown key (did you mean 'law'?)");
  EXPECT_EQ(load_error("mass: 3 kg\norifice:\n  colour: red\n"),
            "thing.yaml:3:3: orifice.colour: unknown key; valid keys here: diameter, length");
}

TEST(YamlReader, BadValueNamesFileLineColumnPathValueAndExpectation) {
  EXPECT_EQ(load_error("mass: 3 kg\norifice:\n  diameter: -0.4 mm\n"),
            "thing.yaml:3:13: orifice.diameter: expected a length > 0 m, got '-0.4 mm'");
  EXPECT_EQ(load_error("mass: 3 kg\norifice:\n  diameter: 0.4\n"),
            "thing.yaml:3:13: orifice.diameter: expected a length such as '0.4 mm', got '0.4' (a bare number needs "
            "a unit: m, km, cm, mm, um, nm)");
  EXPECT_EQ(load_error("mass: 3 kN\n"),
            "thing.yaml:1:7: mass: expected a mass such as '3 kg', got '3 kN': 'kN' is a unit of force; accepted "
            "units: kg, g, mg, t");
  EXPECT_EQ(load_error("mass: {a: 1}\n"), "thing.yaml:1:7: mass: expected a mass such as '3 kg', got a mapping");
  EXPECT_EQ(load_error("mass: 3 kg\nlaw: paper-sqrt\n"),
            "thing.yaml:2:6: law: expected one of linear, paper_sqrt, got 'paper-sqrt' (did you mean 'paper_sqrt'?)");
  EXPECT_EQ(load_error("mass: 3 kg\nenabled: yes\n"), "thing.yaml:2:10: enabled: expected true or false, got 'yes'");
  EXPECT_EQ(load_error("mass: 3 kg\ncount: 2.5\n"), "thing.yaml:2:8: count: expected an integer >= 1, got '2.5'");
  EXPECT_EQ(load_error("mass: 3 kg\ncount: 0\n"), "thing.yaml:2:8: count: expected an integer >= 1, got '0'");
  EXPECT_EQ(load_error("mass: 3 kg\nfrequencies: [1 Hz, -2 Hz]\n"),
            "thing.yaml:2:21: frequencies[1]: expected a frequency > 0 Hz, got '-2 Hz'");
  EXPECT_EQ(load_error("mass: 3 kg\nmodulus: auto\n"),
            "thing.yaml:2:10: modulus: expected a modulus such as '1100 MPa', got 'auto'");
  EXPECT_EQ(load_error("mass: 3 kg\norifice: 3 mm\n"), "thing.yaml:2:10: orifice: expected a mapping, got '3 mm'");
}

TEST(YamlReader, AKeyAskedAboutIsNeverUnknown) {
  // Exclusive keys: the loader reads one, asks about the other and reports the clash.
  Reader r = Reader::parse("force: 3 kN\nvelocity: 1 mm/s\n", "valve.yaml");
  double velocity = 0.0;
  r.optional("velocity", velocity, Kind::velocity);
  if (r.has("force")) r.error("velocity", "give force or velocity, not both");
  EXPECT_EQ(error_of([&] { r.finish(); }), "valve.yaml:2:11: velocity: give force or velocity, not both");
  Reader q = Reader::parse("forse: 3 kN\n", "valve.yaml");
  EXPECT_FALSE(q.has("force"));
  EXPECT_EQ(error_of([&] { q.finish(); }), "valve.yaml:1:1: forse: unknown key (did you mean 'force'?)");
}

TEST(YamlReader, FinishTwiceOnlyRethrows) {
  Reader r = Reader::parse("mass: 3 kg\nmas: 4 kg\n", "thing.yaml");
  Thing t;
  read_thing(r, t);
  const std::string first = error_of([&] { r.finish(); });
  EXPECT_EQ(first, "thing.yaml:2:1: mas: unknown key (did you mean 'mass'?)");
  EXPECT_EQ(error_of([&] { r.finish(); }), first);
}

TEST(YamlReader, MissingRequiredKey) {
  EXPECT_EQ(load_error("orifice:\n  diameter: 1 mm\n"),
            "thing.yaml:1:1: mass: missing key: expected a mass such as '3 kg'");
  EXPECT_EQ(load_error(""), "thing.yaml: mass: missing key: expected a mass such as '3 kg'");
}

TEST(YamlReader, DuplicateKey) {
  EXPECT_EQ(load_error("mass: 3 kg\nmass: 4 kg\n"), "thing.yaml:2:1: mass: duplicate key (first given at thing.yaml:1:1)");
}

TEST(YamlReader, EveryErrorIsReportedAtOnceInFileOrder) {
  const std::string e = load_error("mass: -3 kg\norifice:\n  lenght: 2 mm\n  diameter: 2 kN\nlaw: cubic\n");
  EXPECT_EQ(e,
            "thing.yaml:1:7: mass: expected a mass > 0 kg, got '-3 kg'\n"
            "thing.yaml:3:3: orifice.lenght: unknown key (did you mean 'length'?)\n"
            "thing.yaml:4:13: orifice.diameter: expected a length such as '0.4 mm', got '2 kN': 'kN' is a unit of "
            "force; accepted units: m, km, cm, mm, um, nm\n"
            "thing.yaml:5:6: law: expected one of linear, paper_sqrt, got 'cubic'");
  try {
    load("mass: -3 kg\nlaw: cubic\n");
    FAIL() << "no error";
  } catch (const InputError& err) {
    ASSERT_EQ(err.diagnostics().size(), 2u);
    EXPECT_EQ(err.diagnostics()[1].key_path, "law");
    EXPECT_EQ(err.diagnostics()[1].where.line, 2);
    EXPECT_EQ(err.diagnostics()[1].where.column, 6);
  }
}

TEST(YamlReader, SyntaxErrorHasLineAndColumn) {
  const fs::path file = write(temp_dir() / "bad.yaml", "mass: 3 kg\norifice:\n  diameter: [1 mm\n");
  const std::string e = error_of([&] { Reader::open(file); });
  EXPECT_EQ(e.rfind(file.string() + ":4:1: YAML syntax error: ", 0), 0u) << e;
  EXPECT_EQ(error_of([] { Reader::parse("a: b: c\n", "inline.yaml"); }).rfind("inline.yaml:1:5: YAML syntax error", 0),
            0u);
  EXPECT_EQ(error_of([] { Reader::parse("a: 1\n---\nb: 2\n", "two.yaml"); }),
            "two.yaml:3:1: more than one YAML document in the file (a second '---')");
}

TEST(YamlReader, MissingFileAndDirectory) {
  const fs::path dir = temp_dir();
  EXPECT_EQ(error_of([&] { Reader::open(dir / "nope.yaml"); }),
            (dir / "nope.yaml").string() + ": cannot open file '" + (dir / "nope.yaml").string() + "': no such file");
  EXPECT_EQ(error_of([&] { Reader::open(dir); }),
            dir.string() + ": cannot open file '" + dir.string() + "': it is a directory");
  const std::string top = error_of([] { Reader::parse("- 1\n- 2\n", "list.yaml").finish(); });
  EXPECT_EQ(top, "list.yaml:1:1: expected a mapping, got a list");
}

TEST(YamlReader, ComponentFromAFileRelativeToTheFileNamingIt) {
  const fs::path dir = temp_dir();
  write(dir / "parts" / "orifice.yaml", "# an orifice\ndiameter: 0.6 mm\n");
  const fs::path top = write(dir / "scenarios" / "top.yaml", "mass: 2 kg\npart: ../parts/orifice.yaml\n");
  Reader r = Reader::open(top);
  double mass = 0.0;
  r.field("mass", mass, Kind::mass);
  Orifice o;
  Reader part = r.component("part");
  part.optional("diameter", o.diameter, Kind::length, Check::positive());
  part.optional("length", o.length, Kind::length);
  EXPECT_EQ(part.key_path("diameter"), "part.diameter");
  r.finish();
  EXPECT_EQ(o.diameter, 0.6e-3);
  EXPECT_EQ(r.resolved_yaml(), "mass: 2 kg\npart:\n  diameter: 0.0006 m\n  length: 0.0004 m\n");
}

TEST(YamlReader, ErrorInsideAComponentNamesItsFileAndLine) {
  const fs::path dir = temp_dir();
  write(dir / "parts" / "orifice.yaml", "# an orifice\ndiameter: 0.6 mn\ncolor: red\n");
  const fs::path top = write(dir / "top.yaml", "part: parts/orifice.yaml\n");
  const std::string e = error_of([&] {
    Reader r = Reader::open(top);
    Orifice o;
    r.component("part").optional("diameter", o.diameter, Kind::length);
    r.finish();
  });
  const std::string name = (dir / "parts" / "orifice.yaml").lexically_normal().string();
  EXPECT_NE(e.find(name + ":2:11: part.diameter: expected a length such as '0.4 mm', got '0.6 mn': unknown unit"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find(name + ":3:1: part.color: unknown key; valid keys here: diameter"), std::string::npos) << e;
}

TEST(YamlReader, MissingComponentFileNamesTheReference) {
  const fs::path dir = temp_dir();
  const fs::path top = write(dir / "top.yaml", "mass: 1 kg\npart: ../missing/orifice.yaml\n");
  const std::string e = error_of([&] {
    Reader r = Reader::open(top);
    r.component("part");
  });
  EXPECT_EQ(e, top.string() + ":2:7: part: cannot open component file '" +
                   (dir / "../missing/orifice.yaml").lexically_normal().string() + "': no such file");
}

TEST(YamlReader, OverridesWinAndNameTheirOrigin) {
  const Thing t = load("mass: 3 kg\norifice:\n  diameter: 0.4 mm\n",
                       {parse_override("orifice.diameter=0.5 mm"), parse_override("law=paper_sqrt"),
                        parse_override("name = B")});
  EXPECT_EQ(t.orifice.diameter, 0.5e-3);
  EXPECT_EQ(t.law, Law::paper_sqrt);
  EXPECT_EQ(t.name, "B");
  // An override can create a value the file does not have, or a whole mapping.
  EXPECT_EQ(load("mass: 3 kg\n", {parse_override("orifice={diameter: 0.7 mm}")}).orifice.diameter, 0.7e-3);
  EXPECT_EQ(load_error("mass: 3 kg\n", {parse_override("orifice.diameter=-1 mm")}),
            "--set orifice.diameter=-1 mm: orifice.diameter: expected a length > 0 m, got '-1 mm'");
  EXPECT_EQ(load_error("mass: 3 kg\n", {parse_override("orifice={diameter: 1 kg}")}).rfind(
                "--set orifice={diameter: 1 kg}: orifice.diameter: expected a length", 0),
            0u);
}

// A key a loader only asks about (has()) and does not read: an override of it is
// unused, and the message says so once, without suggesting the key given.
TEST(YamlReader, UnusedOverrideOfAKeyNotReadNeverSuggestsItself) {
  Reader r = Reader::parse("mass: 3 kg\nspare: 1\n", "test.yaml", {parse_override("spare=2")});
  double mass = 0.0;
  r.field("mass", mass, Kind::mass);
  (void)r.has("spare");
  const std::string e = error_of([&] { r.finish(); });
  EXPECT_EQ(e, "--set spare=2: spare: unused override: the key exists, but nothing this scenario runs reads it");
}

TEST(YamlReader, UnusedOverrideNamesTheNearestKeyPath) {
  EXPECT_EQ(load_error("mass: 3 kg\n", {parse_override("orifice.diamter=0.5 mm")}),
            "--set orifice.diamter=0.5 mm: orifice.diamter: unused override: no such key path (did you mean "
            "'orifice.diameter'?)");
  EXPECT_EQ(load_error("mass: 3 kg\n", {parse_override("wheel.radius=0.46 m")}),
            "--set wheel.radius=0.46 m: wheel.radius: unused override: no such key path");
  EXPECT_EQ(error_of([] { parse_override("orifice.diameter"); }),
            "--set orifice.diameter: expected key.path=value, e.g. --set damper.orifice3.diameter=0.5 mm");
  EXPECT_EQ(error_of([] { parse_override("=3"); }).rfind("--set =3: expected key.path=value", 0), 0u);
  EXPECT_EQ(load_error("mass: 3 kg\n", {parse_override("name=[a")}).rfind(
                "--set name=[a: name: YAML syntax error in the value", 0),
            0u);
}

TEST(YamlReader, OverrideReplacesAComponentReference) {
  const fs::path dir = temp_dir();
  write(dir / "parts" / "a.yaml", "diameter: 0.4 mm\n");
  write(dir / "parts" / "b.yaml", "diameter: 0.6 mm\n");
  const fs::path top = write(dir / "top.yaml", "part: parts/a.yaml\n");
  Reader r = Reader::open(top, {parse_override("part=parts/b.yaml"), parse_override("part.length=1 mm")});
  Orifice o;
  Reader part = r.component("part");
  part.optional("diameter", o.diameter, Kind::length);
  part.optional("length", o.length, Kind::length);
  r.finish();
  EXPECT_EQ(o.diameter, 0.6e-3);
  EXPECT_EQ(o.length, 1e-3);
}

TEST(YamlReader, NamedKeysAndPathsRelativeToTheFile) {
  const fs::path dir = temp_dir();
  const fs::path top = write(dir / "rig" / "top.yaml", "dampers:\n  d04: ../d/a.yaml\n  d05: ../d/b.yaml\n");
  Reader r = Reader::open(top, {parse_override("dampers.d06=../d/c.yaml"), parse_override("dampers.d04.x=1")});
  Reader dampers = r.child("dampers");
  EXPECT_EQ(dampers.keys(), (std::vector<std::string>{"d04", "d05", "d06"}));
  EXPECT_EQ(dampers.resolve_path("../d/a.yaml"), (dir / "d" / "a.yaml").lexically_normal());
  EXPECT_EQ(dampers.resolve_path("/abs/x.csv"), fs::path("/abs/x.csv"));
}

TEST(YamlReader, SequenceOfMappings) {
  Reader r = Reader::parse("axles:\n  - {mass: 1 t}\n  - {mass: 2 t, spin: 3}\n", "train.yaml",
                           {parse_override("axles[0].mass=1.5 t")});
  std::vector<double> masses;
  for (Reader& axle : r.sequence("axles")) {
    double m = 0.0;
    axle.field("mass", m, Kind::mass);
    masses.push_back(m);
  }
  EXPECT_EQ(error_of([&] { r.finish(); }), "train.yaml:3:17: axles[1].spin: unknown key; valid keys here: mass");
  EXPECT_EQ(masses, (std::vector<double>{1500.0, 2000.0}));
}

TEST(YamlReader, WarningsAndCustomErrorsCarryTheLocation) {
  Reader r = Reader::parse("mass: 3 kg\norifice:\n  length: 3 mm\n", "thing.yaml");
  Thing t;
  read_thing(r, t);
  Reader o = r.child("orifice");
  o.warn("length", "long");
  o.warn("diameter", "defaulted");
  r.finish();
  ASSERT_EQ(r.warnings().size(), 2u);
  EXPECT_EQ(r.warnings()[0].text(), "thing.yaml:3:11: orifice.length: long");
  EXPECT_EQ(r.warnings()[1].text(), "thing.yaml:3:3: orifice.diameter: defaulted");
  EXPECT_EQ(error_of([&] { r.fail("mass", "too heavy"); }), "thing.yaml:1:7: mass: too heavy");
}

TEST(YamlReader, ChecksDescribeTheirBounds) {
  EXPECT_EQ(Check::positive().describe(Kind::length), "> 0 m");
  EXPECT_EQ(Check::at_least(3.0).describe(Kind::mass), ">= 3 kg");
  EXPECT_EQ(Check::in_range(0.0, 0.2).describe(Kind::dimensionless), "in [0, 0.2]");
  EXPECT_EQ(Check::greater(1.0).describe(Kind::dimensionless), "> 1");
  EXPECT_TRUE(Check::in_range(0.0, 1.0).accepts(1.0));
  EXPECT_FALSE(Check::in_range(0.0, 1.0).accepts(1.0 + 1e-12));
  EXPECT_FALSE(Check::positive().accepts(0.0));
  EXPECT_TRUE(Check::non_negative().accepts(0.0));
  EXPECT_TRUE(Check().accepts(-1e300));
}

}  // namespace
}  // namespace raildyn::input
