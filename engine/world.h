// The Bullet rigid-body world: a registry of named bodies stepped at a fixed dt.
#pragma once

#include <Eigen/Geometry>
#include <any>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/motion.h"
#include "engine/scenario.h"
#include "engine/warning_log.h"

class btDbvtBroadphase;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btCollisionShape;
class btConstraintSolver;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btMotionState;
class btTypedConstraint;
class btStridingMeshInterface;

namespace vtr {

/// How a body moves.
enum class BodyKind {
  kStatic,     ///< never moves (mass 0)
  kDynamic,    ///< integrated by Bullet
  kKinematic,  ///< follows a scripted trajectory; pushes dynamic bodies, is not pushed
  kAttached,   ///< rides rigidly on another body (BodySpec::attached_to); seen, never collides
};

/// Everything needed to add one rigid body.
struct BodySpec {
  std::string name;                   ///< unique; multi-body models use "entity/part"
  btCollisionShape* shape = nullptr;  ///< owned by the world (see World::own_shape)
  BodyKind kind = BodyKind::kStatic;
  double mass_kg = 0.0;                         ///< > 0 for dynamic bodies
  std::optional<Eigen::Vector3d> inertia_kgm2;  ///< principal inertia; from the shape if unset
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< initial pose
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();       ///< initial linear velocity
  Eigen::Vector3d w_W_radps = Eigen::Vector3d::Zero();     ///< initial angular velocity
  MaterialSpec material;                            ///< friction and restitution are used here
  std::string material_name = "default";            ///< kept for the sensors
  std::optional<KinematicTrajectory> trajectory;    ///< required for kinematic bodies
  std::shared_ptr<const TriangleMesh> visual_mesh;  ///< what sensors see (body frame); may be null
  bool contact_response = true;  ///< false: other bodies pass through it (it is still seen)
  bool collides = true;          ///< false: no collision detection at all (constraints still act)
  std::optional<std::size_t> attached_to;                  ///< kAttached: index of the carrier body
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();  ///< kAttached: pose in the carrier
};

/// Pose and twist of a body, world frame.
struct BodyState {
  Eigen::Vector3d p_WB_m = Eigen::Vector3d::Zero();          ///< position, metres
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< orientation
  Eigen::Vector3d v_WB_mps = Eigen::Vector3d::Zero();        ///< linear velocity, m/s
  Eigen::Vector3d w_WB_radps = Eigen::Vector3d::Zero();      ///< angular velocity, rad/s

  /// The pose X_WB as a rigid transform (metres).
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = q_WB.normalized().toRotationMatrix();
    X.translation() = p_WB_m;
    return X;
  }
};

/// Bullet discrete-dynamics world with fixed stepping. Not copyable.
class World {
 public:
  /// Called before every Bullet substep with the substep start time and length (seconds);
  /// models apply forces here (Bullet clears forces after each substep).
  using SubstepCallback = std::function<void(World& world, double t_s, double h_s)>;

  explicit World(const PhysicsSpec& physics);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Takes ownership of a collision shape and returns it for use in BodySpec.
  btCollisionShape* own_shape(std::unique_ptr<btCollisionShape> shape);
  /// Takes ownership of triangle data that a mesh shape points into.
  void own_mesh_data(std::unique_ptr<btStridingMeshInterface> data);
  /// Adds a body; returns its index. Precondition: the name is new and spec.shape is set.
  std::size_t add_body(BodySpec spec);
  /// Takes ownership of a constraint between bodies and adds it to the simulation.
  void add_constraint(std::unique_ptr<btTypedConstraint> constraint, bool disable_collisions);
  /// Registers a per-substep force callback.
  void add_substep_callback(SubstepCallback callback);

  /// Advances the world by one dt_s (physics.substeps Bullet steps).
  void step();

  double time_s() const;                              ///< simulated time, seconds
  std::int64_t step_index() const { return steps_; }  ///< completed steps
  double dt_s() const { return physics_.dt_s; }       ///< step length, seconds

  std::size_t body_count() const { return bodies_.size(); }
  const std::string& body_name(std::size_t index) const { return bodies_[index].name; }
  BodyKind body_kind(std::size_t index) const { return bodies_[index].kind; }
  const std::string& body_material(std::size_t index) const { return bodies_[index].material_name; }
  /// The mesh sensors see for this body (body frame), or nullptr when it is invisible.
  const std::shared_ptr<const TriangleMesh>& body_visual(std::size_t index) const {
    return bodies_[index].visual_mesh;
  }
  /// Index of the named body, if any.
  std::optional<std::size_t> find_body(const std::string& name) const;
  /// True when Bullet has taken the body out of the simulation (its bounding box overflowed).
  bool body_simulation_disabled(std::size_t index) const;
  /// Current state of a body (the scripted state for kinematic bodies).
  BodyState state(std::size_t index) const;
  /// Poses a kinematic body that was added without a trajectory (its model moves it, e.g. the
  /// robot arm's links, from a substep callback): state() returns `state` from now on and Bullet
  /// moves the body there in the coming substep. Precondition: body_kind(index) is kKinematic
  /// and the body has no trajectory.
  void set_kinematic_state(std::size_t index, const KinematicState& state);
  /// The Bullet body, for models that attach constraints or apply forces.
  btRigidBody* bullet_body(std::size_t index) const { return bodies_[index].body.get(); }
  /// The Bullet world itself.
  btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }

  /// The run's warning counts (summary.json `warnings{}`); models and sensors add to it.
  WarningLog& warnings() { return warnings_; }
  /// The run's warning counts, read-only.
  const WarningLog& warnings() const { return warnings_; }
  /// Joint separation above which a step counts a constraint_error warning, metres (the shipped
  /// hose and robot joints stay under 2.2 mm).
  static constexpr double kJointErrorWarning_m = 0.01;
  /// Body count from which the broadphase tree is rebuilt as bodies are added (no shipped
  /// scenario comes near it), and the least interval of the rebuilds (it grows as n / 8), bodies.
  static constexpr std::size_t kBroadphaseRebuildThreshold = 4096;
  static constexpr std::size_t kBroadphaseRebuildEvery = 1024;
  /// Largest joint separation among the constraints after the last step, metres: the distance
  /// between the two bodies' pivots (point-to-point, hinge) or off the slide axis (slider).
  double max_joint_error_m() const { return max_joint_error_m_; }

  /// Publishes a model's run-time interface (its command and feedback port) under a name, for
  /// pipelines to find. Replaces any port of that name.
  template <class T>
  void set_port(const std::string& name, std::shared_ptr<T> port) {
    ports_[name] = std::move(port);
  }
  /// The port published under this name with type T, or nullptr.
  template <class T>
  std::shared_ptr<T> port(const std::string& name) const {
    const auto it = ports_.find(name);
    if (it == ports_.end()) return nullptr;
    const auto* p = std::any_cast<std::shared_ptr<T>>(&it->second);
    return p != nullptr ? *p : nullptr;
  }

 private:
  struct Body {
    std::string name;
    BodyKind kind;
    std::string material_name;
    std::unique_ptr<btMotionState> motion_state;
    std::unique_ptr<btRigidBody> body;
    std::optional<KinematicTrajectory> trajectory;
    KinematicState scripted;
    std::shared_ptr<const TriangleMesh> visual_mesh;
    std::size_t carrier = 0;                                 // kAttached only
    Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();  // kAttached only
  };

  void drive_kinematic_bodies(double t_s);
  void check_joints();
  void rebalance_broadphase_if_large();
  const std::string& name_of(const btRigidBody& body) const;

  PhysicsSpec physics_;
  std::unique_ptr<btCollisionConfiguration> collision_configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btStridingMeshInterface>> mesh_data_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::vector<Body> bodies_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<SubstepCallback> callbacks_;
  std::unordered_map<std::string, std::any> ports_;
  std::int64_t steps_ = 0;
  WarningLog warnings_;
  std::vector<const TriangleMesh*> reported_meshes_;  // meshes whose load warnings were counted
  double max_joint_error_m_ = 0.0;
};

}  // namespace vtr
