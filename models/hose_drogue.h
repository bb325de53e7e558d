// `model: hose_drogue` — the refuelling hose and drogue trailed by a `tanker` entity, in Bullet:
// N rigid cylinder links joined by ball joints (btPoint2PointConstraint), the first pinned to the
// tanker's hose exit, the drogue pinned to the last. Each substep every link gets the cross-flow
// drag and skin friction of models/hose_aero.h and the drogue its canopy drag, applied at the
// canopy ring (so the drogue weathervanes into the relative wind). The hose starts in its steady
// trail (models/hose_static_trail.h). Defaults: the RflySimAAR hose-drogue (Beihang, Ch. 10).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/extensions.h"
#include "models/drogue_coupling_latch.h"
#include "models/hose_static_trail.h"

class btJointFeedback;

namespace vtr {

/// Resolved parameters.
struct HoseDrogueParams {
  std::string tanker;                ///< the tanker entity (defined above this one)
  double length_m = 15.0;            ///< hose length, metres
  int links = 10;                    ///< number of rigid links N (1..200)
  double first_link_m = 2.0;         ///< length of the link at the tanker (the rest share
                                     ///< length_m - first_link_m equally), metres
  double linear_density_kgpm = 4.1;  ///< hose mass per length, kg/m
  double outer_radius_m = 0.0336;    ///< hose outer radius, metres
  double drogue_mass_kg = 29.5;      ///< kg
  double drogue_diameter_m = 0.61;   ///< canopy ring outer diameter, metres
  double drogue_cd = 0.8;            ///< drogue drag coefficient on pi D^2 / 4
  std::optional<double> normal_cd;   ///< fixes the hose cross-flow C_d (else Reynolds law)
  bool aerodynamics = true;          ///< aerodynamics.enabled; false: no air loads (energy checks)
  /// aerodynamics.reynolds_basis: the speed the cross-flow Reynolds number uses.
  ReynoldsBasis reynolds_basis = ReynoldsBasis::kTotal;
  /// Hose-drum take-up: the hose leaves from a reel carriage of equivalent mass reel_mass_kg that
  /// slides along the exit direction (up to reel_travel_m into the tanker) and is pulled in with
  /// reel_tension_n. In trail the hose tension holds it against its stop; when the probe pushes
  /// the drogue and the tension falls, the reel takes up the slack.
  bool reel_take_up = false;
  double reel_mass_kg = 68.0;      ///< equivalent mass of the drum, kg (RflySimAAR)
  double reel_tension_n = 1610.0;  ///< take-up force, newtons (RflySimAAR initial tension)
  double reel_travel_m = 5.0;      ///< how far the reel can take the hose in, metres
  /// The reception coupling's latches (models/drogue_coupling_latch.h); the face and radius are
  /// set from the drogue's geometry.
  DrogueCouplingParams coupling;
  std::string hose_material = "default";         ///< what the LiDAR sees of the hose
  std::string ring_material = "default";         ///< the canopy ring band
  std::string canopy_material = "default";       ///< the canopy fabric
  std::string centre_body_material = "default";  ///< the centre body (coupling)
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, HoseDrogueParams& p);

/// The chain described by the params (link lengths from the tanker down).
HoseChain hose_chain(const HoseDrogueParams& params);

/// Run-time view of a hose, published as World port "ENTITY/hose". The drogue's DrogueTarget is
/// published as "ENTITY" (its body is the canopy ring, +x pointing aft at the receiver).
struct HoseDroguePort {
  std::size_t tanker_body = 0;                              ///< the tanker's body index
  Eigen::Vector3d hose_exit_T_m = Eigen::Vector3d::Zero();  ///< hose exit, tanker frame, m
  std::vector<std::size_t> links;                           ///< link bodies, tanker first
  std::vector<double> link_lengths_m;                       ///< metres, tanker first
  std::size_t drogue_body = 0;  ///< the drogue's rigid body; its origin is the hose coupling and
                                ///< centre of mass, its +x the drogue axis (aft)
  double ring_offset_m = 0.0;   ///< canopy ring centre along drogue +x from the coupling, metres
  /// Extra force on the drogue's centre of mass, world frame, newtons (tests, disturbances).
  Eigen::Vector3d external_drogue_force_n = Eigen::Vector3d::Zero();
  /// Force the hose pulls on the tanker at the exit during the last substep, world frame, N.
  Eigen::Vector3d exit_force_n = Eigen::Vector3d::Zero();
  std::shared_ptr<btJointFeedback> exit_joint_feedback;  ///< Bullet's record of that joint
  std::optional<std::size_t> reel_body;                  ///< the reel carriage (reel_take_up only)
  double reel_tension_n = 0.0;                           ///< take-up force on the carriage, newtons
};

/// The registry entry. Ports: "ENTITY" (DrogueTarget), "ENTITY/hose" (HoseDroguePort) and
/// "ENTITY/coupling" (DrogueCouplingState). Parts: ENTITY/link_00 .. link_NN (dynamic cylinders, no
/// collisions), ENTITY/drogue (dynamic: the centre body, which collides with a probe),
/// ENTITY/canopy_ring and ENTITY/canopy (attached to the drogue, seen only).
ModelType hose_drogue_model_type();

}  // namespace vtr
