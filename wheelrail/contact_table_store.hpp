#pragma once
// The contact tables of a run, one set per wheel/rail pairing, built on first
// use and shared by every vehicle model of that pairing. Building the 2-D tables
// of hs_emu (13 gauge deviations × 601 lateral positions, a contact search and a
// Hertz solve for every point) takes seconds; one scenario builds many vehicle
// models of one pairing (the hunting comparison: three variants, each with its
// equilibrium, eigen bisection and ramp), and without sharing, table
// construction was 64 % of the main job's run time (perf).
//
// The composition root owns the store (a scenario kind's run) and passes it to
// what builds models; nothing in the process is global. The key is everything the
// tables depend on: the scalar geometry and search settings, the grids, the
// material, the two flags, and each profile by its describe() text and its exact
// values at 257 points of its range (so two files with the same name but different
// points are different keys). Thread-safe: a second caller for a key being built
// waits for that build.

#include <cstddef>
#include <deque>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "wheelrail/contact_tables.hpp"

namespace raildyn::vehicle {

class ContactTableStore {
 public:
  /// The tables for these parameters: built on the first call, shared after. Throws
  /// what ContactTables' constructor throws (and keeps nothing then: the next call
  /// tries again).
  std::shared_ptr<const ContactTables> tables(const WheelRailParams& params, bool roll_in_rolling_radius,
                                              bool gauge_2d);

  /// Number of table sets built (not shared) by this store, for tests and reports.
  std::size_t builds() const;

 private:
  using Future = std::shared_future<std::shared_ptr<const ContactTables>>;
  mutable std::mutex mutex_;
  std::map<std::string, Future> sets_;
  std::deque<std::string> order_;  // keys, oldest first
  std::size_t builds_ = 0;
};

}  // namespace raildyn::vehicle
