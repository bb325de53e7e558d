#include "models/checkerboard.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "models/scripted_part.h"

namespace vtr {

void visit_params(ParamVisitor& v, CheckerboardParams& p) {
  v.custom("squares",
           {"[cols, rows]", "squares",
            "squares across (-y) and down (-z), 3..100 each; (cols-1) x (rows-1) inner corners",
            [&](const ConfigNode& node) {
              const std::vector<double> cr = node.as_number_list();
              if (cr.size() != 2 || cr[0] != std::floor(cr[0]) || cr[1] != std::floor(cr[1]) ||
                  cr[0] < 3 || cr[1] < 3 || cr[0] > 100 || cr[1] > 100) {
                node.fail("expected [cols, rows] in whole squares, 3..100 each");
              }
              p.squares = {static_cast<int>(cr[0]), static_cast<int>(cr[1])};
            },
            [&] {
              YAML::Node out(YAML::NodeType::Sequence);
              out.push_back(p.squares[0]);
              out.push_back(p.squares[1]);
              out.SetStyle(YAML::EmitterStyle::Flow);
              return out;
            }});
  v.number("square_m", p.square_m, "m", "edge of one square").within(0.001, 10);
  v.number("border_m", p.border_m, "m", "light margin around the squares").within(0, 10);
  v.number("thickness_m", p.thickness_m, "m", "thickness of the light board").within(0.0005, 1);
  v.material("dark_material", p.dark_material, "material of the dark tiles");
  v.material("light_material", p.light_material, "material of the board and its border");
}

int checkerboard_dark_tile_count(const CheckerboardParams& p) {
  return (p.squares[0] * p.squares[1] + 1) / 2;
}

std::vector<Eigen::Vector3d> checkerboard_corners_B(const CheckerboardParams& p) {
  const int cols = p.squares[0], rows = p.squares[1];
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>((cols - 1) * (rows - 1)));
  for (int j = 0; j < rows - 1; ++j)
    for (int i = 0; i < cols - 1; ++i)
      out.emplace_back(0.0, (0.5 * cols - 1 - i) * p.square_m, (0.5 * rows - 1 - j) * p.square_m);
  return out;
}

std::vector<Eigen::Vector3d> checkerboard_object_points(const CheckerboardParams& p) {
  const int cols = p.squares[0], rows = p.squares[1];
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>((cols - 1) * (rows - 1)));
  for (int j = 0; j < rows - 1; ++j)
    for (int i = 0; i < cols - 1; ++i) out.emplace_back(i * p.square_m, j * p.square_m, 0.0);
  return out;
}

Eigen::Isometry3d checkerboard_X_BO(const CheckerboardParams& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(0) = -Eigen::Vector3d::UnitY();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();
  X.linear() = R;
  X.translation() = Eigen::Vector3d(0.0, (0.5 * p.squares[0] - 1) * p.square_m,
                                    (0.5 * p.squares[1] - 1) * p.square_m);
  return X;
}

std::array<Eigen::Vector3d, 4> checkerboard_outline_B(const CheckerboardParams& p) {
  const double hy = 0.5 * p.squares[0] * p.square_m + p.border_m;
  const double hz = 0.5 * p.squares[1] * p.square_m + p.border_m;
  const double x = CheckerboardParams::kTileRelief_m;
  return {Eigen::Vector3d(x, hy, hz), Eigen::Vector3d(x, -hy, hz), Eigen::Vector3d(x, -hy, -hz),
          Eigen::Vector3d(x, hy, -hz)};
}

namespace {

// One part: static at the entity's pose, or kinematic on the entity's scripted motion.
void add_part(World& world, const std::string& name, btCollisionShape* shape,
              std::shared_ptr<const TriangleMesh> mesh, const std::string& material,
              const EntitySpec& entity, const Scenario& scenario) {
  if (entity.motion) {
    add_scripted_part(world, name, shape, std::move(mesh), material, entity, *entity.motion,
                      scenario);
    return;
  }
  BodySpec body;
  body.name = name;
  body.shape = shape;
  body.kind = BodyKind::kStatic;
  body.X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  body.material = scenario.materials.at(material);
  body.material_name = material;
  body.visual_mesh = std::move(mesh);
  world.add_body(std::move(body));
}

constexpr const char* kLight = "light";
constexpr const char* kDark = "dark";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const CheckerboardParams&) {
  return {kLight, kDark};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const CheckerboardParams& p = entity.params.get<CheckerboardParams>();
  const int cols = p.squares[0], rows = p.squares[1];
  const double s = p.square_m, relief = CheckerboardParams::kTileRelief_m;

  ShapeSpec board;
  board.kind = ShapeSpec::Kind::kBox;
  board.size_m =
      Eigen::Vector3d(p.thickness_m, cols * s + 2 * p.border_m, rows * s + 2 * p.border_m);
  Eigen::Isometry3d X_board = Eigen::Isometry3d::Identity();
  X_board.translation() = Eigen::Vector3d(relief + 0.5 * p.thickness_m, 0, 0);
  auto board_mesh = std::make_shared<TriangleMesh>();
  append_mesh(*board_mesh, make_box_mesh(board.size_m), X_board);
  auto board_shape = std::make_unique<btCompoundShape>();
  board_shape->addChildShape(to_bt(X_board), make_collision_shape(board, false, world).shape);

  ShapeSpec tile;
  tile.kind = ShapeSpec::Kind::kBox;
  tile.size_m = Eigen::Vector3d(relief, s, s);
  const TriangleMesh tile_mesh = make_box_mesh(tile.size_m);
  btCollisionShape* tile_shape = make_collision_shape(tile, false, world).shape;
  auto dark_mesh = std::make_shared<TriangleMesh>();
  auto dark_shape = std::make_unique<btCompoundShape>();
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if ((c + r) % 2 != 0) continue;
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() =
          Eigen::Vector3d(0.5 * relief, (0.5 * cols - c - 0.5) * s, (0.5 * rows - r - 0.5) * s);
      append_mesh(*dark_mesh, tile_mesh, X);
      dark_shape->addChildShape(to_bt(X), tile_shape);
    }
  }
  add_part(world, entity.name + "/" + kLight, world.own_shape(std::move(board_shape)), board_mesh,
           p.light_material, entity, scenario);
  add_part(world, entity.name + "/" + kDark, world.own_shape(std::move(dark_shape)), dark_mesh,
           p.dark_material, entity, scenario);
}

}  // namespace

ModelType checkerboard_model_type() {
  ModelType type;
  type.name = "checkerboard";
  type.description = "camera calibration target: light board with dark square tiles (OpenCV)";
  declare_params<CheckerboardParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<CheckerboardParams>()); };
  return type;
}

}  // namespace vtr
