#include "models/robot_arm.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/mesh_primitives.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/world.h"

namespace vtr {

const std::array<const char*, 7> kRobotArmLinkNames = {
    "base", "shoulder", "upper_arm", "forearm", "wrist_1", "wrist_2", "wrist_3"};

namespace {

// Six joint values (deg or deg/s) as a YAML flow list.
YAML::Node joints_yaml_deg(const Ur10Joints& deg) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (int i = 0; i < 6; ++i) out.push_back(deg(i));
  out.SetStyle(YAML::EmitterStyle::Flow);
  return out;
}

// Six joint angles in degrees within +-360.
Ur10Joints read_joint_angles_deg(const ConfigNode& node) {
  const std::vector<double> deg = node.as_number_list();
  if (deg.size() != 6) node.fail("expected six joint angles [q1, ..., q6] in degrees");
  Ur10Joints q;
  for (int i = 0; i < 6; ++i) {
    const double d = deg[static_cast<std::size_t>(i)];
    if (std::abs(d) > 360.0)
      node.fail("joint " + std::to_string(i + 1) + " = " + format_number(d) +
                " deg is outside the joint limits [-360, 360]");
    q(i) = d;
  }
  return q;
}

}  // namespace

void visit_params(ParamVisitor& v, RobotArmParams& p) {
  v.custom("initial_joints_deg",
           {"[q1, ..., q6]", "deg", "joint angles at t = 0, base first, each within +-360",
            [&](const ConfigNode& node) { p.initial_joints_deg = read_joint_angles_deg(node); },
            [&] { return joints_yaml_deg(p.initial_joints_deg); }});
  v.custom(
      "max_joint_speed_degps",
      {"[w1, ..., w6]", "deg/s", "joint-speed limits, base first (UR10: 120 120 180 180 180 180)",
       [&](const ConfigNode& node) {
         const std::vector<double> w = node.as_number_list();
         if (w.size() != 6) node.fail("expected six joint-speed limits in deg/s");
         for (int i = 0; i < 6; ++i) {
           const double x = w[static_cast<std::size_t>(i)];
           if (!(x > 0.0)) node.fail("every joint-speed limit must be > 0 deg/s");
           p.max_joint_speed_degps(i) = x;
         }
       },
       [&] { return joints_yaml_deg(p.max_joint_speed_degps); }});
  v.vector3("camera_xyz_m", p.camera_xyz_m, "m", "camera part origin in the tool flange frame");
  v.vector3("camera_rpy_deg", p.camera_rpy_deg, "deg",
            "camera part roll, pitch, yaw in the flange (x: the view direction)");
  v.vector3("nozzle_xyz_m", p.nozzle_xyz_m, "m", "nozzle tip (centre of its face) in the flange");
  v.vector3("nozzle_rpy_deg", p.nozzle_rpy_deg, "deg",
            "nozzle tip frame roll, pitch, yaw in the flange (its z is the insertion direction)");
  v.number("nozzle_diameter_m", p.nozzle_diameter_m, "m", "nozzle outer diameter (2.5 in class)")
      .above(0)
      .at_most(1);
  v.number("nozzle_length_m", p.nozzle_length_m, "m", "nozzle length behind its tip")
      .above(0)
      .at_most(5);
  v.custom("joint_script",
           {"[{t_s, joints_deg}, ...]", "s, deg",
            "scripted joint targets, linear between waypoints; replaces the port's command",
            [&](const ConfigNode& node) {
              p.joint_script.clear();
              for (const ConfigNode& item : node.items()) {
                item.expect_map();
                RobotArmWaypoint w;
                w.t_s = item.child("t_s").as_number();
                if (w.t_s < 0.0) item.child("t_s").fail("expected a time >= 0 s");
                if (!p.joint_script.empty() && !(w.t_s > p.joint_script.back().t_s))
                  item.child("t_s").fail("waypoint times must increase");
                w.joints_deg = read_joint_angles_deg(item.child("joints_deg"));
                item.reject_unknown_keys();
                p.joint_script.push_back(w);
              }
            },
            [&] {
              YAML::Node out(YAML::NodeType::Sequence);
              for (const RobotArmWaypoint& w : p.joint_script) {
                YAML::Node item(YAML::NodeType::Map);
                item["t_s"] = w.t_s;
                item["joints_deg"] = joints_yaml_deg(w.joints_deg);
                out.push_back(item);
              }
              return out;
            }});
  v.material("body_material", p.body_material, "material of the links and the camera housing");
  v.material("nozzle_material", p.nozzle_material, "material of the nozzle");
}

Eigen::Isometry3d robot_arm_X_F_camera(const RobotArmParams& p) {
  return pose_from_xyz_rpy_deg(p.camera_xyz_m, p.camera_rpy_deg);
}

Eigen::Isometry3d robot_arm_X_F_nozzle(const RobotArmParams& p) {
  return pose_from_xyz_rpy_deg(p.nozzle_xyz_m, p.nozzle_rpy_deg);
}

Ur10Joints robot_arm_script_target(const std::vector<RobotArmWaypoint>& script, double t_s) {
  constexpr double kRadPerDeg = kPi / 180.0;
  if (t_s <= script.front().t_s) return script.front().joints_deg * kRadPerDeg;
  if (t_s >= script.back().t_s) return script.back().joints_deg * kRadPerDeg;
  // The first waypoint at or after t_s (binary search: a long script costs log n per substep).
  const auto after =
      std::lower_bound(script.begin() + 1, script.end(), t_s,
                       [](const RobotArmWaypoint& w, double t) { return w.t_s < t; });
  const RobotArmWaypoint& a = *(after - 1);
  const RobotArmWaypoint& b = *after;
  const double s = (t_s - a.t_s) / (b.t_s - a.t_s);
  return (a.joints_deg + s * (b.joints_deg - a.joints_deg)) * kRadPerDeg;
}

Ur10Joints robot_arm_integrate(Ur10Joints& q_rad, const Ur10Joints& command_radps,
                               const Ur10Joints& max_speed_radps, double h_s,
                               std::array<bool, 6>* at_limit) {
  Ur10Joints applied;
  for (int i = 0; i < 6; ++i) {
    const double rate = std::clamp(command_radps(i), -max_speed_radps(i), max_speed_radps(i));
    const double q_new =
        std::clamp(q_rad(i) + rate * h_s, -ur10::kJointLimit_rad, ur10::kJointLimit_rad);
    const bool stopped = q_new != q_rad(i) + rate * h_s;
    applied(i) = stopped ? (q_new - q_rad(i)) / h_s : rate;
    q_rad(i) = q_new;
    if (at_limit != nullptr)
      (*at_limit)[static_cast<std::size_t>(i)] = std::abs(q_new) == ur10::kJointLimit_rad;
  }
  return applied;
}

namespace {

constexpr int kSegments = 24;

// UR10-like radii and housing lengths, metres (approximations of the published drawings).
constexpr double kBaseRadius = 0.075;                      // pedestal and shoulder housing
constexpr double kShoulderLength = 0.18;                   // shoulder housing along joint 2
constexpr double kUpperArmRadius = 0.054;                  // upper-arm tube
constexpr double kElbowRadius = 0.06;                      // elbow housing
constexpr double kElbowLength = 0.15;                      // along joint 3
constexpr double kForearmRadius = 0.043;                   // forearm tube
constexpr double kWristRadius = 0.045;                     // wrist housings and offsets
constexpr double kWristLength = 0.12;                      // wrist housings along their joints
constexpr double kFlangeRadius = 0.0315;                   // tool flange (63 mm)
constexpr double kFlangeThickness = 0.01;                  // behind the flange face
constexpr double kBracketRadius = 0.008;                   // camera bracket from the flange
const Eigen::Vector3d kCameraHousing(0.025, 0.09, 0.025);  // D435: 25 x 90 x 25 mm

// A cylinder of radius r between two points of a link frame, appended to `mesh`.
void add_segment(TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  if (length < 1e-9) return;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  X.translation() = 0.5 * (a + b);
  append_mesh(mesh, make_cylinder_mesh(r, length, kSegments), X);
}

// A housing (cylinder along the link frame's z) of radius r and length l centred at z = z0.
void add_housing(TriangleMesh& mesh, double z0, double r, double l) {
  add_segment(mesh, Eigen::Vector3d(0, 0, z0 - 0.5 * l), Eigen::Vector3d(0, 0, z0 + 0.5 * l), r);
}

// Visual mesh of link `i` (0..6) in DH frame i. Link i carries the a_i segment from
// (-a_i, 0, 0) (where the previous joint's offset along its axis ends) to its origin, the d_{i+1}
// offset along z_i from its origin to (0, 0, d_{i+1}), and the housing of joint i+1 there.
TriangleMesh link_mesh(int i, const RobotArmParams& p) {
  TriangleMesh m;
  const auto a = [](int j) { return ur10::kA_m[static_cast<std::size_t>(j - 1)]; };
  const auto d = [](int j) { return ur10::kD_m[static_cast<std::size_t>(j - 1)]; };
  switch (i) {
    case 0:  // pedestal up to the shoulder height d1 (joint 1 turns about its axis)
      add_segment(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, d(1) - 0.5 * kShoulderLength),
                  kBaseRadius);
      break;
    case 1:  // shoulder housing on joint 2's axis
      add_housing(m, 0.0, kBaseRadius, kShoulderLength);
      break;
    case 2:  // upper arm, elbow housing
      add_segment(m, Eigen::Vector3d(-a(2), 0, 0), Eigen::Vector3d::Zero(), kUpperArmRadius);
      add_housing(m, 0.0, kElbowRadius, kElbowLength);
      break;
    case 3:  // forearm, the d4 offset along joint 4, wrist 1 housing
      add_segment(m, Eigen::Vector3d(-a(3), 0, 0), Eigen::Vector3d::Zero(), kForearmRadius);
      add_segment(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, d(4)), kWristRadius);
      add_housing(m, d(4), kWristRadius, kWristLength);
      break;
    case 4:  // d5 offset along joint 5, wrist 2 housing
      add_segment(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, d(5)), kWristRadius);
      add_housing(m, d(5), kWristRadius, kWristLength);
      break;
    case 5:  // d6 offset along joint 6, wrist 3 housing ending at the flange face
      add_segment(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, d(6) - kFlangeThickness),
                  kWristRadius);
      break;
    default: {  // 6: the tool flange disc behind the flange face z_F = 0, the camera bracket
      add_housing(m, -0.5 * kFlangeThickness, kFlangeRadius, kFlangeThickness);
      const Eigen::Isometry3d X_FC = robot_arm_X_F_camera(p);
      add_segment(m, Eigen::Vector3d(0, 0, -0.5 * kFlangeThickness),
                  X_FC * Eigen::Vector3d(-0.5 * kCameraHousing.x(), 0, 0), kBracketRadius);
      break;
    }
  }
  return m;
}

// Pose and twist of a point frame fixed in DH frame `link` (pose X_LP there) in the world.
KinematicState part_state(const Eigen::Isometry3d& X_WB, const Ur10Joints& q,
                          const Ur10Joints& q_dot, int link, const Eigen::Isometry3d& X_LP) {
  const Eigen::Isometry3d X_BL = ur10_link_frames(q)[static_cast<std::size_t>(link)];
  const Eigen::Isometry3d X_WP = X_WB * X_BL * X_LP;
  const Eigen::Matrix<double, 6, 1> twist_B =
      ur10_point_jacobian(q, link, X_LP.translation()) * q_dot;
  KinematicState s;
  s.p_W_m = X_WP.translation();
  s.q_WB = Eigen::Quaterniond(X_WP.linear()).normalized();
  s.v_W_mps = X_WB.linear() * twist_B.head<3>();
  s.w_W_radps = X_WB.linear() * twist_B.tail<3>();
  return s;
}

class RobotArmDrive {
 public:
  RobotArmDrive(const RobotArmParams& p, const Eigen::Isometry3d& X_WB,
                std::array<std::size_t, 6> links, std::size_t camera, std::size_t nozzle,
                std::shared_ptr<RobotArmPort> port)
      : p_(p),
        max_speed_radps_(p.max_joint_speed_degps * (kPi / 180.0)),
        X_WB_(X_WB),
        links_(links),
        camera_(camera),
        nozzle_(nozzle),
        port_(port) {}

  // Places the moving parts at the port's joint angles with the given rates.
  void place(World& world, const Ur10Joints& q_dot) const {
    const Ur10Joints& q = port_->q_rad;
    for (int i = 1; i <= 6; ++i)
      world.set_kinematic_state(links_[static_cast<std::size_t>(i - 1)],
                                part_state(X_WB_, q, q_dot, i, Eigen::Isometry3d::Identity()));
    world.set_kinematic_state(camera_, part_state(X_WB_, q, q_dot, 6, port_->X_FC));
    world.set_kinematic_state(nozzle_, part_state(X_WB_, q, q_dot, 6, port_->X_FN));
  }

  void substep(World& world, double t_s, double h_s) {
    Ur10Joints command = port_->command_radps;
    if (!p_.joint_script.empty()) {
      command = (robot_arm_script_target(p_.joint_script, t_s + h_s) - port_->q_rad) / h_s;
    } else {
      for (int i = 0; i < 6; ++i) {
        if (std::abs(command(i)) > max_speed_radps_(i) || !std::isfinite(command(i))) {
          world.warnings().warn(warning_kind::kValueClamped,
                                "robot arm joint " + std::to_string(i + 1) + " rate command " +
                                    format_number(command(i)) + " rad/s is beyond +-" +
                                    format_number(max_speed_radps_(i)) + "; clamped");
          if (!std::isfinite(command(i))) command(i) = 0.0;
        }
      }
    }
    port_->q_dot_radps =
        robot_arm_integrate(port_->q_rad, command, max_speed_radps_, h_s, &port_->at_limit);
    port_->stamp_s = t_s + h_s;
    place(world, port_->q_dot_radps);
  }

 private:
  RobotArmParams p_;
  Ur10Joints max_speed_radps_;
  Eigen::Isometry3d X_WB_;
  std::array<std::size_t, 6> links_;
  std::size_t camera_, nozzle_;
  std::shared_ptr<RobotArmPort> port_;
};

std::size_t add_part(World& world, const std::string& name, TriangleMesh mesh, BodyKind kind,
                     const Eigen::Isometry3d& X_WB, const Scenario& scenario,
                     const std::string& material) {
  // A box around the mesh stands in for the collision shape (the parts collide with nothing).
  ShapeSpec box;
  box.kind = ShapeSpec::Kind::kBox;
  const Eigen::Vector3f lo = mesh.bounds_min(), hi = mesh.bounds_max();
  box.size_m = (hi - lo).cast<double>().cwiseMax(1e-3);
  auto compound = std::make_unique<btCompoundShape>();
  Eigen::Isometry3d X_box = Eigen::Isometry3d::Identity();
  X_box.translation() = 0.5 * (lo + hi).cast<double>();
  compound->addChildShape(to_bt(X_box), make_collision_shape(box, false, world).shape);
  BodySpec body;
  body.name = name;
  body.shape = world.own_shape(std::move(compound));
  body.kind = kind;
  body.X_WB = X_WB;
  body.material = scenario.materials.at(material);
  body.material_name = material;
  body.visual_mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  body.contact_response = false;
  body.collides = false;
  return world.add_body(std::move(body));
}

constexpr const char* kCamera = "camera";
constexpr const char* kNozzle = "nozzle";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const RobotArmParams&) {
  std::vector<std::string> out(kRobotArmLinkNames.begin(), kRobotArmLinkNames.end());
  out.push_back(kCamera);
  out.push_back(kNozzle);
  return out;
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const RobotArmParams& p = entity.params.get<RobotArmParams>();
  const Eigen::Isometry3d X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  auto port = std::make_shared<RobotArmPort>();
  port->q_rad = p.joint_script.empty() ? p.initial_joints_deg * (kPi / 180.0)
                                       : robot_arm_script_target(p.joint_script, 0.0);
  port->X_WB = X_WB;
  port->X_FC = robot_arm_X_F_camera(p);
  port->X_FN = robot_arm_X_F_nozzle(p);
  for (int i = 0; i < 6; ++i)
    port->at_limit[static_cast<std::size_t>(i)] = std::abs(port->q_rad(i)) == ur10::kJointLimit_rad;

  const std::array<Eigen::Isometry3d, 7> X_BL = ur10_link_frames(port->q_rad);
  add_part(world, entity.name + "/" + kRobotArmLinkNames[0], link_mesh(0, p), BodyKind::kStatic,
           X_WB, scenario, p.body_material);
  std::array<std::size_t, 6> links{};
  for (int i = 1; i <= 6; ++i)
    links[static_cast<std::size_t>(i - 1)] = add_part(
        world, entity.name + "/" + kRobotArmLinkNames[static_cast<std::size_t>(i)], link_mesh(i, p),
        BodyKind::kKinematic, X_WB * X_BL[static_cast<std::size_t>(i)], scenario, p.body_material);

  TriangleMesh camera_mesh;
  Eigen::Isometry3d X_housing = Eigen::Isometry3d::Identity();
  X_housing.translation() = Eigen::Vector3d(-0.5 * kCameraHousing.x(), 0, 0);
  append_mesh(camera_mesh, make_box_mesh(kCameraHousing), X_housing);
  const std::size_t camera =
      add_part(world, entity.name + "/" + kCamera, std::move(camera_mesh), BodyKind::kKinematic,
               X_WB * X_BL[6] * port->X_FC, scenario, p.body_material);
  TriangleMesh nozzle_mesh;
  add_housing(nozzle_mesh, -0.5 * p.nozzle_length_m, 0.5 * p.nozzle_diameter_m, p.nozzle_length_m);
  const std::size_t nozzle =
      add_part(world, entity.name + "/" + kNozzle, std::move(nozzle_mesh), BodyKind::kKinematic,
               X_WB * X_BL[6] * port->X_FN, scenario, p.nozzle_material);

  world.set_port(entity.name, port);
  auto drive = std::make_shared<RobotArmDrive>(p, X_WB, links, camera, nozzle, port);
  drive->place(world, Ur10Joints::Zero());
  world.add_substep_callback(
      [drive](World& w, double t_s, double h_s) { drive->substep(w, t_s, h_s); });
}

}  // namespace

ModelType robot_arm_model_type() {
  ModelType type;
  type.name = "robot_arm";
  type.description =
      "kinematic UR10-class 6-DOF arm (standard DH) with a camera and a refuelling nozzle on its "
      "flange, driven by joint-rate commands";
  declare_params<RobotArmParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<RobotArmParams>()); };
  return type;
}

}  // namespace vtr
