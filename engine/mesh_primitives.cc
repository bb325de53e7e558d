#include "engine/mesh_primitives.h"
#include "interfaces/units.h"

#include <cmath>

namespace vtr {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::uint32_t add_vertex(TriangleMesh& m, double x, double y, double z) {
  m.positions_m.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  return static_cast<std::uint32_t>(m.positions_m.size() - 1);
}

void add_quad(TriangleMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

// Vertical wall of `segments` quads at radius r between z0 and z1; `outward` picks the winding.
void add_wall(TriangleMesh& m, double r, double z0, double z1, int segments, bool outward) {
  const auto base = static_cast<std::uint32_t>(m.positions_m.size());
  for (int i = 0; i < segments; ++i) {
    const double a = kTwoPi * i / segments;
    add_vertex(m, r * std::cos(a), r * std::sin(a), z0);
    add_vertex(m, r * std::cos(a), r * std::sin(a), z1);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t j = static_cast<std::uint32_t>((i + 1) % segments);
    const std::uint32_t b0 = base + 2 * static_cast<std::uint32_t>(i), t0 = b0 + 1;
    const std::uint32_t b1 = base + 2 * j, t1 = b1 + 1;
    if (outward) {
      add_quad(m, b0, b1, t1, t0);
    } else {
      add_quad(m, b0, t0, t1, b1);
    }
  }
}

// Flat ring (or disc when r_in = 0) at height z facing +z (up) or -z.
void add_ring_face(TriangleMesh& m, double r_in, double r_out, double z, int segments, bool up) {
  const auto base = static_cast<std::uint32_t>(m.positions_m.size());
  for (int i = 0; i < segments; ++i) {
    const double a = kTwoPi * i / segments;
    add_vertex(m, r_in * std::cos(a), r_in * std::sin(a), z);
    add_vertex(m, r_out * std::cos(a), r_out * std::sin(a), z);
  }
  for (int i = 0; i < segments; ++i) {
    const std::uint32_t j = static_cast<std::uint32_t>((i + 1) % segments);
    const std::uint32_t i0 = base + 2 * static_cast<std::uint32_t>(i), o0 = i0 + 1;
    const std::uint32_t i1 = base + 2 * j, o1 = i1 + 1;
    if (up) {
      add_quad(m, i0, o0, o1, i1);
    } else {
      add_quad(m, i0, i1, o1, o0);
    }
  }
}

}  // namespace

TriangleMesh make_box_mesh(const Eigen::Vector3d& size_m) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size_m;
  for (int i = 0; i < 8; ++i) {
    add_vertex(m, (i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  add_quad(m, 0, 2, 3, 1);  // -z
  add_quad(m, 4, 5, 7, 6);  // +z
  add_quad(m, 0, 1, 5, 4);  // -y
  add_quad(m, 2, 6, 7, 3);  // +y
  add_quad(m, 0, 4, 6, 2);  // -x
  add_quad(m, 1, 3, 7, 5);  // +x
  return m;
}

TriangleMesh make_sphere_mesh(double radius_m, int segments) {
  TriangleMesh m;
  const int rings = std::max(2, segments / 2);
  for (int r = 0; r <= rings; ++r) {
    const double polar = kPi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double azimuth = kTwoPi * s / segments;
      add_vertex(m, radius_m * std::sin(polar) * std::cos(azimuth),
                 radius_m * std::sin(polar) * std::sin(azimuth), radius_m * std::cos(polar));
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
      const std::uint32_t b = a + row;
      if (r != 0) m.triangles.push_back({a, b, a + 1});
      if (r != rings - 1) m.triangles.push_back({a + 1, b, b + 1});
    }
  }
  return m;
}

TriangleMesh make_cylinder_mesh(double radius_m, double length_m, int segments) {
  TriangleMesh m;
  add_wall(m, radius_m, -0.5 * length_m, 0.5 * length_m, segments, true);
  add_ring_face(m, 0.0, radius_m, 0.5 * length_m, segments, true);
  add_ring_face(m, 0.0, radius_m, -0.5 * length_m, segments, false);
  return m;
}

TriangleMesh make_annulus_mesh(double inner_radius_m, double outer_radius_m, double thickness_m,
                               int segments) {
  TriangleMesh m;
  const double h = 0.5 * thickness_m;
  add_wall(m, outer_radius_m, -h, h, segments, true);
  add_wall(m, inner_radius_m, -h, h, segments, false);
  add_ring_face(m, inner_radius_m, outer_radius_m, h, segments, true);
  add_ring_face(m, inner_radius_m, outer_radius_m, -h, segments, false);
  return m;
}

TriangleMesh make_plane_mesh(double half_size_m) {
  TriangleMesh m;
  add_vertex(m, -half_size_m, -half_size_m, 0);
  add_vertex(m, half_size_m, -half_size_m, 0);
  add_vertex(m, half_size_m, half_size_m, 0);
  add_vertex(m, -half_size_m, half_size_m, 0);
  add_quad(m, 0, 1, 2, 3);
  return m;
}

TriangleMesh shape_render_mesh(const ShapeSpec& shape, double plane_half_size_m) {
  constexpr int kSegments = 64;
  switch (shape.kind) {
    case ShapeSpec::Kind::kBox:
      return make_box_mesh(shape.size_m);
    case ShapeSpec::Kind::kSphere:
      return make_sphere_mesh(shape.radius_m, kSegments);
    case ShapeSpec::Kind::kCylinder:
      return make_cylinder_mesh(shape.radius_m, shape.length_m, kSegments);
    case ShapeSpec::Kind::kAnnulus:
      return make_annulus_mesh(shape.inner_radius_m, shape.outer_radius_m, shape.thickness_m,
                               kSegments);
    case ShapeSpec::Kind::kPlane:
      return make_plane_mesh(plane_half_size_m);
    case ShapeSpec::Kind::kMesh:
      return *shape.mesh;
  }
  return {};
}

void append_mesh(TriangleMesh& mesh, const TriangleMesh& part, const Eigen::Isometry3d& X) {
  const auto base = static_cast<std::uint32_t>(mesh.positions_m.size());
  for (const auto& p : part.positions_m)
    mesh.positions_m.push_back((X * p.cast<double>()).cast<float>());
  for (const auto& t : part.triangles)
    mesh.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

}  // namespace vtr
