#include "models/tanker.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/air_mass.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "interfaces/units.h"
#include "models/scripted_part.h"

namespace vtr {
namespace {}  // namespace

void visit_params(ParamVisitor& v, TankerParams& p) {
  v.number("airspeed_mps", p.airspeed_mps, "m/s", "true airspeed (RflySimAAR default)")
      .within(0, 400, true, false);
  v.number("altitude_m", p.altitude_m, "m",
           "pressure altitude for the ISA air and the Dryden scales")
      .within(0, 20000);
  v.number("heading_deg", p.heading_deg, "deg",
           "compass heading of the flight path (0 north = world +y, 90 east = world +x)");
  v.vector3("hose_exit_xyz_m", p.hose_exit_xyz_m, "m",
            "the drogue-hose unit's exit, tanker body frame (x forward, y left, z up)");
  v.material("body_material", p.body_material, "material of the tanker mesh");
  v.flag("mesh", p.mesh, "false: the tanker is invisible to the sensors");
  v.group("wake", "the wing's horseshoe-vortex wake, elliptic loading (engine/wing_wake.h)", [&] {
    TankerWakeParams& w = p.wake;
    v.flag("enabled", w.enabled, "false: no wing wake (the RflySimAAR hose model has none)");
    v.number("mass_kg", w.mass_kg, "kg", "the weight the wing lifts (lift = m g)").above(0);
    v.number("span_m", w.span_m, "m", "wing span b; the tip vortices are pi b / 4 apart").above(0);
    v.number("core_radius_m", w.core_radius_m, "m", "Burnham-Hallock vortex core radius").above(0);
    v.vector3("quarter_chord_xyz_m", w.quarter_chord_xyz_m, "m",
              "the bound vortex's centre (the wing's quarter chord), tanker body frame");
  });
}

namespace {

// A generic high-wing tanker, authored from primitives in the body frame (x forward, z up):
// fuselage 40 m x 4 m, wing span 44 m, tailplane and fin, a drogue-hose unit fairing under the
// tail.
TriangleMesh tanker_mesh(const Eigen::Vector3d& hose_exit) {
  TriangleMesh mesh;
  Eigen::Isometry3d along_x = Eigen::Isometry3d::Identity();
  along_x.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  append_mesh(mesh, make_cylinder_mesh(2.0, 40.0, 24), along_x);
  auto box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& at) {
    append_mesh(mesh, make_box_mesh(size), Eigen::Isometry3d(Eigen::Translation3d(at)));
  };
  box({6.0, 44.0, 0.6}, {2.0, 0.0, 1.2});                            // wing
  box({4.0, 16.0, 0.4}, {-17.5, 0.0, 1.5});                          // tailplane
  box({5.0, 0.5, 7.0}, {-17.5, 0.0, 5.0});                           // fin
  box({3.0, 1.2, 1.0}, hose_exit + Eigen::Vector3d(1.6, 0.0, 0.6));  // hose-drum unit fairing
  return mesh;
}

constexpr const char* kBody = "body";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const TankerParams&) {
  return {kBody};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const TankerParams& p = entity.params.get<TankerParams>();
  const double yaw = deg_to_rad(90.0 - p.heading_deg);
  // The tanker flies through the environment's air at its true airspeed: the world (its trim
  // frame) moves with the steady wind plus the airspeed along the heading, at the tanker's
  // altitude, so the air streams past at exactly airspeed_mps whatever the wind (a steady wind
  // only changes the ground track, which nothing in the trim frame sees).
  const Eigen::Matrix3d R_WT = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::shared_ptr<AirMass> air = world.port<AirMass>("air");
  air->set_frame_motion(
      p.altitude_m, scenario.environment.wind.velocity_mps + p.airspeed_mps * R_WT.col(0), R_WT);
  if (p.wake.enabled && p.airspeed_mps > 0.0) {
    // Level flight: lift = weight, in the trim frame the air streams along -x of the tanker.
    HorseshoeVortex w;
    w.bound_centre_W_m = entity.pose.xyz_m + R_WT * p.wake.quarter_chord_xyz_m;
    w.left_W = R_WT.col(1);
    w.downstream_W = -R_WT.col(0);
    w.vortex_spacing_m = kPi / 4.0 * p.wake.span_m;
    w.circulation_m2ps = elliptic_root_circulation_m2ps(
        p.wake.mass_kg * scenario.physics.gravity_mps2.norm(),
        air->properties(w.bound_centre_W_m).density_kgpm3, p.airspeed_mps, p.wake.span_m);
    w.core_radius_m = p.wake.core_radius_m;
    air->set_wing_wake(w);
  }

  EntitySpec level = entity;
  level.pose.rpy_deg = {0.0, 0.0, rad_to_deg(yaw)};
  btCollisionShape* shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(1.0)));
  std::shared_ptr<const TriangleMesh> visual;
  if (p.mesh) visual = std::make_shared<const TriangleMesh>(tanker_mesh(p.hose_exit_xyz_m));
  const std::size_t body = add_scripted_part(world, entity.name + "/" + kBody, shape, visual,
                                             p.body_material, level, MotionSpec{}, scenario);
  world.set_port(entity.name, std::make_shared<TankerPort>(TankerPort{body, p.hose_exit_xyz_m}));
}

}  // namespace

ModelType tanker_model_type() {
  ModelType type;
  type.name = "tanker";
  type.description = "tanker in straight, level flight: hose exit, ISA air, Dryden turbulence";
  declare_params<TankerParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<TankerParams>()); };
  type.frame_airspeed_mps = [](const ParamSet& params) {
    return params.get<TankerParams>().airspeed_mps;
  };
  return type;
}

}  // namespace vtr
