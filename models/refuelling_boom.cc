#include "models/refuelling_boom.h"

#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "engine/bullet_convert.h"
#include "engine/input_error.h"
#include "engine/mesh_primitives.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "interfaces/units.h"

namespace vtr {
namespace {

constexpr int kTubeSegments = 12;
constexpr int kJointSolverIterations = 200;

Eigen::Isometry3d rotation_z(double angle_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

Eigen::Isometry3d rotation_y(double angle_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X;
}

Eigen::Isometry3d along_x(double x_m) {
  return Eigen::Isometry3d(Eigen::Translation3d(x_m, 0.0, 0.0));
}

// A closed tube of the given diameter and length along x, centred at x = centre_m.
TriangleMesh tube_mesh(double diameter_m, double length_m, double centre_m) {
  TriangleMesh mesh;
  append_mesh(mesh, make_cylinder_mesh(0.5 * diameter_m, length_m, kTubeSegments),
              along_x(centre_m) * rotation_y(0.5 * kPi));
  return mesh;
}

// A bracket cube centred at x = centre_m.
TriangleMesh bracket_mesh(double centre_m) {
  TriangleMesh mesh;
  append_mesh(mesh, make_box_mesh(Eigen::Vector3d::Constant(kBoomBracketSize_m)),
              along_x(centre_m));
  return mesh;
}

// Velocity of a point riding rigidly on the parent, world frame.
Eigen::Vector3d carried_velocity(const BodyState& parent, const Eigen::Vector3d& p_W) {
  return parent.v_WB_mps + parent.w_WB_radps.cross(p_W - parent.p_WB_m);
}

}  // namespace

double servo_rate_command(double error, double gain_1ps, double max_rate, double h_s,
                          double max_decel) {
  const double gain = std::min(gain_1ps, 1.0 / h_s);
  const double rate =
      std::min({gain * std::abs(error), max_rate, std::sqrt(2.0 * max_decel * std::abs(error))});
  return std::copysign(rate, error);
}

RefuellingBoom::RefuellingBoom(const World& world, const RefuellingBoomParams& params,
                               const Bodies& bodies, btHingeConstraint* yaw,
                               btHingeConstraint* pitch, btSliderConstraint* extension)
    : world_(&world),
      p_(params),
      g_(refuelling_boom_geometry(params)),
      bodies_(bodies),
      X_PK_(pose_from_xyz_rpy_deg(params.mount_xyz_m, params.mount_rpy_deg)),
      yaw_(yaw),
      pitch_(pitch),
      extension_(extension) {
  command_.yaw_rad = deg_to_rad(params.initial_yaw_deg);
  command_.pitch_rad = deg_to_rad(params.initial_pitch_deg);
  command_.extension_m = params.initial_extension_m;
}

Eigen::Isometry3d RefuellingBoom::X_WK() const {
  return world_->state(bodies_.parent).pose() * X_PK_;
}

BoomFeedback RefuellingBoom::feedback() const {
  const Eigen::Matrix3d R_WK = X_WK().linear();
  const Eigen::Matrix3d R_WY = world_->state(bodies_.yaw_link).pose().linear();
  const Eigen::Isometry3d X_WL = world_->state(bodies_.pitch_link).pose();
  const Eigen::Matrix3d R_KY = R_WK.transpose() * R_WY;
  const Eigen::Matrix3d R_YL = R_WY.transpose() * X_WL.linear();
  BoomFeedback fb;
  fb.yaw_rad = std::atan2(R_KY(1, 0), R_KY(0, 0));
  // R_y(pitch) takes x to (cos, 0, -sin): positive pitch lowers the tip.
  fb.pitch_rad = std::atan2(R_YL(0, 2), R_YL(0, 0));
  const Eigen::Vector3d pivot_W = X_WL * Eigen::Vector3d(-g_.pitch_body_com_m, 0, 0);
  fb.extension_m = (p_W_tip_m() - pivot_W).dot(X_WL.linear().col(0));
  return fb;
}

Eigen::Vector3d RefuellingBoom::p_W_tip_m() const {
  return world_->state(bodies_.inner_stage).pose() *
         Eigen::Vector3d(g_.inner_body_com_to_tip_m, 0, 0);
}

void RefuellingBoom::substep(World& world, double h_s) {
  const BoomFeedback fb = feedback();
  const BoomTravel travel = boom_travel(p_);
  const auto clamped = [&](const char* field, double value, double lo, double hi) {
    const double inside = std::clamp(value, lo, hi);
    if (inside != value) {
      world.warnings().warn(warning_kind::kValueClamped,
                            "refuelling boom command " + std::string(field) + " = " +
                                format_number(value) + " is outside [" + format_number(lo) + ", " +
                                format_number(hi) + "]; clamped to " + format_number(inside));
    }
    return inside;
  };
  const double yaw = clamped("yaw_rad", command_.yaw_rad, -travel.max_yaw_rad, travel.max_yaw_rad);
  const double pitch =
      clamped("pitch_rad", command_.pitch_rad, -travel.max_pitch_rad, travel.max_pitch_rad);
  const double extension =
      clamped("extension_m", command_.extension_m, travel.min_extension_m, travel.max_extension_m);

  // Bullet's hinge motor drives body A's rate relative to body B about the axis; the boom parts
  // are the B bodies, so the servo rate enters with the opposite sign. Bullet solves a joint's
  // motor and its stop in one row, and on the stop that row drops the motor's impulse bound (the
  // servo would kick off the stop with unlimited torque). So a joint on its stop has no Bullet
  // motor for the substep: the servo pushes with an explicit torque, its limit times the share of
  // full speed that the position loop asks for (gain * error / rate, at most 1), and the stop
  // alone holds the boom.
  const Eigen::Matrix3d R_WK = X_WK().linear();
  const Eigen::Matrix3d R_WY = world.state(bodies_.yaw_link).pose().linear();
  const Eigen::Vector3d boom_W = world.state(bodies_.pitch_link).pose().linear().col(0);
  const double servo_rate = deg_to_rad(p_.servo_rate_degps);
  // The servos brake at half their torque over the load's inertia (the rest is margin for
  // gravity), so that a large step stops on the target instead of slamming into a stop. About
  // the pitch axis the load is the boom at its extension; about z_K, the boom seen at its pitch.
  const double x_inner = fb.extension_m - g_.inner_body_com_to_tip_m;
  const double pitch_inertia = g_.pitch_body_inertia_kgm2.y() +
                               g_.pitch_body_mass_kg * g_.pitch_body_com_m * g_.pitch_body_com_m +
                               g_.inner_body_inertia_kgm2.y() +
                               g_.inner_body_mass_kg * x_inner * x_inner;
  const double s = std::sin(fb.pitch_rad), c = std::cos(fb.pitch_rad);
  const double yaw_inertia =
      g_.yaw_link_inertia_kgm2.z() + pitch_inertia * c * c +
      (g_.pitch_body_inertia_kgm2.x() + g_.inner_body_inertia_kgm2.x()) * s * s;
  const auto drive = [&](btHingeConstraint* joint, std::size_t parent, std::size_t child,
                         const Eigen::Vector3d& axis_W, double angle, double target, double limit,
                         double inertia) {
    const double rate = servo_rate_command(target - angle, p_.servo_gain_1ps, servo_rate, h_s,
                                           0.5 * p_.servo_torque_nm / inertia);
    const bool on_stop = std::abs(angle) >= limit;
    joint->enableAngularMotor(!on_stop, static_cast<btScalar>(-rate),
                              static_cast<btScalar>(p_.servo_torque_nm * h_s));
    if (!on_stop) return;
    const double share = std::clamp(p_.servo_gain_1ps * (target - angle) / servo_rate, -1.0, 1.0);
    const btVector3 torque = to_bt(p_.servo_torque_nm * share * axis_W);
    world.bullet_body(child)->applyTorque(torque);
    world.bullet_body(parent)->applyTorque(-torque);
  };
  drive(yaw_, bodies_.parent, bodies_.yaw_link, R_WK.col(2), fb.yaw_rad, yaw, travel.max_yaw_rad,
        yaw_inertia);
  drive(pitch_, bodies_.yaw_link, bodies_.pitch_link, R_WY.col(1), fb.pitch_rad, pitch,
        travel.max_pitch_rad, pitch_inertia);
  const double speed =
      servo_rate_command(extension - fb.extension_m, p_.servo_gain_1ps, g_.extension_speed_mps, h_s,
                         0.5 * g_.extension_force_n / g_.inner_body_mass_kg);
  const bool on_stop =
      fb.extension_m <= travel.min_extension_m || fb.extension_m >= travel.max_extension_m;
  extension_->setPoweredLinMotor(!on_stop);
  extension_->setTargetLinMotorVelocity(static_cast<btScalar>(speed));
  if (on_stop) {
    const double share = std::clamp(
        p_.servo_gain_1ps * (extension - fb.extension_m) / g_.extension_speed_mps, -1.0, 1.0);
    const btVector3 force = to_bt(g_.extension_force_n * share * boom_W);
    world.bullet_body(bodies_.inner_stage)->applyCentralForce(force);
    world.bullet_body(bodies_.pitch_link)->applyCentralForce(-force);
  }

  if (!p_.damping_modules || p_.damping_nmsprad == 0.0) return;
  // The damping modules: -c w across the yaw joint (about z_K) and the pitch joint (about y_Y).
  const auto damp = [&](std::size_t a, std::size_t b, const Eigen::Vector3d& axis_W) {
    btRigidBody* body_a = world.bullet_body(a);
    btRigidBody* body_b = world.bullet_body(b);
    const double w_rel =
        to_eigen(body_b->getAngularVelocity() - body_a->getAngularVelocity()).dot(axis_W);
    const btVector3 torque = to_bt(-p_.damping_nmsprad * w_rel * axis_W);
    body_b->applyTorque(torque);
    body_a->applyTorque(-torque);
  };
  damp(bodies_.parent, bodies_.yaw_link, R_WK.col(2));
  damp(bodies_.yaw_link, bodies_.pitch_link, R_WY.col(1));
}

namespace {

std::size_t add_part(World& world, const std::string& name, std::unique_ptr<btCollisionShape> shape,
                     double mass_kg, const Eigen::Vector3d& inertia_kgm2,
                     const Eigen::Isometry3d& X_WB, const BodyState& parent,
                     const Scenario& scenario, const RefuellingBoomParams& p, TriangleMesh visual) {
  BodySpec body;
  body.name = name;
  body.shape = world.own_shape(std::move(shape));
  body.kind = BodyKind::kDynamic;
  body.mass_kg = mass_kg;
  body.inertia_kgm2 = inertia_kgm2;
  body.X_WB = X_WB;
  body.v_W_mps = carried_velocity(parent, X_WB.translation());
  body.w_W_radps = parent.w_WB_radps;
  body.material = scenario.materials.at(p.material);
  body.material_name = p.material;
  body.visual_mesh = std::make_shared<const TriangleMesh>(std::move(visual));
  body.collides = false;
  const std::size_t index = world.add_body(std::move(body));
  world.bullet_body(index)->setActivationState(DISABLE_DEACTIVATION);
  return index;
}

constexpr const char* kYawLink = "yaw_link";
constexpr const char* kPitchLink = "pitch_link";
constexpr const char* kInnerStage = "inner_stage";
constexpr const char* kOuterStage = "outer_stage";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const RefuellingBoomParams&) {
  return {kYawLink, kPitchLink, kInnerStage, kOuterStage};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const RefuellingBoomParams& p = entity.params.get<RefuellingBoomParams>();
  const RefuellingBoomGeometry g = refuelling_boom_geometry(p);
  const auto parent = world.find_body(p.mount_entity);
  if (!parent) {
    throw RunFailure("refuelling boom '" + entity.name + "': mount entity '" + p.mount_entity +
                     "' is not a body of the world (model parts are named ENTITY/PART)");
  }
  if (world.body_kind(*parent) == BodyKind::kAttached) {
    throw RunFailure("refuelling boom '" + entity.name + "': mount body '" + p.mount_entity +
                     "' only rides on another body for the sensors; mount on its carrier");
  }
  const BodyState parent_state = world.state(*parent);
  const Eigen::Isometry3d X_PK = pose_from_xyz_rpy_deg(p.mount_xyz_m, p.mount_rpy_deg);
  const Eigen::Isometry3d X_WY =
      parent_state.pose() * X_PK * rotation_z(deg_to_rad(p.initial_yaw_deg));
  const Eigen::Isometry3d X_WPitch = X_WY * rotation_y(deg_to_rad(p.initial_pitch_deg));

  RefuellingBoom::Bodies bodies;
  bodies.parent = *parent;
  const double half = 0.5 * kBoomBracketSize_m;
  bodies.yaw_link =
      add_part(world, entity.name + "/" + kYawLink,
               std::make_unique<btBoxShape>(btVector3(half, half, half)), p.yaw_link_mass_kg,
               g.yaw_link_inertia_kgm2, X_WY, parent_state, scenario, p, bracket_mesh(0.0));
  const double xc = g.pitch_body_com_m;
  bodies.pitch_link =
      add_part(world, entity.name + "/" + kPitchLink,
               std::make_unique<btBoxShape>(btVector3(half, half, half)), g.pitch_body_mass_kg,
               g.pitch_body_inertia_kgm2, X_WPitch * along_x(xc), parent_state, scenario, p,
               bracket_mesh(-xc));
  const double d = g.inner_body_com_to_tip_m, r_inner = 0.5 * p.inner_diameter_m;
  bodies.inner_stage = add_part(
      world, entity.name + "/" + kInnerStage,
      std::make_unique<btCylinderShapeX>(btVector3(0.5 * g.inner_length_m, r_inner, r_inner)),
      g.inner_body_mass_kg, g.inner_body_inertia_kgm2,
      X_WPitch * along_x(p.initial_extension_m - d), parent_state, scenario, p,
      tube_mesh(p.inner_diameter_m, g.inner_length_m, d - 0.5 * g.inner_length_m));

  // The outer stage is clamped in the pitch bracket: one rigid body with it, drawn on its own.
  BodySpec outer;
  outer.name = entity.name + "/" + kOuterStage;
  outer.shape = world.own_shape(std::make_unique<btSphereShape>(btScalar(0.01)));
  outer.kind = BodyKind::kAttached;
  outer.attached_to = bodies.pitch_link;
  outer.material = scenario.materials.at(p.material);
  outer.material_name = p.material;
  outer.visual_mesh = std::make_shared<const TriangleMesh>(tube_mesh(
      p.outer_diameter_m, g.outer_length_m, 0.5 * (g.outer_rear_m + g.outer_front_m) - xc));
  world.add_body(std::move(outer));

  btRigidBody* parent_body = world.bullet_body(bodies.parent);
  btRigidBody* yaw_body = world.bullet_body(bodies.yaw_link);
  btRigidBody* pitch_body = world.bullet_body(bodies.pitch_link);
  btRigidBody* inner_body = world.bullet_body(bodies.inner_stage);

  // Yaw: about z_K at the pivot (the yaw link's own frame is K yawed, its origin the pivot).
  auto yaw = std::make_unique<btHingeConstraint>(*parent_body, *yaw_body, to_bt(X_PK),
                                                 btTransform::getIdentity());
  const auto max_yaw = static_cast<btScalar>(deg_to_rad(0.5 * p.yaw_travel_deg));
  yaw->setLimit(-max_yaw, max_yaw, 0.9, 0.3, 0.0);  // relaxation 0: the stops do not bounce
  // Pitch: about the yaw link's y axis (hinge frames turn z onto y) at the pivot.
  const btQuaternion z_to_y(btVector3(1, 0, 0), static_cast<btScalar>(-0.5 * kPi));
  auto pitch = std::make_unique<btHingeConstraint>(
      *yaw_body, *pitch_body, btTransform(z_to_y),
      btTransform(z_to_y, btVector3(static_cast<btScalar>(-xc), 0, 0)));
  const auto max_pitch = static_cast<btScalar>(deg_to_rad(0.5 * p.pitch_travel_deg));
  pitch->setLimit(-max_pitch, max_pitch, 0.9, 0.3, 0.0);
  // Extension: the inner stage's tip slides along the boom from the outer stage's mouth (slider
  // position 0 = retracted) to the full stroke.
  auto extension = std::make_unique<btSliderConstraint>(
      *pitch_body, *inner_body,
      btTransform(btQuaternion::getIdentity(),
                  btVector3(static_cast<btScalar>(p.retracted_length_m - xc), 0, 0)),
      btTransform(btQuaternion::getIdentity(), btVector3(static_cast<btScalar>(d), 0, 0)), true);
  extension->setLowerLinLimit(0);
  extension->setUpperLinLimit(static_cast<btScalar>(g.stroke_m));
  extension->setLowerAngLimit(0);
  extension->setUpperAngLimit(0);
  extension->setPoweredLinMotor(true);
  extension->setMaxLinMotorForce(static_cast<btScalar>(g.extension_force_n));
  extension->setTargetLinMotorVelocity(0);

  auto boom =
      std::make_shared<RefuellingBoom>(world, p, bodies, yaw.get(), pitch.get(), extension.get());
  // The chain's inertias span four decades (a 2 m boom on a 40 mm bracket): its three joints get
  // more solver iterations than the world's default (other constraints and contacts keep theirs).
  for (btTypedConstraint* joint :
       {static_cast<btTypedConstraint*>(yaw.get()), static_cast<btTypedConstraint*>(pitch.get()),
        static_cast<btTypedConstraint*>(extension.get())})
    joint->setOverrideNumSolverIterations(kJointSolverIterations);
  world.add_constraint(std::move(yaw), true);
  world.add_constraint(std::move(pitch), true);
  world.add_constraint(std::move(extension), true);
  world.add_substep_callback([boom](World& w, double, double h_s) { boom->substep(w, h_s); });
  world.set_port(entity.name, boom);
}

}  // namespace

ModelType refuelling_boom_model_type() {
  ModelType type;
  type.name = "refuelling_boom";
  type.description =
      "seed 004 Sec. 3.1 boom: 1-2 m two-stage carbon rod, yaw/pitch/extension servo motors";
  declare_params<RefuellingBoomParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<RefuellingBoomParams>()); };
  return type;
}

}  // namespace vtr
