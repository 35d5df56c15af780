#include "vehicle/vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "vehicle/vehicle_check.hpp"
#include "wheelrail/contact_table_store.hpp"

namespace raildyn::vehicle {

namespace {

constexpr std::size_t kTrack = std::numeric_limits<std::size_t>::max();

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("vehicle: " + what); }

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

VehicleModel::~VehicleModel() = default;

VehicleModel::VehicleModel(const VehicleParams& params, TrackInput track)
    : VehicleModel(params, std::move(track), nullptr) {}

VehicleModel::VehicleModel(const VehicleParams& params, TrackInput track, ContactTableStore& tables)
    : VehicleModel(params, std::move(track), &tables) {}

VehicleModel::VehicleModel(const VehicleParams& params, TrackInput track, ContactTableStore* tables)
    : params_(params), track_(std::move(track)) {
  const ModelOptions& opt = params_.options;
  if (const damper::ParameterErrors errors = check_vehicle(params_); !errors.empty()) throw errors.front();
  std::map<std::string, std::size_t> body_of;
  for (std::size_t b = 0; b < params_.bodies.size(); ++b) body_of.emplace(params_.bodies[b].name, b);
  if (opt.gauge_tables == false && track_.irregularity) {
    const auto& g = track_.irregularity->samples(track::Channel::gauge);
    for (double v : g)
      if (v != 0.0)
        fail("the irregularity has a gauge channel (e.g. " + num(v) +
             " m) but the contact tables are 1-D: set options.gauge_tables (2-D tables in the gauge deviation)");
  }
  // Wheelset count decides whether contact tables are needed.
  bool any_wheelset = false;
  for (const BodyParams& p : params_.bodies) any_wheelset = any_wheelset || p.kind == BodyKind::wheelset;
  if (any_wheelset) {
    ContactTableStore own;  // a model built alone keeps its tables to itself
    tables_ = (tables != nullptr ? *tables : own).tables(params_.wheel_rail, opt.roll_in_rolling_radius, opt.gauge_tables);
    if (track_.irregularity && opt.gauge_tables) {
      for (double v : track_.irregularity->samples(track::Channel::gauge))
        if (v < tables_->gauge_min() || v > tables_->gauge_max())
          fail("gauge irregularity " + num(v) + " m outside the contact tables [" + num(tables_->gauge_min()) + ", " +
               num(tables_->gauge_max()) + "] m (wheel_rail gauge grid)");
    }
    creep_law_ = wheelrail::make_creep_law(params_.wheel_rail.creep_law);
  }

  // DOFs and positions.
  q_index_.resize(params_.bodies.size());
  body_blocks_.resize(params_.bodies.size());
  body_position_.resize(params_.bodies.size());
  wheelset_of_body_.assign(params_.bodies.size(), -1);
  for (std::size_t b = 0; b < params_.bodies.size(); ++b) {
    const BodyParams& p = params_.bodies[b];
    std::array<bool, kDofCount> free = p.free;
    body_position_[b] = p.position;
    if (p.kind == BodyKind::wheelset) {
      free = {false, !opt.fixed_wheelsets, false, false, false, !opt.fixed_wheelsets};
      body_position_[b] = Eigen::Vector3d(p.position.x(), 0.0, tables_->centred_axle_height());
      wheelset_of_body_[b] = static_cast<int>(wheelset_bodies_.size());
      wheelset_bodies_.push_back(b);
    }
    body_blocks_[b].q_begin = num_q_;
    for (std::size_t d = 0; d < kDofCount; ++d) q_index_[b][d] = free[d] ? static_cast<int>(num_q_++) : -1;
    body_blocks_[b].count = num_q_ - body_blocks_[b].q_begin;
  }

  std::map<std::string, std::size_t> marker_of;
  for (std::size_t m = 0; m < params_.markers.size(); ++m) {
    const MarkerParams& p = params_.markers[m];
    marker_of.emplace(p.name, m);
    MarkerData d{kTrack, Eigen::Vector3d::Zero()};
    if (p.body != kTrackBody) {
      d.body = body_of.at(p.body);  // known: check_vehicle
      d.arm = p.position - body_position_[d.body];
    }
    markers_.push_back(d);
  }

  for (const ElementParams& e : params_.elements) {
    const auto mi = marker_of.find(e.marker_i), mj = marker_of.find(e.marker_j);  // known: check_vehicle
    const Eigen::Vector3d line = params_.markers[mj->second].position - params_.markers[mi->second].position;
    ElementData d{make_element(e, line), mi->second, mj->second, 0, 0};
    const std::vector<damper::StateInfo> info = d.model->state_info();
    d.z_begin = 2 * num_q_ + num_z_;
    d.z_count = info.size();
    num_z_ += info.size();
    for (damper::StateInfo s : info) {
      s.name = e.name + "/" + s.name;
      element_state_info_.push_back(s);
    }
    element_blocks_.push_back({0, 0, d.z_begin, d.z_count});
    elements_.push_back(std::move(d));
  }
  std::set<std::size_t> loaded;
  for (const ElementData& e : elements_)
    for (std::size_t m : {e.marker_i, e.marker_j})
      if (markers_[m].body != kTrack) loaded.insert(m);
  loaded_markers_.assign(loaded.begin(), loaded.end());
}

std::vector<double> VehicleModel::initial_state() const {
  std::vector<double> y(size(), 0.0);
  for (const ElementData& e : elements_)
    e.model->initial_state(std::span<double>(y).subspan(e.z_begin, e.z_count));
  return y;
}

Workspace VehicleModel::make_workspace() const {
  Workspace ws;
  const std::size_t nb = params_.bodies.size(), nw = wheelset_bodies_.size();
  ws.body_motion.resize(nb);
  ws.body_acceleration.assign(nb, Vector6::Zero());
  ws.body_wrench.assign(nb, Vector6::Zero());
  ws.elements.resize(elements_.size());
  ws.marker_motion.resize(markers_.size());
  ws.marker_force.assign(markers_.size(), Eigen::Vector3d::Zero());
  ws.contact_samples.resize(nw);
  ws.wheelsets.resize(nw);
  ws.wheelset_states.resize(nw);
  return ws;
}

void VehicleModel::check_speed(double speed) const {
  if (!(speed >= kMinRollingSpeed) && !params_.options.fixed_wheelsets && !wheelset_bodies_.empty())
    throw std::invalid_argument("vehicle: speed " + num(speed) +
                                " m/s: creepages are undefined below 1 m/s; set wheelsets: fixed for a vehicle at rest");
}

bool VehicleModel::rhs(const Operating& op, std::span<const double> y, std::span<double> y_dot, Workspace& ws) const {
  return evaluate(op, y, y_dot, ws, nullptr);
}

std::string VehicleModel::domain_error(const Operating& op, std::span<const double> y) const {
  std::vector<double> y_dot(size());
  Workspace ws = make_workspace();
  std::string why;
  evaluate(op, y, y_dot, ws, &why);
  return why;
}

bool VehicleModel::evaluate(const Operating& op, std::span<const double> y, std::span<double> y_dot, Workspace& ws,
                            std::string* why) const {
  check_speed(op.speed);
  const ModelOptions& opt = params_.options;
  const double V = op.speed, g = opt.gravity;
  bool valid = true;
  auto invalid = [&](const std::string& reason) {
    if (why != nullptr && why->empty()) *why = reason;
    valid = false;
  };
  double kappa = 0.0, cant = 0.0;
  if (track_.layout) {
    const track::LayoutPoint lp = track_.layout->alignment_at(op.s);
    kappa = lp.curvature;
    cant = lp.cant;
  }
  ws.curvature = kappa;
  ws.cant = cant;
  const std::span<const double> q = y.subspan(0, num_q_), v = y.subspan(num_q_, num_q_);
  // Loop bounds read once: the calls in the loops (elements, tables) would make the compiler reload them.
  const std::size_t nb = params_.bodies.size(), ne = elements_.size();

  // Body motions; wheelsets' z and φ from the tables.
  for (std::size_t b = 0; b < nb; ++b) {
    PointMotion& m = ws.body_motion[b];
    Vector6 d = Vector6::Zero(), dv = Vector6::Zero();
    for (std::size_t k = 0; k < kDofCount; ++k) {
      const int i = q_index_[b][k];
      if (i >= 0) {
        d[static_cast<Eigen::Index>(k)] = q[static_cast<std::size_t>(i)];
        dv[static_cast<Eigen::Index>(k)] = v[static_cast<std::size_t>(i)];
      }
    }
    const int w = wheelset_of_body_[b];
    if (w >= 0) {
      const auto wi = static_cast<std::size_t>(w);
      WheelsetState& st = ws.wheelset_states[wi];
      const double x_w = body_position_[b].x(), s_w = op.s + x_w;
      double ya = 0.0, ya_s = 0.0, ya_ss = 0.0, za = 0.0, za_s = 0.0, za_ss = 0.0;
      double ra = 0.0, ra_s = 0.0, ra_ss = 0.0, gauge = 0.0;
      if (track_.irregularity) {
        using track::Channel;
        const auto irr = track_.irregularity->at(s_w);
        const auto& a = irr[track::index(Channel::alignment)];
        const auto& zv = irr[track::index(Channel::vertical)];
        const auto& cl = irr[track::index(Channel::cross_level)];
        ya = a.value;
        ya_s = a.slope;
        ya_ss = a.curvature;
        za = zv.value;
        za_s = zv.slope;
        za_ss = zv.curvature;
        ra = cl.value;
        ra_s = cl.slope;
        ra_ss = cl.curvature;
        gauge = irr[track::index(Channel::gauge)].value;
      }
      if (track_.layout) ra += track_.layout->alignment_at(s_w).cant - cant;  // local cant relative to T's banking
      ya += 0.5 * kappa * x_w * x_w;  // centreline under the wheelset, constant-curvature chord offset
      st.y = d[1];
      st.y_dot = dv[1];
      st.yaw = d[5];
      st.yaw_dot = dv[5];
      st.y_rel = st.y - ya;
      st.gauge_deviation = gauge;
      st.track_yaw = kappa * x_w;
      ContactSample& cs = ws.contact_samples[wi];
      if (!tables_->sample(st.y_rel, gauge, cs)) {
        std::ostringstream o;
        o << "wheelset '" << params_.bodies[b].name << "': lateral position on the rails " << st.y_rel * 1e3
          << " mm (gauge deviation " << gauge * 1e3 << " mm) is outside the contact tables [" << tables_->y_min() * 1e3
          << ", " << tables_->y_max() * 1e3 << "] mm (beyond flange climb or the table range)";
        invalid(o.str());
        tables_->sample(std::clamp(st.y_rel, tables_->y_min(), tables_->y_max()),
                        std::clamp(gauge, tables_->gauge_min(), tables_->gauge_max()), cs);
      }
      const double rel_rate = st.y_dot - V * ya_s;
      st.axle_height = tables_->centred_axle_height() + cs.rise;
      st.z = cs.rise + za;
      st.z_dot = cs.rise_dy * rel_rate + V * za_s;
      st.z_dy = cs.rise_dy;
      st.z_acc_rest = cs.rise_dyy * rel_rate * rel_rate - cs.rise_dy * V * V * ya_ss + V * V * za_ss;
      st.roll = cs.roll + ra;
      st.roll_on_rails = cs.roll;
      st.roll_dot = cs.roll_dy * rel_rate + V * ra_s;
      st.roll_dy = cs.roll_dy;
      st.roll_acc_rest = cs.roll_dyy * rel_rate * rel_rate - cs.roll_dy * V * V * ya_ss + V * V * ra_ss;
      d[2] = st.z;
      dv[2] = st.z_dot;
      d[3] = st.roll;
      dv[3] = st.roll_dot;
    }
    m.displacement = d.head<3>();
    m.velocity = dv.head<3>();
    m.rotation = d.tail<3>();
    m.angular_velocity = dv.tail<3>();
  }

  // Gravity and the curve's inertial load in the banked frame, at each CG.
  const double sc = std::sin(cant), cc = std::cos(cant);
  const Eigen::Vector3d load_per_kg(0.0, -g * sc - V * V * kappa * cc, -g * cc + V * V * kappa * sc);
  for (std::size_t b = 0; b < nb; ++b) {
    ws.body_wrench[b].setZero();
    ws.body_wrench[b].head<3>() = params_.bodies[b].mass * load_per_kg;
  }

  // Force elements: at the markers' motions; their forces summed per marker, whose moment
  // on its body follows once all are in (force_moment is linear in the force).
  for (std::size_t m : loaded_markers_) {
    ws.marker_motion[m] = point_motion(ws.body_motion[markers_[m].body], markers_[m].arm);
    ws.marker_force[m].setZero();
  }
  for (std::size_t e = 0; e < ne; ++e) {
    const ElementData& el = elements_[e];
    const MarkerData& mi = markers_[el.marker_i];
    const MarkerData& mj = markers_[el.marker_j];
    const PointMotion& pi = ws.marker_motion[el.marker_i];
    const PointMotion& pj = ws.marker_motion[el.marker_j];
    const std::span<const double> z = y.subspan(el.z_begin, el.z_count);
    const std::span<double> z_dot = y_dot.subspan(el.z_begin, el.z_count);
    ElementLoad& l = ws.elements[e];
    el.model->evaluate(op.time, pi, pj, z, z_dot, l);
    if (!l.valid) {
      invalid(why != nullptr ? "force element '" + params_.elements[e].name +
                                   "': " + el.model->domain_error(op.time, pi, pj, z)
                             : std::string());
    }
    if (mi.body != kTrack) {
      ws.marker_force[el.marker_i] += l.force_i;
      ws.body_wrench[mi.body].tail<3>() += l.moment_i;
    }
    if (mj.body != kTrack) {
      ws.marker_force[el.marker_j] += l.force_j;
      ws.body_wrench[mj.body].tail<3>() += l.moment_j;
    }
  }
  for (std::size_t m : loaded_markers_) {
    const MarkerData& md = markers_[m];
    Vector6& w = ws.body_wrench[md.body];
    w.head<3>() += ws.marker_force[m];
    w.tail<3>() += force_moment(ws.body_motion[md.body].rotation, md.arm, ws.marker_force[m]);
  }

  // Accelerations.
  const double spin_rate = (tables_ != nullptr) ? V / tables_->centred_rolling_radius() : 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    const BodyParams& p = params_.bodies[b];
    Vector6& a = ws.body_acceleration[b];
    a.setZero();
    const int w = wheelset_of_body_[b];
    if (w >= 0) {
      const auto wi = static_cast<std::size_t>(w);
      WheelsetContactSetup setup{p.mass, p.inertia, opt.contact_angle_in_forces, opt.spin, opt.fixed_wheelsets};
      WheelsetResult& r = ws.wheelsets[wi];
      try {
        wheelset_contact(setup, ws.wheelset_states[wi], ws.contact_samples[wi], ws.body_wrench[b], V, spin_rate,
                         kappa, creep_law_.get(), r);
      } catch (const std::out_of_range& e) {
        // A patch outside the creep law's range (Kalker's a/b <= 10 near the flange root), like a
        // position outside the tables: a trial state the integrator retries with a smaller step.
        invalid("wheelset '" + p.name + "': " + e.what());
      }
      a[1] = r.y_acc;
      a[2] = r.z_acc;
      a[3] = r.roll_acc;
      a[5] = r.yaw_acc;
      if (r.lifted) {
        invalid("wheelset '" + p.name + "': a wheel's normal load is negative (wheel lift is outside the "
                                        "kinematic contact model)");
      }
    } else {
      for (std::size_t k = 0; k < kDofCount; ++k) {
        if (q_index_[b][k] < 0) continue;
        const double inertia = (k < 3) ? p.mass : p.inertia[static_cast<Eigen::Index>(k - 3)];
        a[static_cast<Eigen::Index>(k)] = ws.body_wrench[b][static_cast<Eigen::Index>(k)] / inertia;
      }
    }
    for (std::size_t k = 0; k < kDofCount; ++k) {
      const int i = q_index_[b][k];
      if (i < 0) continue;
      const auto iu = static_cast<std::size_t>(i);
      y_dot[iu] = v[iu];
      y_dot[num_q_ + iu] = a[static_cast<Eigen::Index>(k)];
    }
  }
  return valid;
}

bool VehicleModel::element_on_rigid_bodies(std::size_t e) const {
  for (std::size_t m : {elements_.at(e).marker_i, elements_[e].marker_j})
    if (markers_[m].body != kTrack && wheelset_of_body_[markers_[m].body] >= 0) return false;
  return true;
}

bool VehicleModel::rhs_after_element_states(const Operating& op, const Workspace& base,
                                            std::span<const double> base_y_dot, std::span<const double> y,
                                            std::span<const std::size_t> changed, std::span<double> y_dot) const {
  std::copy(base_y_dot.begin(), base_y_dot.end(), y_dot.begin());
  bool valid = true;
  for (std::size_t e : changed) {
    if (!element_on_rigid_bodies(e))
      throw std::invalid_argument("vehicle: rhs_after_element_states: force element '" + params_.elements[e].name +
                                  "' ends on a wheelset");
    const ElementData& el = elements_[e];
    ElementLoad load;
    el.model->evaluate(op.time, base.marker_motion[el.marker_i], base.marker_motion[el.marker_j],
                       y.subspan(el.z_begin, el.z_count), y_dot.subspan(el.z_begin, el.z_count), load);
    valid = valid && load.valid;
    const ElementLoad& before = base.elements[e];
    add_load_change(el.marker_i, load.force_i - before.force_i, load.moment_i - before.moment_i, base, y_dot);
    add_load_change(el.marker_j, load.force_j - before.force_j, load.moment_j - before.moment_j, base, y_dot);
  }
  return valid;
}

void VehicleModel::add_load_change(std::size_t m, const Eigen::Vector3d& force_change,
                                   const Eigen::Vector3d& moment_change, const Workspace& base,
                                   std::span<double> y_dot) const {
  const MarkerData& md = markers_[m];
  if (md.body == kTrack) return;
  Vector6 wrench_change;
  wrench_change.head<3>() = force_change;
  wrench_change.tail<3>() = moment_change + force_moment(base.body_motion[md.body].rotation, md.arm, force_change);
  const BodyParams& p = params_.bodies[md.body];
  for (std::size_t k = 0; k < kDofCount; ++k) {
    const int i = q_index_[md.body][k];
    if (i < 0) continue;
    const double inertia = (k < 3) ? p.mass : p.inertia[static_cast<Eigen::Index>(k - 3)];
    y_dot[num_q_ + static_cast<std::size_t>(i)] += wrench_change[static_cast<Eigen::Index>(k)] / inertia;
  }
}

std::string VehicleModel::state_name(std::size_t i) const {
  if (i >= 2 * num_q_) return element_state_info_.at(i - 2 * num_q_).name;
  const std::size_t qi = i % num_q_;
  for (std::size_t b = 0; b < q_index_.size(); ++b)
    for (std::size_t k = 0; k < kDofCount; ++k)
      if (q_index_[b][k] == static_cast<int>(qi))
        return params_.bodies[b].name + "/" + std::string(kDofNames[k]) + (i >= num_q_ ? "_dot" : "");
  return "?";
}

damper::StateInfo VehicleModel::state_info(std::size_t i) const {
  if (i >= 2 * num_q_) return element_state_info_.at(i - 2 * num_q_);
  // Typical magnitudes: 1 mm and 1 mrad displacements, and their rates at 100 rad/s
  // (16 Hz, the top of the bogie and wheelset modes), so that a rate's absolute
  // tolerance (rtol times this) matches its displacement's over the band that matters.
  // At 10 rad/s (1.6 Hz, before) the rates asked for 1e-7 m/s at rtol 1e-5, and they
  // set the step: hs_emu hydraulic on ERRI-low track 81 697 -> 57 610 steps with the
  // time histories as close to the rtol-1e-8 run (0.26 -> 0.20 %, bench/vehicle_bench).
  const bool velocity = i >= num_q_;
  return {state_name(i), velocity ? damper::StateKind::velocity : damper::StateKind::position,
          velocity ? 1e-1 : 1e-3};
}

std::optional<std::size_t> VehicleModel::dof_index(std::size_t body, Dof dof) const {
  const int i = q_index_.at(body)[static_cast<std::size_t>(dof)];
  if (i < 0) return std::nullopt;
  return static_cast<std::size_t>(i);
}

std::optional<std::size_t> VehicleModel::body_index(const std::string& name) const {
  for (std::size_t b = 0; b < params_.bodies.size(); ++b)
    if (params_.bodies[b].name == name) return b;
  return std::nullopt;
}

std::optional<std::size_t> VehicleModel::element_index(const std::string& name) const {
  for (std::size_t e = 0; e < params_.elements.size(); ++e)
    if (params_.elements[e].name == name) return e;
  return std::nullopt;
}

std::vector<std::pair<std::size_t, std::size_t>> VehicleModel::jacobian_pattern() const {
  const std::size_t nb = params_.bodies.size();
  std::vector<std::set<std::size_t>> body_cols(nb);  // columns each body's v̇ depends on
  auto add_body = [&](std::set<std::size_t>& cols, std::size_t b) {
    for (std::size_t k = 0; k < body_blocks_[b].count; ++k) {
      cols.insert(body_blocks_[b].q_begin + k);
      cols.insert(num_q_ + body_blocks_[b].q_begin + k);
    }
  };
  for (std::size_t b = 0; b < nb; ++b) add_body(body_cols[b], b);
  std::set<std::pair<std::size_t, std::size_t>> nz;
  for (const ElementData& e : elements_) {
    std::set<std::size_t> cols;
    const std::size_t bi = markers_[e.marker_i].body, bj = markers_[e.marker_j].body;
    if (bi != kTrack) add_body(cols, bi);
    if (bj != kTrack) add_body(cols, bj);
    for (std::size_t k = 0; k < e.z_count; ++k) cols.insert(e.z_begin + k);
    for (std::size_t b : {bi, bj})
      if (b != kTrack) body_cols[b].insert(cols.begin(), cols.end());
    for (std::size_t k = 0; k < e.z_count; ++k)
      for (std::size_t c : cols) nz.insert({e.z_begin + k, c});
  }
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t k = 0; k < body_blocks_[b].count; ++k) {
      const std::size_t qi = body_blocks_[b].q_begin + k;
      nz.insert({qi, num_q_ + qi});
      for (std::size_t c : body_cols[b]) nz.insert({num_q_ + qi, c});
    }
  }
  return {nz.begin(), nz.end()};
}

}  // namespace raildyn::vehicle
