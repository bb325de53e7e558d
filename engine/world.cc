#include "engine/world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cassert>

#include "engine/bullet_convert.h"
#include "engine/number_format.h"

namespace vtr {

World::World(const PhysicsSpec& physics)
    : physics_(physics),
      collision_configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(collision_configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      dynamics_(std::make_unique<btDiscreteDynamicsWorld>(
          dispatcher_.get(), broadphase_.get(), solver_.get(), collision_configuration_.get())) {
  dynamics_->setGravity(to_bt(physics_.gravity_mps2));
  dynamics_->getSolverInfo().m_numIterations = physics_.solver_iterations;
}

World::~World() {
  for (auto it = constraints_.rbegin(); it != constraints_.rend(); ++it) {
    dynamics_->removeConstraint(it->get());
  }
  // Teardown in O(bodies + pairs): removeRigidBody searches Bullet's list of moving bodies
  // linearly, and each proxy removal scans every overlapping pair, so removing 200k bodies one
  // by one took most of a minute. Instead every pair is dropped in one pass, then the dynamics
  // world goes first: its destructor frees each body's proxy (now without pairs to scan), and the
  // bodies are destroyed after it.
  btOverlappingPairCache* pairs = broadphase_->getOverlappingPairCache();
  btBroadphasePairArray& all = pairs->getOverlappingPairArray();
  for (int i = all.size() - 1; i >= 0; --i)  // the last pair each time: O(1) per removal
    pairs->removeOverlappingPair(all[i].m_pProxy0, all[i].m_pProxy1, dispatcher_.get());
  dynamics_.reset();
}

btCollisionShape* World::own_shape(std::unique_ptr<btCollisionShape> shape) {
  shapes_.push_back(std::move(shape));
  return shapes_.back().get();
}

void World::own_mesh_data(std::unique_ptr<btStridingMeshInterface> data) {
  mesh_data_.push_back(std::move(data));
}

std::size_t World::add_body(BodySpec spec) {
  assert(spec.shape != nullptr && !index_.count(spec.name));
  assert(spec.kind != BodyKind::kAttached ||
         (spec.attached_to && *spec.attached_to < bodies_.size()));
  const bool dynamic = spec.kind == BodyKind::kDynamic;
  const double mass = dynamic ? spec.mass_kg : 0.0;
  btVector3 inertia(0, 0, 0);
  if (dynamic) {
    if (spec.inertia_kgm2) {
      inertia = to_bt(*spec.inertia_kgm2);
    } else {
      spec.shape->calculateLocalInertia(mass, inertia);
    }
  }
  Body body;
  body.name = spec.name;
  body.kind = spec.kind;
  body.material_name = spec.material_name;
  body.trajectory = std::move(spec.trajectory);
  body.visual_mesh = std::move(spec.visual_mesh);
  if (body.visual_mesh && !body.visual_mesh->load_warnings.empty() &&
      std::find(reported_meshes_.begin(), reported_meshes_.end(), body.visual_mesh.get()) ==
          reported_meshes_.end()) {
    reported_meshes_.push_back(body.visual_mesh.get());
    for (const std::string& warning : body.visual_mesh->load_warnings)
      warnings_.warn(warning_kind::kMeshLoad, "body '" + spec.name + "': " + warning);
  }
  btTransform start = to_bt(spec.X_WB);
  if (spec.kind == BodyKind::kAttached) {
    body.carrier = *spec.attached_to;
    body.X_PB = spec.X_PB;
    start = to_bt(state(body.carrier).pose() * spec.X_PB);
    spec.contact_response = false;
  }
  if (body.trajectory) {
    body.scripted = body.trajectory->evaluate(0.0);
    start = btTransform(to_bt(body.scripted.q_WB), to_bt(body.scripted.p_W_m));
  }
  body.motion_state = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(mass, body.motion_state.get(), spec.shape, inertia);
  info.m_friction = spec.material.friction;
  info.m_restitution = spec.material.restitution;
  body.body = std::make_unique<btRigidBody>(info);
  if (!spec.contact_response) {
    body.body->setCollisionFlags(body.body->getCollisionFlags() |
                                 btCollisionObject::CF_NO_CONTACT_RESPONSE);
  }
  if (spec.kind == BodyKind::kKinematic || spec.kind == BodyKind::kAttached) {
    body.body->setCollisionFlags(body.body->getCollisionFlags() |
                                 btCollisionObject::CF_KINEMATIC_OBJECT);
    body.body->setActivationState(DISABLE_DEACTIVATION);
    body.body->setLinearVelocity(to_bt(body.scripted.v_W_mps));
    body.body->setAngularVelocity(to_bt(body.scripted.w_W_radps));
  } else if (dynamic) {
    body.body->setLinearVelocity(to_bt(spec.v_W_mps));
    body.body->setAngularVelocity(to_bt(spec.w_W_radps));
  }
  if (spec.kind == BodyKind::kAttached || !spec.collides) {
    // No broadphase pairs at all (attached parts ride along for the sensors only).
    dynamics_->addRigidBody(body.body.get(), 0, 0);
  } else {
    dynamics_->addRigidBody(body.body.get());
  }
  index_.emplace(body.name, bodies_.size());
  bodies_.push_back(std::move(body));
  rebalance_broadphase_if_large();
  return bodies_.size() - 1;
}

void World::rebalance_broadphase_if_large() {
  // btDbvt::insert never rebalances: bodies added in spatial order (a grid, a row) grow a chain,
  // and loading became quadratic (40k boxes took 10 s). Rebuilding the tree top-down every
  // kBroadphaseRebuildEvery bodies keeps each insert near log(n). Worlds below the threshold
  // (every shipped scenario) keep Bullet's own tree, so their results are unchanged.
  // The rebuilds come at 4096 bodies, then every max(1024, n / 8) bodies: a fixed period made
  // the rebuilds themselves quadratic (200k bodies: 195 rebuilds of O(n log n)), a growing one
  // keeps their total O(n log n) while an ordered run of inserts stays short next to n.
  const std::size_t n = bodies_.size();
  if (n < kBroadphaseRebuildThreshold) return;
  std::size_t next = kBroadphaseRebuildThreshold;
  while (next < n) next += std::max(kBroadphaseRebuildEvery, next / 8);
  if (next != n) return;
  // A small bottom-up threshold: Bullet's default (128) builds each bucket by O(k^3) pair search.
  constexpr int kBottomUpBelow = 8;
  broadphase_->m_sets[0].optimizeTopDown(kBottomUpBelow);
  broadphase_->m_sets[1].optimizeTopDown(kBottomUpBelow);
}

void World::add_constraint(std::unique_ptr<btTypedConstraint> constraint, bool disable_collisions) {
  dynamics_->addConstraint(constraint.get(), disable_collisions);
  constraints_.push_back(std::move(constraint));
}

void World::add_substep_callback(SubstepCallback callback) {
  callbacks_.push_back(std::move(callback));
}

double World::time_s() const {
  return static_cast<double>(steps_) * physics_.dt_s;
}

void World::drive_kinematic_bodies(double t_s) {
  for (Body& body : bodies_) {
    if (body.kind != BodyKind::kKinematic || !body.trajectory) continue;
    body.scripted = body.trajectory->evaluate(t_s);
    const btTransform X(to_bt(body.scripted.q_WB), to_bt(body.scripted.p_W_m));
    body.motion_state->setWorldTransform(X);
  }
}

void World::step() {
  const int substeps = physics_.substeps;
  const double h = physics_.dt_s / substeps;
  for (int s = 0; s < substeps; ++s) {
    // Times are computed from integer counters so that no rounding accumulates over a run.
    const std::int64_t substep_index = steps_ * substeps + s;
    const double t_start = static_cast<double>(substep_index) * h;
    drive_kinematic_bodies(static_cast<double>(substep_index + 1) * h);
    for (const auto& callback : callbacks_) callback(*this, t_start, h);
    // maxSubSteps = 0: exactly one Bullet step of length h, no interpolation.
    dynamics_->stepSimulation(h, 0, h);
  }
  ++steps_;
  check_joints();
}

namespace {

// World position of a point given in a body's centre-of-mass frame.
btVector3 in_world(const btRigidBody& body, const btVector3& p_B) {
  return body.getCenterOfMassTransform() * p_B;
}

// Separation of a joint's two attachment points, metres (0 for joint types not checked).
double joint_error_m(const btTypedConstraint& c) {
  const btRigidBody& a = c.getRigidBodyA();
  const btRigidBody& b = c.getRigidBodyB();
  switch (c.getConstraintType()) {
    case POINT2POINT_CONSTRAINT_TYPE: {
      const auto& p2p = static_cast<const btPoint2PointConstraint&>(c);
      return (in_world(a, p2p.getPivotInA()) - in_world(b, p2p.getPivotInB())).length();
    }
    case HINGE_CONSTRAINT_TYPE: {
      const auto& hinge = static_cast<const btHingeConstraint&>(c);
      return (in_world(a, hinge.getAFrame().getOrigin()) -
              in_world(b, hinge.getBFrame().getOrigin()))
          .length();
    }
    case SLIDER_CONSTRAINT_TYPE: {
      const auto& slider = static_cast<const btSliderConstraint&>(c);
      const btTransform frame_a = a.getCenterOfMassTransform() * slider.getFrameOffsetA();
      const btVector3 d = in_world(b, slider.getFrameOffsetB().getOrigin()) - frame_a.getOrigin();
      const btVector3 axis = frame_a.getBasis().getColumn(0);  // the slide axis is frame x
      return (d - axis * axis.dot(d)).length();
    }
    default:
      return 0.0;
  }
}

}  // namespace

void World::check_joints() {
  max_joint_error_m_ = 0.0;
  for (const auto& constraint : constraints_) {
    if (!constraint->isEnabled()) continue;
    const double error = joint_error_m(*constraint);
    max_joint_error_m_ = std::max(max_joint_error_m_, error);
    if (error > kJointErrorWarning_m) {
      warnings_.warn(warning_kind::kConstraintError,
                     "the joint between '" + name_of(constraint->getRigidBodyA()) + "' and '" +
                         name_of(constraint->getRigidBodyB()) + "' is " + format_number(error) +
                         " m apart at t = " + format_number(time_s()) +
                         " s (the solver did not hold it; more solver_iterations or substeps "
                         "help)");
    }
  }
}

const std::string& World::name_of(const btRigidBody& body) const {
  static const std::string fixed = "(world)";
  for (const Body& b : bodies_)
    if (b.body.get() == &body) return b.name;
  return fixed;
}

std::optional<std::size_t> World::find_body(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

bool World::body_simulation_disabled(std::size_t index) const {
  return bodies_[index].body->getActivationState() == DISABLE_SIMULATION;
}

void World::set_kinematic_state(std::size_t index, const KinematicState& state) {
  Body& body = bodies_[index];
  assert(body.kind == BodyKind::kKinematic && !body.trajectory);
  body.scripted = state;
  body.motion_state->setWorldTransform(btTransform(to_bt(state.q_WB), to_bt(state.p_W_m)));
}

BodyState World::state(std::size_t index) const {
  const Body& body = bodies_[index];
  BodyState s;
  if (body.kind == BodyKind::kAttached) {
    const BodyState carrier = state(body.carrier);
    const Eigen::Isometry3d X_WB = carrier.pose() * body.X_PB;
    s.p_WB_m = X_WB.translation();
    s.q_WB = Eigen::Quaterniond(X_WB.linear());
    s.w_WB_radps = carrier.w_WB_radps;
    s.v_WB_mps = carrier.v_WB_mps + carrier.w_WB_radps.cross(s.p_WB_m - carrier.p_WB_m);
    return s;
  }
  if (body.kind == BodyKind::kKinematic) {
    s.p_WB_m = body.scripted.p_W_m;
    s.q_WB = body.scripted.q_WB;
    s.v_WB_mps = body.scripted.v_W_mps;
    s.w_WB_radps = body.scripted.w_W_radps;
    return s;
  }
  const btTransform& X = body.body->getWorldTransform();
  s.p_WB_m = to_eigen(X.getOrigin());
  s.q_WB = to_eigen(X.getRotation());
  s.v_WB_mps = to_eigen(body.body->getLinearVelocity());
  s.w_WB_radps = to_eigen(body.body->getAngularVelocity());
  return s;
}

}  // namespace vtr
