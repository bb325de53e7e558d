#include "models/hose_drogue.h"

#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/air_mass.h"
#include "engine/bullet_convert.h"
#include "engine/entity_loader.h"
#include "engine/mesh.h"
#include "engine/mesh_primitives.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "interfaces/units.h"
#include "models/drogue_target.h"
#include "models/hose_aero.h"
#include "models/tanker.h"

namespace vtr {
namespace {

// The MA-3 assets (models/assets/ma3_*.gltf) are authored at a 27 in ring with the centre body
// 0.30-0.60 m on their +x side; here they are turned so that the centre body leads (toward the
// tanker) and the open canopy faces aft, as on a real drogue.
constexpr double kAuthoredDiameterM = 0.6858;
constexpr double kAuthoredCouplingM = 0.60;    // front face of the centre body
constexpr double kAuthoredBodyLengthM = 0.30;  // centre-body length
constexpr double kBandWidthM = 0.1016;         // canopy ring band (4 in), as authored
constexpr double kDrogueRadiusOfGyrationM = 0.25;

}  // namespace

void visit_params(ParamVisitor& v, HoseDrogueParams& p) {
  v.entity("tanker", p.tanker, {"tanker"}, "the tanker entity (defined above this one)");
  v.number("length_m", p.length_m, "m", "hose length").above(0);
  v.integer("links", p.links, "", "number of rigid links N").within(1, 200);
  if (v.parsing() && p.links == 1) p.first_link_m = p.length_m;
  v.number("first_link_m", p.first_link_m, "m",
           "length of the link at the tanker (the rest share length_m - first_link_m)")
      .above(0);
  v.require(
      p.links == 1 ? std::abs(p.first_link_m - p.length_m) < 1e-12 : p.first_link_m < p.length_m,
      "first_link_m",
      p.links == 1 ? "must equal length_m for a single link" : "must be < length_m");
  v.number("linear_density_kgpm", p.linear_density_kgpm, "kg/m", "hose mass per length").above(0);
  v.number("outer_radius_m", p.outer_radius_m, "m", "hose outer radius").above(0);
  v.number("drogue_mass_kg", p.drogue_mass_kg, "kg", "drogue mass").above(0);
  v.number("drogue_diameter_m", p.drogue_diameter_m, "m", "canopy ring outer diameter").above(0);
  v.require(p.drogue_diameter_m > 2.0 * 4 * kInch, "drogue_diameter_m",
            "must exceed 8 in (the capture radius is 4 in inside the ring)");
  v.number("drogue_cd", p.drogue_cd, "", "drogue drag coefficient on pi D^2 / 4").at_least(0);
  v.optional_number("normal_cd", p.normal_cd, "",
                    "fixes the hose cross-flow C_d (absent: the Reynolds-number law)")
      .at_least(0);
  v.group("aerodynamics", "the hose and drogue air loads (models/hose_aero.h)", [&] {
    v.flag("enabled", p.aerodynamics, "false: no hose or drogue air loads (energy checks)");
    std::string basis = p.reynolds_basis == ReynoldsBasis::kNormal ? "normal" : "total";
    v.choice("reynolds_basis", basis, {"total", "normal"},
             "the cross-flow Reynolds number from the total airspeed (RflySimAAR's law and its "
             "published trails) or from the speed across the hose (independence principle)");
    p.reynolds_basis = basis == "normal" ? ReynoldsBasis::kNormal : ReynoldsBasis::kTotal;
  });
  v.flag("reel_take_up", p.reel_take_up, "the hose leaves from a sprung reel carriage");
  v.number("reel_mass_kg", p.reel_mass_kg, "kg", "equivalent mass of the drum (RflySimAAR)")
      .above(0);
  v.number("reel_tension_n", p.reel_tension_n, "N", "take-up force (RflySimAAR initial tension)")
      .above(0);
  v.number("reel_travel_m", p.reel_travel_m, "m", "how far the reel can take the hose in").above(0);
  v.group("coupling", "the reception coupling's latches (models/drogue_coupling_latch.h)", [&] {
    v.flag("latch", p.coupling.latch,
           "a probe meeting the centre body's face inside the capture radius is held there");
    v.number("release_force_n", p.coupling.release_force_n, "N",
             "pull-out load that frees the probe (an assumption: about 1000 lbf)")
        .above(0);
    v.number("stiffness_npm", p.coupling.stiffness_npm, "N/m",
             "stiffness of the latched coupling (a spring-damper between the contact points)")
        .within(1e3, 1e7);
    v.number("damping_nspm", p.coupling.damping_nspm, "N s/m", "damping of the latched coupling")
        .within(0, 1e5);
    // The coupling's force is explicit: it must be resolved by the Bullet substep h on the
    // drogue's mass m (k h^2 / m <= 0.25, i.e. omega h <= 0.5; c h / m <= 0.5).
    if (v.parsing() && v.scenario() != nullptr) {
      const PhysicsSpec& physics = v.scenario()->physics;
      const double h = physics.dt_s / std::max(physics.substeps, 1);
      v.require(p.coupling.stiffness_npm * h * h / p.drogue_mass_kg <= 0.25, "stiffness_npm",
                "is too stiff for the physics step: needs stiffness * h^2 / drogue_mass_kg <= 0.25 "
                "(h = dt_s / substeps); use more substeps or a softer coupling");
      v.require(p.coupling.damping_nspm * h / p.drogue_mass_kg <= 0.5, "damping_nspm",
                "is too high for the physics step: needs damping * h / drogue_mass_kg <= 0.5 "
                "(h = dt_s / substeps); use more substeps or less damping");
    }
  });
  v.material("hose_material", p.hose_material, "what the LiDAR sees of the hose");
  v.material("ring_material", p.ring_material, "the canopy ring band");
  v.material("canopy_material", p.canopy_material, "the canopy fabric");
  v.material("centre_body_material", p.centre_body_material, "the centre body (coupling)");
}

namespace {

// An MA-3 asset turned to lead with its centre body, scaled, then shifted by `x` along +x.
std::shared_ptr<const TriangleMesh> drogue_part(const std::string& asset, double scale, double x,
                                                const std::string& entity) {
  const TriangleMesh authored = load_mesh_file(
      "shipped:models/assets/" + asset, Eigen::Vector3d::Constant(scale), "entities." + entity);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, 0, 0);
  auto mesh = std::make_shared<TriangleMesh>();
  append_mesh(*mesh, authored, X);
  return mesh;
}

Eigen::Isometry3d pose_along(const Eigen::Vector3d& p, const Eigen::Vector3d& x_axis) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), x_axis)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

class HoseAerodynamics {
 public:
  HoseAerodynamics(HoseDrogueParams p, std::shared_ptr<HoseDroguePort> port,
                   std::shared_ptr<const AirMass> air)
      : p_(std::move(p)), port_(std::move(port)), air_(std::move(air)) {}

  void operator()(World& world, double, double) {
    // Bullet adds to the feedback; the last substep's value is what we publish.
    port_->exit_force_n = -to_eigen(port_->exit_joint_feedback->m_appliedForceBodyB);
    *port_->exit_joint_feedback = btJointFeedback();
    btRigidBody* drogue = world.bullet_body(port_->drogue_body);
    drogue->applyCentralForce(to_bt(port_->external_drogue_force_n));
    if (port_->reel_body) {
      // Take-up pulls the carriage forward, into the tanker.
      const Eigen::Vector3d forward = world.state(port_->tanker_body).pose().linear().col(0);
      world.bullet_body(*port_->reel_body)
          ->applyCentralForce(to_bt(port_->reel_tension_n * forward));
    }
    if (!p_.aerodynamics) return;
    for (std::size_t k = 0; k < port_->links.size(); ++k) {
      btRigidBody* link = world.bullet_body(port_->links[k]);
      const Eigen::Vector3d p_link = to_eigen(link->getWorldTransform().getOrigin());
      const AirProperties& a = air_->properties(p_link);
      const Eigen::Vector3d wind = air_->velocity_W_mps(p_link);
      HoseLinkAero aero;
      aero.radius_m = p_.outer_radius_m;
      aero.length_m = port_->link_lengths_m[k];
      aero.air_density_kgpm3 = a.density_kgpm3;
      aero.kinematic_viscosity_m2ps = a.kinematic_viscosity_m2ps;
      aero.fixed_normal_cd = p_.normal_cd;
      aero.reynolds_basis = p_.reynolds_basis;
      const Eigen::Vector3d axis = to_eigen(link->getWorldTransform().getBasis().getColumn(0));
      const Eigen::Vector3d v = to_eigen(link->getLinearVelocity()) - wind;
      link->applyCentralForce(to_bt(hose_link_aero_force(aero, v, axis)));
    }
    // Canopy drag acts at the ring (the centre of pressure), behind the coupling.
    const btTransform& X = drogue->getWorldTransform();
    const btVector3 arm = X.getBasis().getColumn(0) * static_cast<btScalar>(port_->ring_offset_m);
    const Eigen::Vector3d p_ring = to_eigen(X.getOrigin() + arm);
    const AirProperties& a = air_->properties(p_ring);
    const Eigen::Vector3d v_ring =
        to_eigen(drogue->getVelocityInLocalPoint(arm)) - air_->velocity_W_mps(p_ring);
    drogue->applyForce(
        to_bt(drogue_drag_force(a.density_kgpm3, p_.drogue_diameter_m, p_.drogue_cd, v_ring)), arm);
  }

 private:
  HoseDrogueParams p_;
  std::shared_ptr<HoseDroguePort> port_;
  std::shared_ptr<const AirMass> air_;
};

constexpr const char* kDrogue = "drogue";
constexpr const char* kCanopyRing = "canopy_ring";
constexpr const char* kCanopy = "canopy";
constexpr const char* kReel = "reel";

// Hose link k's PART name: link_00, link_01, ...
std::string link_part(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "link_%02zu", k);
  return name;
}

// The PART names of the bodies build() adds, in build order (ModelType::parts): one link per
// hose_chain() link length.
std::vector<std::string> parts(const HoseDrogueParams& p) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < hose_chain(p).link_lengths_m.size(); ++k) out.push_back(link_part(k));
  for (const char* part : {kDrogue, kCanopyRing, kCanopy}) out.push_back(part);
  if (p.reel_take_up) out.push_back(kReel);
  return out;
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const HoseDrogueParams& p = entity.params.get<HoseDrogueParams>();
  const auto tanker = world.port<TankerPort>(p.tanker);
  const auto air = world.port<AirMass>("air");
  const HoseChain chain = hose_chain(p);
  const Eigen::Isometry3d X_WT = world.state(tanker->body).pose();
  const Eigen::Vector3d exit_W = X_WT * tanker->hose_exit_T_m;
  // The steady trail in the air as it is where the parts hang (the tanker's wake varies along
  // the hose): solve in the exit's air, then a few times in the air at the solved links' middles
  // and the drogue. In a uniform stream every pass gives the first one's answer exactly.
  const AirProperties& exit_air = air->properties(exit_W);
  HoseTrail trail =
      solve_hose_trail(chain, exit_air, air->velocity_W_mps(exit_W), scenario.physics.gravity_mps2);
  for (int pass = 0; pass < 6; ++pass) {
    std::vector<Eigen::Vector3d> winds;
    for (std::size_t k = 0; k < chain.link_lengths_m.size(); ++k)
      winds.push_back(
          air->velocity_W_mps(exit_W + 0.5 * (trail.joints_m[k] + trail.joints_m[k + 1])));
    trail = solve_hose_trail(chain, exit_air, winds,
                             air->velocity_W_mps(exit_W + trail.joints_m.back()),
                             scenario.physics.gravity_mps2);
  }

  auto port = std::make_shared<HoseDroguePort>();
  port->tanker_body = tanker->body;
  port->hose_exit_T_m = tanker->hose_exit_T_m;
  port->link_lengths_m = chain.link_lengths_m;
  const MaterialSpec& hose_material = scenario.materials.at(p.hose_material);
  for (std::size_t k = 0; k < chain.link_lengths_m.size(); ++k) {
    const double l = chain.link_lengths_m[k], r = p.outer_radius_m;
    const double m = p.linear_density_kgpm * l;
    BodySpec link;
    link.name = entity.name + "/" + link_part(k);
    link.shape = world.own_shape(std::make_unique<btCylinderShapeX>(btVector3(
        static_cast<btScalar>(l / 2), static_cast<btScalar>(r), static_cast<btScalar>(r))));
    link.kind = BodyKind::kDynamic;
    link.mass_kg = m;
    // A thin rod: m l^2 / 12 across; its spin about the axis (m r^2 / 2, which no ball joint can
    // drive) is raised to 1/20 of that to keep the solver well conditioned.
    const double across = m * (3 * r * r + l * l) / 12.0;
    link.inertia_kgm2 = Eigen::Vector3d(std::max(m * r * r / 2, across / 20), across, across);
    link.X_WB =
        pose_along(exit_W + 0.5 * (trail.joints_m[k] + trail.joints_m[k + 1]), trail.link_axes[k]);
    link.material = hose_material;
    link.material_name = p.hose_material;
    Eigen::Isometry3d along_x = Eigen::Isometry3d::Identity();
    along_x.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    auto mesh = std::make_shared<TriangleMesh>();
    append_mesh(*mesh, make_cylinder_mesh(r, l, 12), along_x);
    link.visual_mesh = mesh;
    link.collides = false;
    port->links.push_back(world.add_body(std::move(link)));
  }

  // The drogue: origin at the coupling (hose end, centre of mass), +x aft along the drogue axis.
  const double scale = p.drogue_diameter_m / kAuthoredDiameterM;
  port->ring_offset_m = kAuthoredCouplingM * scale;
  const double capture_radius = p.drogue_diameter_m / 2 - 4 * kInch;
  const double body_length = kAuthoredBodyLengthM * scale;
  auto compound = std::make_unique<btCompoundShape>();
  btCollisionShape* coupler = world.own_shape(std::make_unique<btCylinderShapeX>(
      btVector3(static_cast<btScalar>(body_length / 2), static_cast<btScalar>(capture_radius),
                static_cast<btScalar>(capture_radius))));
  compound->addChildShape(btTransform(btQuaternion::getIdentity(),
                                      btVector3(static_cast<btScalar>(body_length / 2), 0, 0)),
                          coupler);
  BodySpec drogue;
  drogue.name = entity.name + "/" + kDrogue;
  drogue.shape = world.own_shape(std::move(compound));
  drogue.kind = BodyKind::kDynamic;
  drogue.mass_kg = p.drogue_mass_kg;
  const double k2 = kDrogueRadiusOfGyrationM * kDrogueRadiusOfGyrationM;
  drogue.inertia_kgm2 = Eigen::Vector3d(0.5, 1.0, 1.0) * p.drogue_mass_kg * k2;
  drogue.X_WB = pose_along(exit_W + trail.joints_m.back(), trail.drogue_axis);
  drogue.material = scenario.materials.at(p.centre_body_material);
  drogue.material_name = p.centre_body_material;
  drogue.visual_mesh = drogue_part("ma3_centre_body.gltf", scale, port->ring_offset_m, entity.name);
  port->drogue_body = world.add_body(std::move(drogue));
  const Eigen::Isometry3d X_DR(Eigen::Translation3d(port->ring_offset_m, 0, 0));
  std::size_t ring = 0;
  for (auto [part, asset, material] :
       {std::tuple{kCanopyRing, "ma3_canopy_ring.gltf", p.ring_material},
        {kCanopy, "ma3_canopy.gltf", p.canopy_material}}) {
    BodySpec b;
    b.name = entity.name + "/" + part;
    b.shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(0.01)));
    b.kind = BodyKind::kAttached;
    b.attached_to = port->drogue_body;
    b.X_PB = X_DR;
    b.material = scenario.materials.at(material);
    b.material_name = material;
    b.visual_mesh = drogue_part(asset, scale, 0.0, entity.name);
    const std::size_t index = world.add_body(std::move(b));
    if (ring == 0) ring = index;
  }

  // The hose leaves from the tanker itself, or from a reel carriage sliding along the tanker's
  // axis (slider x = aft; position 0 = fully paid out at the exit, down to -travel).
  std::size_t hose_root = tanker->body;
  Eigen::Vector3d root_pivot = tanker->hose_exit_T_m;
  if (p.reel_take_up) {
    const Eigen::Matrix3d R_TS =
        Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    BodySpec reel;
    reel.name = entity.name + "/" + kReel;
    reel.shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(0.1)));
    reel.kind = BodyKind::kDynamic;
    reel.mass_kg = p.reel_mass_kg;
    reel.inertia_kgm2 = Eigen::Vector3d::Constant(p.reel_mass_kg * 0.01);
    Eigen::Isometry3d frame_T = Eigen::Isometry3d::Identity();
    frame_T.linear() = R_TS;
    frame_T.translation() = tanker->hose_exit_T_m;
    reel.X_WB = X_WT * frame_T;
    reel.collides = false;
    port->reel_body = world.add_body(std::move(reel));
    port->reel_tension_n = p.reel_tension_n;
    btRigidBody* reel_body = world.bullet_body(*port->reel_body);
    reel_body->setActivationState(DISABLE_DEACTIVATION);
    auto slider =
        std::make_unique<btSliderConstraint>(*world.bullet_body(tanker->body), *reel_body,
                                             to_bt(frame_T), btTransform::getIdentity(), true);
    slider->setLowerLinLimit(static_cast<btScalar>(-p.reel_travel_m));
    slider->setUpperLinLimit(0);
    slider->setLowerAngLimit(0);
    slider->setUpperAngLimit(0);
    world.add_constraint(std::move(slider), true);
    hose_root = *port->reel_body;
    root_pivot = Eigen::Vector3d::Zero();
  }

  // Ball joints: hose root -> link 0 -> ... -> link N-1 -> drogue coupling.
  auto pin = [&](std::size_t a, const Eigen::Vector3d& in_a, std::size_t b,
                 const Eigen::Vector3d& in_b) {
    auto joint = std::make_unique<btPoint2PointConstraint>(
        *world.bullet_body(a), *world.bullet_body(b), to_bt(in_a), to_bt(in_b));
    btPoint2PointConstraint* raw = joint.get();
    world.add_constraint(std::move(joint), true);
    return raw;
  };
  const auto half = [&](std::size_t k) { return 0.5 * chain.link_lengths_m[k]; };
  btPoint2PointConstraint* exit_joint =
      pin(hose_root, root_pivot, port->links[0], Eigen::Vector3d(-half(0), 0, 0));
  for (std::size_t k = 0; k + 1 < port->links.size(); ++k)
    pin(port->links[k], Eigen::Vector3d(half(k), 0, 0), port->links[k + 1],
        Eigen::Vector3d(-half(k + 1), 0, 0));
  const std::size_t last = port->links.size() - 1;
  pin(port->links[last], Eigen::Vector3d(half(last), 0, 0), port->drogue_body,
      Eigen::Vector3d::Zero());
  port->exit_joint_feedback = std::make_shared<btJointFeedback>();
  exit_joint->setJointFeedback(port->exit_joint_feedback.get());
  exit_joint->enableFeedback(true);
  port->exit_force_n = trail.exit_force_n;
  for (std::size_t b : port->links) world.bullet_body(b)->setActivationState(DISABLE_DEACTIVATION);
  world.bullet_body(port->drogue_body)->setActivationState(DISABLE_DEACTIVATION);

  world.add_substep_callback(HoseAerodynamics(p, port, air));
  DrogueCouplingParams coupling = p.coupling;
  coupling.face_x_m = body_length;
  coupling.capture_radius_m = capture_radius;
  auto coupling_state = std::make_shared<DrogueCouplingState>();
  auto latch = std::make_shared<DrogueCouplingLatch>(coupling, port->drogue_body, coupling_state);
  world.add_substep_callback([latch](World& w, double t_s, double h_s) { (*latch)(w, t_s, h_s); });
  world.set_port(entity.name + "/coupling", coupling_state);
  world.set_port(entity.name + "/hose", port);
  const double r_out = p.drogue_diameter_m / 2;
  world.set_port(entity.name, std::make_shared<DrogueTarget>(DrogueTarget{
                                  ring, r_out, {{r_out, r_out - kBandWidthM * scale, 0.0}}}));
}

}  // namespace

HoseChain hose_chain(const HoseDrogueParams& p) {
  HoseChain c;
  c.link_lengths_m.push_back(p.first_link_m);
  for (int k = 1; k < p.links; ++k)
    c.link_lengths_m.push_back((p.length_m - p.first_link_m) / (p.links - 1));
  c.radius_m = p.outer_radius_m;
  c.linear_density_kgpm = p.linear_density_kgpm;
  c.fixed_normal_cd = p.normal_cd;
  c.reynolds_basis = p.reynolds_basis;
  c.drogue_mass_kg = p.drogue_mass_kg;
  c.drogue_diameter_m = p.drogue_diameter_m;
  c.drogue_cd = p.drogue_cd;
  c.aerodynamics = p.aerodynamics;
  return c;
}

ModelType hose_drogue_model_type() {
  ModelType type;
  type.name = "hose_drogue";
  type.description = "refuelling hose (rigid links, aero loads) and MA-3 drogue behind a tanker";
  declare_params<HoseDrogueParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<HoseDrogueParams>()); };
  return type;
}

}  // namespace vtr
