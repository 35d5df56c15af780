#pragma once
// The one list of scenario kinds. A kind is a folder scenarios/kinds/<name>/ with a
// CMakeLists.txt (its module) and <name>_kind.hpp, whose `Kind` gives its name, its
// scenario type, and load / summary_keys / check / run (see ScenarioKindType in
// scenario_file.hpp: a kind that lacks one does not compile). Adding a kind touches
// its folder and this file: its include below, from which scenarios/CMakeLists.txt
// builds and links the kind's module, and its entry in ScenarioKinds.

#include "scenarios/kinds/damper_rig/damper_rig_kind.hpp"
#include "scenarios/kinds/damper_characterization/damper_characterization_kind.hpp"
#include "scenarios/kinds/damper_comparison/damper_comparison_kind.hpp"
#include "scenarios/kinds/eigen/eigen_kind.hpp"
#include "scenarios/kinds/time_domain/time_domain_kind.hpp"
#include "scenarios/kinds/curving/curving_kind.hpp"
#include "scenarios/kinds/ride/ride_kind.hpp"
#include "scenarios/kinds/stability/stability_kind.hpp"
#include "scenarios/kinds/sweep/sweep_kind.hpp"
#include "scenarios/kinds/hunting_comparison/hunting_comparison_kind.hpp"
#include "scenarios/kinds/contact/contact_kind.hpp"

namespace raildyn {

template <class... Kinds>
struct KindList {};

/// Every kind `kind:` may name, in the order `raildyn check` lists them.
using ScenarioKinds =
    KindList<rig::Kind, characterization::Kind, damper_comparison::Kind, eigen::Kind, time_domain::Kind,
             curving::Kind, ride::Kind, stability::Kind, sweep::Kind, hunting_comparison::Kind, contact::Kind>;

}  // namespace raildyn
