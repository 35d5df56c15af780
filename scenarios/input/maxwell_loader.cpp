#include "scenarios/input/maxwell_loader.hpp"

#include <array>


#include "damper/maxwell_damper.hpp"
#include "scenarios/input/parameter_errors.hpp"

namespace raildyn::input {
namespace {

namespace d = raildyn::damper;

constexpr std::array<Choice<d::DashpotLawKind>, 3> kLaws{{
    {"linear", d::DashpotLawKind::linear},
    {"bilinear", d::DashpotLawKind::bilinear},
    {"table", d::DashpotLawKind::table},
}};

void read_bilinear(Reader& r, d::BilinearDashpotParams& b) {
  r.optional("low_speed_damping", b.low_speed_damping, Kind::damping, Check::positive());
  if (r.has("blow_off_velocity")) {  // the alternative form: F_b = c1 v_b
    if (r.has("blow_off_force")) {
      r.error("blow_off_velocity", "give blow_off_force or blow_off_velocity (= blow_off_force / low_speed_damping), "
                                   "not both");
      r.optional("blow_off_force", b.blow_off_force, Kind::force, Check::positive());  // consumed: one error only
    }
    double velocity = b.blow_off_force / b.low_speed_damping;
    r.optional("blow_off_velocity", velocity, Kind::velocity, Check::positive());
    b.blow_off_force = b.low_speed_damping * velocity;
  } else {
    r.optional("blow_off_force", b.blow_off_force, Kind::force, Check::positive());
  }
  r.optional("high_speed_damping", b.high_speed_damping, Kind::damping, Check::positive());
  r.optional("knee_width", b.knee_width, Kind::velocity, Check::non_negative());
}

void read_table(Reader& r, d::TableDashpotParams& t) {
  r.optional("velocities", t.velocities, Kind::velocity);
  r.optional("forces", t.forces, Kind::force);
}

}  // namespace

void read_maxwell_damper(Reader& r, damper::MaxwellDamperParams& p) {
  r.optional("series_stiffness", p.series_stiffness, Kind::stiffness, Check::positive());
  r.optional("parallel_stiffness", p.parallel_stiffness, Kind::stiffness, Check::non_negative());
  Reader dashpot = r.child("dashpot");
  dashpot.choice("law", p.law, kLaws);
  switch (p.law) {
    case d::DashpotLawKind::linear:
      dashpot.optional("damping", p.damping, Kind::damping, Check::positive());
      break;
    case d::DashpotLawKind::bilinear: read_bilinear(dashpot, p.bilinear); break;
    case d::DashpotLawKind::table: read_table(dashpot, p.table); break;
  }
  // The model states the rules (the knee narrower than 2 v_b, the table's order and
  // origin, ...); its law's fields are read under `dashpot:`.
  static constexpr std::array<FieldRename, 3> kRenames{
      {{"bilinear.", "dashpot."}, {"table.", "dashpot."}, {"damping", "dashpot.damping"}}};
  report_parameter_errors(r, d::MaxwellDamper::check(p), kRenames);
}

std::string maxwell_damper_yaml(const damper::MaxwellDamperParams& params) {
  Reader r = Reader::parse("type: maxwell", "<Maxwell damper parameters>");
  std::string type;
  r.field("type", type);
  damper::MaxwellDamperParams copy = params;
  read_maxwell_damper(r, copy);
  r.finish();
  return r.resolved_yaml();
}

}  // namespace raildyn::input
