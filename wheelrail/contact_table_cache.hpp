#pragma once
// One set of contact tables per wheel/rail pairing in a process. Building the
// 2-D tables of hs_emu (13 gauge deviations × 601 lateral positions, a contact
// search and a Hertz solve for every point) takes about 6 s; a scenario builds
// many vehicle models of the same pairing (the hunting comparison: three
// variants, each with its equilibrium, eigen bisection and ramp), and without
// sharing, table construction was 64 % of the main job's run time (perf).
//
// The key is everything the tables depend on: the scalar geometry and search
// settings, the grids, the material, the two flags, and each profile by its
// describe() text and its exact values at 257 points of its range (so two
// files with the same name but different points are different keys).
// Thread-safe: a second caller for a key being built waits for that build.

#include <memory>

#include "wheelrail/contact_tables.hpp"

namespace raildyn::vehicle {

/// The tables for these parameters: built on the first call, shared after.
/// Throws what ContactTables' constructor throws (and caches nothing then).
std::shared_ptr<const ContactTables> shared_contact_tables(const WheelRailParams& params, bool roll_in_rolling_radius,
                                                           bool gauge_2d);

/// Number of table sets built (not shared) so far in this process, for tests and reports.
std::size_t contact_table_builds();

}  // namespace raildyn::vehicle
