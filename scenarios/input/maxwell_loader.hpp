#pragma once
// The field list of a `type: maxwell` damper component file (docs/theory/damper.md#maxwell-baseline):
// the reader, the schema, the defaults and the saver at once.
//
//   type: maxwell
//   series_stiffness: 10 MN/m
//   parallel_stiffness: 0 N/m
//   dashpot:
//     law: bilinear                 # linear | bilinear | table
//     low_speed_damping: 300 kN*s/m # bilinear: c1, blow_off_force (or
//     blow_off_force: 3 kN          #   blow_off_velocity = F_b / c1), c2,
//     high_speed_damping: 20 kN*s/m #   knee_width (0 = sharp)
//     knee_width: 0 m/s
//   # linear: damping; table: velocities [..] and forces [..]
//
// Only the keys of the chosen law are read: any other is an unknown key.

#include <string>

#include "damper/maxwell_damper_params.hpp"
#include "scenarios/input/yaml_reader.hpp"

namespace raildyn::input {

/// Reads every key of a Maxwell damper except `type` into `params`, whose values
/// are the defaults. Records errors (non-physical values, a table that is not
/// strictly increasing through (0, 0), a knee wider than 2 v_b, both blow-off
/// forms given) in the reader, each at the file and line of the offending key.
void read_maxwell_damper(Reader& reader, damper::MaxwellDamperParams& params);

/// The parameters as the text of a damper component file (`type: maxwell` and
/// every field of the chosen law with its SI unit); loads back to `params`.
/// Throws InputError if the parameters are invalid.
std::string maxwell_damper_yaml(const damper::MaxwellDamperParams& params);

}  // namespace raildyn::input
