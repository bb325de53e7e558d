#include "engine/collision_shape.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "engine/bullet_convert.h"
#include "interfaces/units.h"

namespace vtr {
namespace {

constexpr int kAnnulusSegments = 32;

// Bullet's default 4 cm margin rounds small convex shapes too much; keep it below 20 % of the
// smallest dimension.
double margin_for(double smallest_dimension_m) {
  return std::min(0.04, 0.2 * smallest_dimension_m);
}

btCollisionShape* annulus_shape(const ShapeSpec& spec, World& world) {
  auto compound = std::make_unique<btCompoundShape>();
  const double mid_radius = 0.5 * (spec.inner_radius_m + spec.outer_radius_m);
  const double radial = spec.outer_radius_m - spec.inner_radius_m;
  // Chord length of one segment at the outer radius so neighbouring boxes overlap.
  const double tangential = 2.0 * spec.outer_radius_m * std::tan(kPi / kAnnulusSegments);
  auto* segment = world.own_shape(std::make_unique<btBoxShape>(
      btVector3(0.5 * radial, 0.5 * tangential, 0.5 * spec.thickness_m)));
  segment->setMargin(margin_for(std::min({radial, tangential, spec.thickness_m})));
  for (int i = 0; i < kAnnulusSegments; ++i) {
    const double angle = 2.0 * kPi * i / kAnnulusSegments;
    btTransform X(btQuaternion(btVector3(0, 0, 1), angle),
                  btVector3(mid_radius * std::cos(angle), mid_radius * std::sin(angle), 0));
    compound->addChildShape(X, segment);
  }
  return world.own_shape(std::move(compound));
}

btCollisionShape* mesh_shape(const ShapeSpec& spec, bool dynamic, World& world) {
  const TriangleMesh& mesh = *spec.mesh;
  if (dynamic) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& p : mesh.positions_m) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
    hull->recalcLocalAabb();
    hull->setMargin(0.001);
    return world.own_shape(std::move(hull));
  }
  auto triangles = std::make_unique<btTriangleMesh>(true, false);
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.positions_m[t[0]];
    const auto& b = mesh.positions_m[t[1]];
    const auto& c = mesh.positions_m[t[2]];
    triangles->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                           btVector3(c.x(), c.y(), c.z()), false);
  }
  auto shape = std::make_unique<btBvhTriangleMeshShape>(triangles.get(), true);
  shape->setMargin(0.001);
  world.own_mesh_data(std::move(triangles));
  return world.own_shape(std::move(shape));
}

}  // namespace

CollisionShape make_collision_shape(const ShapeSpec& spec, bool dynamic, World& world) {
  CollisionShape out;
  switch (spec.kind) {
    case ShapeSpec::Kind::kBox: {
      out.shape = world.own_shape(std::make_unique<btBoxShape>(to_bt(0.5 * spec.size_m)));
      out.shape->setMargin(margin_for(spec.size_m.minCoeff()));
      break;
    }
    case ShapeSpec::Kind::kSphere:
      out.shape = world.own_shape(std::make_unique<btSphereShape>(spec.radius_m));
      break;
    case ShapeSpec::Kind::kCylinder: {
      out.shape = world.own_shape(std::make_unique<btCylinderShapeZ>(
          btVector3(spec.radius_m, spec.radius_m, 0.5 * spec.length_m)));
      out.shape->setMargin(margin_for(std::min(2 * spec.radius_m, spec.length_m)));
      break;
    }
    case ShapeSpec::Kind::kAnnulus: {
      out.shape = annulus_shape(spec, world);
      // Thick ring about its axis z: Izz = (ri^2 + ro^2)/2, Ixx = Iyy = (3 (ri^2 + ro^2) + h^2)/12.
      const double r2 =
          spec.inner_radius_m * spec.inner_radius_m + spec.outer_radius_m * spec.outer_radius_m;
      const double h2 = spec.thickness_m * spec.thickness_m;
      const double ixx = (3.0 * r2 + h2) / 12.0;
      out.inertia_per_kg_m2 = Eigen::Vector3d(ixx, ixx, 0.5 * r2);
      break;
    }
    case ShapeSpec::Kind::kPlane:
      out.shape = world.own_shape(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0));
      break;
    case ShapeSpec::Kind::kMesh:
      out.shape = mesh_shape(spec, dynamic, world);
      break;
  }
  return out;
}

}  // namespace vtr
