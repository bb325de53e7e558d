#include "models/drogue_coupling_latch.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/world.h"

namespace vtr {

DrogueCouplingLatch::DrogueCouplingLatch(const DrogueCouplingParams& params,
                                         std::size_t drogue_body,
                                         std::shared_ptr<DrogueCouplingState> state)
    : p_(params), drogue_body_(drogue_body), state_(std::move(state)) {}

void DrogueCouplingLatch::operator()(World& world, double, double) {
  if (!p_.latch) return;
  if (holder_ != nullptr) {
    hold(world);
  } else {
    try_latch(world);
  }
}

void DrogueCouplingLatch::hold(World& world) {
  btRigidBody* drogue = world.bullet_body(drogue_body_);
  const btTransform& X_d = drogue->getCenterOfMassTransform();
  const btTransform& X_h = holder_->getCenterOfMassTransform();
  const btVector3 p_d = X_d * to_bt(anchor_drogue_), p_h = X_h * to_bt(anchor_holder_);
  const btVector3 r_d = p_d - X_d.getOrigin(), r_h = p_h - X_h.getOrigin();
  const Eigen::Vector3d stretch = to_eigen(p_h - p_d);
  const Eigen::Vector3d slip =
      to_eigen(holder_->getVelocityInLocalPoint(r_h) - drogue->getVelocityInLocalPoint(r_d));
  const Eigen::Vector3d on_drogue = p_.stiffness_npm * stretch + p_.damping_nspm * slip;
  const Eigen::Vector3d aft = to_eigen(X_d.getBasis().getColumn(0));
  state_->load_n = on_drogue.norm();
  // Pull-out: the probe drawing the drogue aft (its +x) against the latches. A push into the
  // seat (contact, pushing the hose in) never releases.
  if (on_drogue.dot(aft) > p_.release_force_n) {
    release(world);
    ++state_->releases;
    return;
  }
  drogue->applyForce(to_bt(on_drogue), r_d);
  holder_->applyForce(to_bt(-on_drogue), r_h);
}

void DrogueCouplingLatch::release(World& world) {
  btRigidBody* drogue = world.bullet_body(drogue_body_);
  drogue->setIgnoreCollisionCheck(holder_, false);
  holder_->setIgnoreCollisionCheck(drogue, false);
  holder_ = nullptr;
  state_->latched_body.reset();
  state_->load_n = 0.0;
  armed_ = false;
}

void DrogueCouplingLatch::try_latch(World& world) {
  btRigidBody* drogue = world.bullet_body(drogue_body_);
  btDispatcher* dispatcher = world.dynamics().getDispatcher();
  bool on_face = false;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const bool drogue_is_a = m->getBody0() == drogue;
    if (!drogue_is_a && m->getBody1() != drogue) continue;
    const btCollisionObject* other = drogue_is_a ? m->getBody1() : m->getBody0();
    const btRigidBody* other_body = btRigidBody::upcast(other);
    if (other_body == nullptr || other_body->getInvMass() == 0) continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& c = m->getContactPoint(j);
      if (c.getDistance() > p_.face_tolerance_m) continue;
      const btVector3& on_drogue = drogue_is_a ? c.m_localPointA : c.m_localPointB;
      const double radial = std::hypot(on_drogue.y(), on_drogue.z());
      if (on_drogue.x() < p_.face_x_m - p_.face_tolerance_m || radial >= p_.capture_radius_m)
        continue;
      on_face = true;
      if (!armed_) continue;
      // Latch where the probe meets the face.
      const btVector3 at_W = 0.5 * (c.getPositionWorldOnA() + c.getPositionWorldOnB());
      holder_ = const_cast<btRigidBody*>(other_body);
      anchor_holder_ = to_eigen(holder_->getCenterOfMassTransform().inverse() * at_W);
      anchor_drogue_ = to_eigen(drogue->getCenterOfMassTransform().inverse() * at_W);
      // No contact between them while latched: the pair is no longer collided, and the points
      // found so far are dropped (Bullet would otherwise keep solving them).
      drogue->setIgnoreCollisionCheck(holder_, true);
      holder_->setIgnoreCollisionCheck(drogue, true);
      dispatcher->clearManifold(m);
      for (std::size_t b = 0; b < world.body_count(); ++b)
        if (world.bullet_body(b) == holder_) state_->latched_body = b;
      ++state_->latches;
      hold(world);
      return;
    }
  }
  // A released probe must leave the face before the latches can take it again.
  if (!on_face) armed_ = true;
}

}  // namespace vtr
