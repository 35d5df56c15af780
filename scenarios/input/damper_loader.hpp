#pragma once
// Damper component files (`scenarios/data/dampers/*.yaml`): `type:` picks the model,
// then that model's field list reads, validates and writes back its parameters.

#include "damper/hydraulic_damper_params.hpp"
#include "damper/maxwell_damper_params.hpp"
#include "scenarios/input/yaml_reader.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace raildyn::input {

/// Parameters of one damper; the alternative is chosen by `type:`.
using DamperParams = std::variant<damper::HydraulicDamperParams, damper::MaxwellDamperParams>;

/// Names of `type:`, in the order of the DamperParams alternatives.
inline constexpr std::array<std::string_view, 2> kDamperTypes{"hydraulic", "maxwell"};

/// Reads `type:` (required) and that type's fields. `params` holds the defaults: its
/// own values when its type is the one named, else the new type's struct defaults.
/// An unknown or missing type throws InputError listing the valid types.
void read_damper(Reader& reader, DamperParams& params);

/// The field list of `type: hydraulic` (everything but `type`). Reads into `params`,
/// whose values are the defaults, records errors (non-physical values, l/d > 10, ...)
/// and warnings (l/d within 0.1 of 2, ...) in the reader, and fills its resolved YAML.
void read_hydraulic_damper(Reader& reader, damper::HydraulicDamperParams& params);

/// A damper file as loaded.
struct LoadedDamper {
  DamperParams params;
  std::vector<Diagnostic> warnings;  ///< for the caller to print
  std::string resolved_yaml;         ///< every parameter in SI; loads back to `params`
};

/// Loads a damper file; override paths start at its top level ("orifice3.diameter").
/// Throws InputError listing every error.
LoadedDamper load_damper_file(const std::filesystem::path& file, std::vector<Override> overrides = {});

/// The damper as the text of a damper file, every field written out (the saver).
/// Throws InputError if the parameters are invalid.
std::string damper_yaml(const DamperParams& params);

}  // namespace raildyn::input
