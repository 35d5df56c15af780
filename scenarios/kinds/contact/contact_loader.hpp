#pragma once
// The `contact` setup from YAML (the field list in the .cpp is its schema).

#include "scenarios/input/yaml_reader.hpp"
#include "scenarios/kinds/contact/contact_setup.hpp"

namespace raildyn::contact {

/// Reads every key of a contact setup from `root` and builds its model: a
/// profile file that cannot be read, or a model the library rejects (e.g. a
/// gauge the wheelset cannot fit), is an error at the key that caused it.
/// Errors are recorded in the reader (reported by root.finish()).
ContactSetup load_contact_setup(input::Reader& root);

}  // namespace raildyn::contact
