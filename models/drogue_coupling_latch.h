// The drogue's reception coupling: a probe that meets the centre body's aft face inside the
// capture radius is held there by the coupling's latches until the pull-out load exceeds the
// release force; then the probe comes out (seed 000 Sec. 1: the receiver "decelerates hard
// enough to disconnect"). The latched coupling is a stiff spring-damper between the contact
// point on the probe and on the drogue (a ball joint: it carries force, no moment), computed
// explicitly, and the pair's collisions are off while it holds. A rigid Bullet joint there would
// close a rigid loop receiver - drogue - hose - reel - tanker with a 300:1 mass ratio at the
// drogue, which the sequential-impulse solver does not converge at 10 iterations (measured: joint
// loads of 100-800 kN on the calm push-in instead of the ~0.7 kN that 100 iterations and 4
// substeps give). Runs before every Bullet substep (World::add_substep_callback).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>

class btRigidBody;

namespace vtr {

class World;

/// Settings of the latch (hose_drogue `params.coupling`).
struct DrogueCouplingParams {
  bool latch = true;               ///< false: the probe only pushes on the face and can slide off
  double release_force_n = 4500;   ///< pull-out load that frees the probe, newtons (about
                                   ///< 1000 lbf; an assumption, no seed gives a value)
  double stiffness_npm = 2.0e5;    ///< the latched coupling's stiffness, N/m
  double damping_nspm = 3.4e3;     ///< its damping, N s/m (about 0.7 of critical on the drogue)
  double face_x_m = 0.0;           ///< the aft face of the centre body, drogue body frame x, m
  double capture_radius_m = 0.0;   ///< contacts this close to the drogue axis latch, metres
  double face_tolerance_m = 0.01;  ///< contacts within this of the face count as on it, metres
};

/// What the latch reports (World port "ENTITY/coupling").
struct DrogueCouplingState {
  std::optional<std::size_t> latched_body;  ///< the body holding the drogue, if latched
  int latches = 0;                          ///< how many times it latched
  int releases = 0;                         ///< how many times the load pulled the probe out
  double load_n = 0.0;  ///< load through the coupling, last substep, newtons (0 unlatched)
};

/// The per-substep latch for one drogue body (register it through a shared_ptr: World callbacks
/// are copied).
class DrogueCouplingLatch {
 public:
  DrogueCouplingLatch(const DrogueCouplingParams& params, std::size_t drogue_body,
                      std::shared_ptr<DrogueCouplingState> state);

  /// World substep callback: applies the latched coupling's force (releasing it above the
  /// release force) or latches a new contact on the face.
  void operator()(World& world, double t_s, double h_s);

 private:
  void hold(World& world);
  void release(World& world);
  void try_latch(World& world);

  DrogueCouplingParams p_;
  std::size_t drogue_body_;
  std::shared_ptr<DrogueCouplingState> state_;
  btRigidBody* holder_ = nullptr;                            // the latched probe's body
  Eigen::Vector3d anchor_holder_ = Eigen::Vector3d::Zero();  // latch point, holder COM frame, m
  Eigen::Vector3d anchor_drogue_ = Eigen::Vector3d::Zero();  // latch point, drogue COM frame, m
  bool armed_ = true;  // false from a release until the probe leaves the face
};

}  // namespace vtr
