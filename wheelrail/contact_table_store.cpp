#include "wheelrail/contact_table_store.hpp"

#include <algorithm>

namespace raildyn::vehicle {

namespace {

// Sets kept at once: a sweep over pairings (back-to-back, inclination) frees
// the oldest; one set of 2-D tables is a few MB.
constexpr std::size_t kKeptSets = 8;
constexpr int kProfileSamples = 257;

void append(std::string& key, double v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); }

void append_profile(std::string& key, const wheelrail::Profile* p) {
  if (!p) {
    key += "<none>";
    return;
  }
  key += p->describe();
  key += '\0';
  const double u0 = p->u_min(), u1 = p->u_max();
  append(key, u0);
  append(key, u1);
  for (int i = 0; i < kProfileSamples; ++i) {
    const wheelrail::ProfilePoint q = p->evaluate(u0 + (u1 - u0) * i / (kProfileSamples - 1));
    append(key, q.z);
    append(key, q.dz);
    append(key, q.d2z);
  }
}

std::string key_of(const WheelRailParams& p, bool roll_in_rolling_radius, bool gauge_2d) {
  std::string key;
  append_profile(key, p.wheelset.wheel_left.get());
  append_profile(key, p.wheelset.wheel_right.get());
  append_profile(key, p.track.rail_left.get());
  append_profile(key, p.track.rail_right.get());
  for (double v : {p.wheelset.nominal_radius, p.wheelset.back_to_back, p.wheelset.taping_line_offset, p.track.gauge,
                   p.track.gauge_depth, p.track.inclination, p.search.scan_step, p.search.two_point_tolerance,
                   p.lateral_grid.first, p.lateral_grid.last, static_cast<double>(p.lateral_grid.count),
                   p.gauge_grid.first, p.gauge_grid.last, static_cast<double>(p.gauge_grid.count),
                   p.material.youngs_modulus, p.material.poisson_ratio})
    append(key, v);
  key += roll_in_rolling_radius ? 'R' : 'r';
  key += gauge_2d ? 'G' : 'g';
  return key;
}

}  // namespace

std::shared_ptr<const ContactTables> ContactTableStore::tables(const WheelRailParams& params,
                                                              bool roll_in_rolling_radius, bool gauge_2d) {
  const std::string key = key_of(params, roll_in_rolling_radius, gauge_2d);
  std::promise<std::shared_ptr<const ContactTables>> promise;
  std::unique_lock lock(mutex_);
  if (auto it = sets_.find(key); it != sets_.end()) {
    const Future built = it->second;
    lock.unlock();  // a build in progress is waited for without holding the lock
    return built.get();
  }
  sets_.emplace(key, promise.get_future().share());
  order_.push_back(key);
  ++builds_;
  while (order_.size() > kKeptSets) {
    sets_.erase(order_.front());
    order_.pop_front();
  }
  lock.unlock();
  try {
    auto tables = std::make_shared<const ContactTables>(params, roll_in_rolling_radius, gauge_2d);
    promise.set_value(tables);
    return tables;
  } catch (...) {
    promise.set_exception(std::current_exception());  // a waiting caller gets the same error
    lock.lock();
    sets_.erase(key);  // the next caller tries again
    std::erase(order_, key);
    throw;
  }
}

std::size_t ContactTableStore::builds() const {
  std::lock_guard lock(mutex_);
  return builds_;
}

}  // namespace raildyn::vehicle
