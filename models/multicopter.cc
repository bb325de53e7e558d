#include "models/multicopter.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "engine/air_mass.h"
#include "engine/bullet_convert.h"
#include "engine/input_error.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/rotor_wake.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "interfaces/units.h"

namespace vtr {

std::vector<std::string> multicopter_preset_names() {
  return {"hexacopter", "octocopter"};
}

MulticopterParams multicopter_preset(const std::string& name) {
  MulticopterParams p;  // the struct defaults are RotorS's firefly hexacopter
  p.preset = name;
  if (name == "octocopter") {
    // Same motors and propellers on 8 arms: the mass grows with the rotor count (the same hover
    // speed and thrust margin), the arm so that neighbouring rotors keep the firefly's spacing
    // (L sin(pi/N) held: 0.215 sin(pi/6) / sin(pi/8) = 0.281 m), the inertia as m L^2 (x 2.278).
    p.rotors = 8;
    p.mass_kg = 2.0;
    p.arm_length_m = 0.281;
    p.inertia_kgm2 = Eigen::Vector3d(0.0792, 0.1045, 0.2225);
  }
  return p;
}

void visit_params(ParamVisitor& v, MulticopterMarkers& m) {
  v.custom("layout_m", {"[[x, y, z], ...]", "m", "marker centres in the body frame",
                        [&](const ConfigNode& node) {
                          m.layout_m.clear();
                          for (const ConfigNode& item : node.items())
                            m.layout_m.push_back(item.as_vector3());
                          if (m.layout_m.empty()) node.fail("expected at least one [x, y, z]");
                        },
                        [&] {
                          YAML::Node out(YAML::NodeType::Sequence);
                          for (const Eigen::Vector3d& c : m.layout_m) out.push_back(vector_node(c));
                          return out;
                        }});
  v.number("radius_m", m.radius_m, "m", "marker sphere radius").within(0, 0.5, true);
  v.material("material", m.material, "the spheres' scenario material");
}

void visit_params(ParamVisitor& v, MulticopterParams& p) {
  v.choice("preset", p.preset, multicopter_preset_names(),
           "airframe whose defaults the other keys start from");
  if (v.parsing()) p = multicopter_preset(p.preset);
  v.integer("rotors", p.rotors, "", "number of rotors N: 4, 6 or 8").within(4, 8);
  v.require(p.rotors % 2 == 0, "rotors", "must be 4, 6 or 8");
  v.choice("frame_layout", p.frame_layout, {"x", "plus"},
           "x: no rotor on the nose; plus: rotor 0 on the nose (+x)");
  v.number("arm_length_m", p.arm_length_m, "m", "centre to rotor axis").above(0);
  v.number("mass_kg", p.mass_kg, "kg", "total mass").above(0);
  v.vector3("inertia_kgm2", p.inertia_kgm2, "kg m^2", "principal inertia Ixx, Iyy, Izz");
  v.require(p.inertia_kgm2.minCoeff() > 0.0, "inertia_kgm2", "every component must be > 0");
  v.number("motor_constant", p.motor_constant, "N/(rad/s)^2", "k_F: rotor thrust = k_F w^2")
      .above(0);
  v.number("moment_constant", p.moment_constant, "m", "k_M: rotor drag torque = k_M * thrust")
      .at_least(0);
  v.number("motor_time_constant_s", p.motor_time_constant_s, "s",
           "first-order motor lag, spinning up and down")
      .above(0);
  v.number("max_rotor_speed_radps", p.max_rotor_speed_radps, "rad/s", "motor saturation").above(0);
  const double g = v.scenario() != nullptr ? v.scenario()->physics.gravity_mps2.norm() : 9.80665;
  v.require(p.mass_kg * g <
                p.rotors * p.motor_constant * p.max_rotor_speed_radps * p.max_rotor_speed_radps,
            "max_rotor_speed_radps",
            "the rotors cannot lift mass_kg: N k_F max_rotor_speed_radps^2 must exceed m g");
  v.number("rotor_drag_coefficient", p.rotor_drag_coefficient, "N s^2/m",
           "rotor drag -c |w| v_perp, v_perp the hub's airspeed in the rotor plane")
      .at_least(0);
  v.number("rotor_radius_m", p.rotor_radius_m, "m", "propeller disc radius (mesh and collision)")
      .above(0);
  v.require(p.rotor_radius_m < p.arm_length_m, "rotor_radius_m", "must be below arm_length_m");
  v.vector3("body_drag_nspm", p.body_drag_nspm, "N/(m/s)",
            "linear body drag F_B = -diag(c) v_air_B along the body axes");
  v.require(p.body_drag_nspm.minCoeff() >= 0.0, "body_drag_nspm", "every component must be >= 0");
  v.flag("start_at_hover", p.start_at_hover,
         "rotors start at, and are commanded to, sqrt(m g / (N k_F)); false: at rest");
  v.material("body_material", p.body_material, "centre body and arms");
  v.material("rotor_material", p.rotor_material, "rotor discs");
  v.flag("downwash", p.downwash,
         "its rotors' momentum-theory wake (engine/rotor_wake.h) blows on the other bodies");
  v.custom("markers",
           {"{layout_m, radius_m, material} or absent", "m",
            "red marker spheres on the body (part ENTITY/markers, no collision; absent = none): "
            "layout_m [[x, y, z], ...] centres in the body frame (default: the 7-marker receiver "
            "layout of interfaces/receiver_markers.h), radius_m (default 0.025, (0, 0.5]), "
            "material (required: a scenario material, red for seed 004's detector)",
            [&](const ConfigNode& node) {
              if (node.yaml().IsNull()) return;  // the resolved YAML of a multicopter without
              node.expect_map();
              if (!node.has("material"))
                node.fail("markers needs material: the scenario material of the spheres");
              p.markers.enabled = true;
              ParseVisitor inner(node, *v.scenario());
              visit_params(inner, p.markers);
              inner.finish();
            },
            [&] {
              if (!p.markers.enabled) return YAML::Node(YAML::NodeType::Null);
              return emit_params(p.markers);
            }});
}

MulticopterAirframe multicopter_airframe(const MulticopterParams& p) {
  MulticopterAirframe a;
  a.rotors = p.rotors;
  a.arm_length_m = p.arm_length_m;
  a.layout = p.frame_layout == "plus" ? MulticopterLayout::kPlus : MulticopterLayout::kX;
  a.motor_constant = p.motor_constant;
  a.moment_constant_m = p.moment_constant;
  a.max_rotor_speed_radps = p.max_rotor_speed_radps;
  return a;
}

namespace {

// The rotor discs as wake sources (engine/rotor_wake.h): hubs and thrust axis from the body pose,
// v_i from each rotor's thrust k_F w^2 in the air's density at the hub, the crossflow from the
// ambient air and the hub's velocity (v_W of the centre of mass, w_W the body rate, both in W).
std::vector<RotorWakeDisc> wake_discs(const AirMass& air, const MulticopterParams& p,
                                      const std::vector<RotorGeometry>& rotors,
                                      const btTransform& X_WB, const Eigen::Vector3d& v_W,
                                      const Eigen::Vector3d& w_W,
                                      const std::vector<double>& speed) {
  const Eigen::Matrix3d R = to_eigen(X_WB.getRotation()).toRotationMatrix();
  const Eigen::Vector3d p_W = to_eigen(X_WB.getOrigin());
  const double area = std::numbers::pi * p.rotor_radius_m * p.rotor_radius_m;
  std::vector<RotorWakeDisc> discs(rotors.size());
  for (std::size_t i = 0; i < rotors.size(); ++i) {
    RotorWakeDisc& d = discs[i];
    d.p_W_m = p_W + R * rotors[i].p_BR_m;
    d.axis_W = R.col(2);
    d.radius_m = p.rotor_radius_m;
    const double thrust = p.motor_constant * speed[i] * speed[i];
    d.induced_velocity_mps =
        hover_induced_velocity_mps(thrust, air.properties(d.p_W_m).density_kgpm3, area);
    d.crossflow_W_mps =
        air.ambient_velocity_W_mps(d.p_W_m) - (v_W + w_W.cross(R * rotors[i].p_BR_m));
  }
  return discs;
}

// The motors and the forces they put on the body, every substep.
class MulticopterDynamics {
 public:
  MulticopterDynamics(const MulticopterParams& p, std::shared_ptr<MulticopterPort> port,
                      std::shared_ptr<AirMass> air, std::string name)
      : p_(p),
        port_(std::move(port)),
        air_(std::move(air)),
        name_(std::move(name)),
        rotors_(multicopter_rotors(port_->airframe)) {}

  void operator()(World& world, double t_s, double h_s) {
    const std::vector<double>& command = port_->command.rotor_speed_radps;
    std::vector<double>& speed = port_->feedback.rotor_speed_radps;
    if (command.size() != rotors_.size()) {
      throw RunFailure("multicopter " + name_ + ": the rotor command has " +
                       std::to_string(command.size()) + " entries, the airframe " +
                       std::to_string(rotors_.size()) + " rotors");
    }
    btRigidBody* body = world.bullet_body(port_->body);
    const btTransform& X = body->getCenterOfMassTransform();
    const Eigen::Matrix3d R = to_eigen(X.getRotation()).toRotationMatrix();
    const Eigen::Vector3d p_W = to_eigen(X.getOrigin());
    const Eigen::Vector3d v_W = to_eigen(body->getLinearVelocity());
    const Eigen::Vector3d w_W = to_eigen(body->getAngularVelocity());
    const Eigen::Vector3d z_W = R.col(2);

    // Rotor loads from the speeds at the substep start; the lag then advances them to its end.
    const std::size_t own = port_->wake_source;
    Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      const double w = speed[i];
      const double thrust = p_.motor_constant * w * w;
      const Eigen::Vector3d r_W = R * rotors_[i].p_BR_m;  // hub relative to the centre of mass
      const Eigen::Vector3d p_hub = p_W + r_W;
      const Eigen::Vector3d v_rel = v_W + w_W.cross(r_W) - air_->velocity_W_mps(p_hub, own);
      const Eigen::Vector3d v_perp = v_rel - v_rel.dot(z_W) * z_W;  // in the rotor plane
      const Eigen::Vector3d force = thrust * z_W - p_.rotor_drag_coefficient * w * v_perp;
      body->applyForce(to_bt(force), to_bt(r_W));
      torque_W += -rotors_[i].spin * p_.moment_constant * thrust * z_W;
    }
    body->applyTorque(to_bt(torque_W));
    const Eigen::Vector3d v_air_B = R.transpose() * (v_W - air_->velocity_W_mps(p_W, own));
    // The downwash of this substep's thrust, seen by the other bodies from the next substep on.
    if (own != RotorWake::kNoSource)
      air_->rotor_wake().set_source(own, wake_discs(*air_, p_, rotors_, X, v_W, w_W, speed));
    body->applyCentralForce(to_bt(R * (-p_.body_drag_nspm.cwiseProduct(v_air_B))));

    // Motor lag over this substep, discretised exactly: w += (w_c - w)(1 - exp(-h / tau)).
    const double blend = 1.0 - std::exp(-h_s / p_.motor_time_constant_s);
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      if (!std::isfinite(command[i]))
        throw RunFailure("multicopter " + name_ + ": rotor " + std::to_string(i) +
                         " command is not finite");
      const double target = std::clamp(command[i], 0.0, p_.max_rotor_speed_radps);
      speed[i] += (target - speed[i]) * blend;
    }
    port_->feedback.stamp_s = t_s + h_s;
  }

 private:
  MulticopterParams p_;
  std::shared_ptr<MulticopterPort> port_;
  std::shared_ptr<AirMass> air_;
  std::string name_;
  std::vector<RotorGeometry> rotors_;
};

// The visible airframe and a matching compound collision shape: a centre body, one arm per rotor
// and the rotor discs (thin cylinders about z_B).
void add_airframe(const MulticopterParams& p, const std::vector<RotorGeometry>& rotors,
                  World& world, btCompoundShape& shape, TriangleMesh& body_mesh,
                  TriangleMesh& rotor_mesh) {
  const double L = p.arm_length_m;
  const Eigen::Vector3d centre(0.5 * L, 0.5 * L, 0.25 * L);
  append_mesh(body_mesh, make_box_mesh(centre), Eigen::Isometry3d::Identity());
  shape.addChildShape(btTransform::getIdentity(),
                      world.own_shape(std::make_unique<btBoxShape>(to_bt(0.5 * centre))));
  const double arm_radius = 0.04 * L, disc_thickness = 0.01;
  for (const RotorGeometry& r : rotors) {
    Eigen::Isometry3d arm = Eigen::Isometry3d::Identity();
    arm.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), r.p_BR_m.normalized())
            .toRotationMatrix();
    arm.translation() = 0.5 * r.p_BR_m;
    append_mesh(body_mesh, make_cylinder_mesh(arm_radius, L, 12), arm);
    const Eigen::Isometry3d disc(
        Eigen::Translation3d(r.p_BR_m + Eigen::Vector3d(0, 0, arm_radius + disc_thickness)));
    append_mesh(rotor_mesh, make_cylinder_mesh(p.rotor_radius_m, disc_thickness, 24), disc);
    shape.addChildShape(to_bt(disc),
                        world.own_shape(std::make_unique<btCylinderShapeZ>(
                            btVector3(p.rotor_radius_m, p.rotor_radius_m, 0.5 * disc_thickness))));
  }
}

constexpr const char* kBody = "body";
constexpr const char* kRotors = "rotors";
constexpr const char* kMarkers = "markers";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const MulticopterParams& p) {
  std::vector<std::string> out = {kBody, kRotors};
  if (p.markers.enabled) out.push_back(kMarkers);
  return out;
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const MulticopterParams& p = entity.params.get<MulticopterParams>();
  auto port = std::make_shared<MulticopterPort>();
  port->airframe = multicopter_airframe(p);
  port->mass_kg = p.mass_kg;
  port->inertia_kgm2 = p.inertia_kgm2;
  port->hover_rotor_speed_radps =
      std::sqrt(p.mass_kg * scenario.physics.gravity_mps2.norm() / (p.rotors * p.motor_constant));
  const std::vector<RotorGeometry> rotors = multicopter_rotors(port->airframe);

  auto compound = std::make_unique<btCompoundShape>();
  auto mesh = std::make_shared<TriangleMesh>();
  auto rotor_mesh = std::make_shared<TriangleMesh>();
  add_airframe(p, rotors, world, *compound, *mesh, *rotor_mesh);
  BodySpec body;
  body.name = entity.name + "/" + kBody;
  body.shape = world.own_shape(std::move(compound));
  body.kind = BodyKind::kDynamic;
  body.mass_kg = p.mass_kg;
  body.inertia_kgm2 = p.inertia_kgm2;
  body.X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  body.v_W_mps = entity.linear_velocity_mps;
  body.w_W_radps = entity.angular_velocity_radps;
  body.material = scenario.materials.at(p.body_material);
  body.material_name = p.body_material;
  body.visual_mesh = mesh;
  port->body = world.add_body(std::move(body));
  btRigidBody* rigid = world.bullet_body(port->body);
  rigid->setActivationState(DISABLE_DEACTIVATION);
  // Euler's w x I w of Eq. 3 (Bullet's default; set here so that it cannot silently go away).
  rigid->setFlags(rigid->getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  // The rotor discs in their own material ride on the body (they collide as part of its shape).
  BodySpec discs;
  discs.name = entity.name + "/" + kRotors;
  discs.shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(0.01)));
  discs.kind = BodyKind::kAttached;
  discs.attached_to = port->body;
  discs.material = scenario.materials.at(p.rotor_material);
  discs.material_name = p.rotor_material;
  discs.visual_mesh = rotor_mesh;
  world.add_body(std::move(discs));

  if (p.markers.enabled) {
    // Red spheres riding on the body, drawn in their material; they never collide.
    auto marker_mesh = std::make_shared<TriangleMesh>();
    for (const Eigen::Vector3d& c : p.markers.layout_m)
      append_mesh(*marker_mesh, make_sphere_mesh(p.markers.radius_m, 24),
                  Eigen::Isometry3d(Eigen::Translation3d(c)));
    BodySpec markers;
    markers.name = entity.name + "/" + kMarkers;
    markers.shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(0.01)));
    markers.kind = BodyKind::kAttached;
    markers.attached_to = port->body;
    markers.material = scenario.materials.at(p.markers.material);
    markers.material_name = p.markers.material;
    markers.visual_mesh = marker_mesh;
    world.add_body(std::move(markers));
    port->marker_layout_B_m = p.markers.layout_m;
    port->marker_radius_m = p.markers.radius_m;
  }

  const double start = p.start_at_hover ? port->hover_rotor_speed_radps : 0.0;
  port->command.rotor_speed_radps.assign(rotors.size(), start);
  port->feedback.rotor_speed_radps.assign(rotors.size(), start);
  const std::shared_ptr<AirMass> air = world.port<AirMass>("air");
  port->wake_source = RotorWake::kNoSource;
  if (p.downwash) {
    // Registered with the start state, so that the wake blows from the first substep on.
    port->wake_source = air->rotor_wake().add_source();
    air->rotor_wake().set_source(
        port->wake_source,
        wake_discs(*air, p, rotors, rigid->getCenterOfMassTransform(),
                   to_eigen(rigid->getLinearVelocity()), to_eigen(rigid->getAngularVelocity()),
                   port->feedback.rotor_speed_radps));
  }
  world.add_substep_callback(MulticopterDynamics(p, port, air, entity.name));
  world.set_port(entity.name, port);
}

}  // namespace

ModelType multicopter_model_type() {
  ModelType type;
  type.name = "multicopter";
  type.description =
      "seed 004 multicopter (4/6/8 rotors, x or plus): rigid body flown by rotor speed commands";
  declare_params<MulticopterParams>(type, multicopter_preset("hexacopter"));
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<MulticopterParams>()); };
  return type;
}

}  // namespace vtr
