#pragma once
// The assembled vehicle: a const model whose right-hand side an integrator
// advances (style lessons 1-3). State y = [q | v | z]:
//   q: the free DOFs of every body, body by body in the order of
//      VehicleParams::bodies, within a body in Dof order (x, y, z, φ, χ, ψ);
//      a wheelset contributes y and ψ (nothing when wheelsets are fixed);
//   v: their time derivatives, same order (q̇ = v);
//   z: the force elements' states, element by element in the order of
//      VehicleParams::elements (only state-carrying elements, e.g. yaw dampers).
// Displacements are small, about each body's nominal pose in the track frame T
// (origin on the centreline at arc length s, moving at V, banked by the cant).
// Wheelset z_w and φ_w are kinematic from the contact tables (option (b) of
// docs/theory/vehicle.md#wheel-rail-forces); see wheelset_contact.hpp.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "damper/force_element.hpp"
#include "track/irregularity.hpp"
#include "track/layout.hpp"
#include "wheelrail/contact_tables.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/wheelset_contact.hpp"

namespace raildyn::vehicle {

/// Track the vehicle runs on; null members: tangent track, no irregularity.
struct TrackInput {
  std::shared_ptr<const track::Layout> layout;
  std::shared_ptr<const track::Irregularity> irregularity;
};

/// Where T is and how fast it moves, for one evaluation (the scenario owns s(t), V(t)).
struct Operating {
  double time = 0.0;   ///< [s]
  double s = 0.0;      ///< arc length of T's origin along the layout and irregularity [m]
  double speed = 0.0;  ///< V [m/s]; >= 1 m/s unless wheelsets are fixed
};

/// What one evaluation computed, for output (no allocation after make_workspace()).
struct Workspace {
  std::vector<PointMotion> body_motion;       ///< per body: 6 displacements and velocities, T axes
  std::vector<Vector6> body_acceleration;     ///< per body: (ẍ, ÿ, z̈, φ̈, χ̈, ψ̈), T axes; 0 for held DOFs
  std::vector<Vector6> body_wrench;           ///< per body: (F, M) at the CG of everything but contact [N, N·m]
  std::vector<ElementLoad> elements;          ///< per element
  /// Per marker (index as VehicleParams::markers): its motion, T axes (zero on the track and
  /// for markers no element uses), and the sum of the element forces at it [N].
  std::vector<PointMotion> marker_motion;
  std::vector<Eigen::Vector3d> marker_force;
  std::vector<ContactSample> contact_samples; ///< per wheelset (index in wheelsets())
  std::vector<WheelsetResult> wheelsets;      ///< per wheelset
  std::vector<WheelsetState> wheelset_states; ///< per wheelset
  double curvature = 0.0;                     ///< κ at s [1/m]
  double cant = 0.0;                          ///< cant at s [rad]
};

/// One entry of the block structure: the state ranges a body or element owns.
struct StateBlock {
  std::size_t q_begin = 0, count = 0;  ///< body: q slice [q_begin, q_begin+count) (v likewise, offset by num_q())
  std::size_t z_begin = 0, z_count = 0;  ///< element: z slice, absolute index into y
};

class ContactTableStore;  // wheelrail/contact_table_store.hpp

class VehicleModel {
 public:
  /// Validates the parameters (names, masses, inertias, element ends, option
  /// combinations) and builds contact tables of its own; throws
  /// std::invalid_argument naming the offending entry, its value and what was expected.
  explicit VehicleModel(const VehicleParams& params, TrackInput track = {});
  /// The same, with the contact tables of `tables` (built there on first use, shared
  /// by every model of the same wheel/rail pairing): what a run that builds many
  /// models uses. `tables` need only outlive the constructor.
  VehicleModel(const VehicleParams& params, TrackInput track, ContactTableStore& tables);
  ~VehicleModel();
  VehicleModel(const VehicleModel&) = delete;
  VehicleModel& operator=(const VehicleModel&) = delete;

  std::size_t size() const { return 2 * num_q_ + num_z_; }  ///< length of y
  std::size_t num_q() const { return num_q_; }               ///< length of q (and v)
  std::size_t num_z() const { return num_z_; }               ///< length of z
  std::size_t v_offset() const { return num_q_; }            ///< index of v in y
  std::size_t z_offset() const { return 2 * num_q_; }        ///< index of z in y

  /// Nominal pose, at rest, each element's rest states (not yet in equilibrium: see equilibrium.hpp).
  std::vector<double> initial_state() const;
  Workspace make_workspace() const;
  /// ẏ = f(y) at `op`. False when a state is outside a model's domain (a damper
  /// state, a wheelset beyond its contact table): the integrator should retry
  /// with a smaller step; ẏ is then finite but meaningless. Throws
  /// std::out_of_range when s leaves the layout or irregularity, and
  /// std::invalid_argument for a speed below 1 m/s with free wheelsets.
  bool rhs(const Operating& op, std::span<const double> y, std::span<double> y_dot, Workspace& ws) const;
  /// Whether element e joins rigid bodies (or a rigid body and the track), not a wheelset.
  bool element_on_rigid_bodies(std::size_t e) const;
  /// ẏ at y, which differs from the state of a finished rhs() evaluation (its Workspace
  /// `base` and result `base_y_dot`, at the same op) only in the states of the elements
  /// `changed`, each element_on_rigid_bodies(): re-evaluates those elements alone and adds
  /// their change of load to the accelerations of the bodies they join. Exact: a rigid
  /// body's acceleration is its wrench over its inertia, and nothing else reads the
  /// elements' states. For the Jacobian columns of the elements' states, at the cost of the
  /// elements instead of the whole vehicle. Returns false as rhs() does; throws
  /// std::invalid_argument for an element on a wheelset (its contact reacts nonlinearly).
  bool rhs_after_element_states(const Operating& op, const Workspace& base, std::span<const double> base_y_dot,
                                std::span<const double> y, std::span<const std::size_t> changed,
                                std::span<double> y_dot) const;
  /// Why `rhs` would return false (empty when it would not).
  std::string domain_error(const Operating& op, std::span<const double> y) const;

  /// "body/dof", "body/dof_dot" or "element/state" of state i.
  std::string state_name(std::size_t i) const;
  /// Kind and typical magnitude of state i (for tolerances and difference steps).
  damper::StateInfo state_info(std::size_t i) const;

  /// Throws std::invalid_argument unless V >= 1 m/s or the wheelsets are fixed (docs/theory/vehicle.md#wheel-rail-forces).
  void check_speed(double speed) const;

  /// Index into q of a body's DOF, if it is a DOF.
  std::optional<std::size_t> dof_index(std::size_t body, Dof dof) const;
  std::optional<std::size_t> body_index(const std::string& name) const;
  std::optional<std::size_t> element_index(const std::string& name) const;
  /// The bodies' q slices (index as bodies()) and the elements' z slices (index as elements()).
  const std::vector<StateBlock>& body_blocks() const { return body_blocks_; }
  const std::vector<StateBlock>& element_blocks() const { return element_blocks_; }
  /// Structural nonzeros (row, column) of ∂ẏ/∂y: q̇ = v, each body's v̇ on its own
  /// and its element neighbours' q, v and those elements' z, each ż on its
  /// element's bodies and own z. For a sparse or block Jacobian.
  std::vector<std::pair<std::size_t, std::size_t>> jacobian_pattern() const;

  const VehicleParams& params() const { return params_; }
  const std::vector<BodyParams>& bodies() const { return params_.bodies; }
  const std::vector<ElementParams>& elements() const { return params_.elements; }
  const Element& element(std::size_t e) const { return *elements_[e].model; }
  /// Body indices of the wheelsets, in the order of Workspace::wheelsets.
  const std::vector<std::size_t>& wheelsets() const { return wheelset_bodies_; }
  const ContactTables& contact_tables() const { return *tables_; }
  /// Spin radius r0 of Ω = V/r0 [m] (centred rolling radius, ContactTables).
  double spin_radius() const { return tables_->centred_rolling_radius(); }
  /// Nominal CG of a body in T [m] (a wheelset at the centred axle height).
  const Eigen::Vector3d& body_position(std::size_t b) const { return body_position_[b]; }
  /// Marker index of each element end, and the marker's body (SIZE_MAX for the track).
  std::pair<std::size_t, std::size_t> element_markers(std::size_t e) const {
    return {elements_[e].marker_i, elements_[e].marker_j};
  }
  std::size_t marker_body(std::size_t m) const { return markers_[m].body; }
  /// Arm p_TM − p_TB of a marker [m].
  const Eigen::Vector3d& marker_arm(std::size_t m) const { return markers_[m].arm; }

 private:
  VehicleModel(const VehicleParams& params, TrackInput track, ContactTableStore* tables);  // null: own tables
  struct MarkerData {
    std::size_t body;  // SIZE_MAX: track
    Eigen::Vector3d arm;
  };
  struct ElementData {
    std::unique_ptr<Element> model;
    std::size_t marker_i, marker_j;
    std::size_t z_begin, z_count;
  };
  /// Adds the change (ΔF at marker m [N], couple ΔM [N·m]) of an element's load to the
  /// accelerations in y_dot of m's body, a rigid body rotated as in `base` (nothing on the track).
  void add_load_change(std::size_t m, const Eigen::Vector3d& force_change, const Eigen::Vector3d& moment_change,
                       const Workspace& base, std::span<double> y_dot) const;
  bool evaluate(const Operating& op, std::span<const double> y, std::span<double> y_dot, Workspace& ws,
                std::string* why) const;

  VehicleParams params_;
  TrackInput track_;
  std::shared_ptr<const ContactTables> tables_;  // shared by the models of one pairing (contact_table_store.hpp)
  std::unique_ptr<wheelrail::CreepLaw> creep_law_;
  std::vector<std::array<int, kDofCount>> q_index_;  // per body, -1 if held
  std::vector<StateBlock> body_blocks_, element_blocks_;
  std::vector<Eigen::Vector3d> body_position_;
  std::vector<MarkerData> markers_;
  // Body markers some element uses: their motion and force's moment are computed once per
  // evaluation, not once per element end (30 elements, 60 ends, 40 markers on hs_emu).
  std::vector<std::size_t> loaded_markers_;
  std::vector<ElementData> elements_;
  std::vector<std::size_t> wheelset_bodies_;
  std::vector<int> wheelset_of_body_;  // -1 for rigid bodies
  std::vector<damper::StateInfo> element_state_info_;
  std::size_t num_q_ = 0, num_z_ = 0;
};

}  // namespace raildyn::vehicle
