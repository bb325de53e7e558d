// Triangle meshes of the YAML shape primitives, for the renderer (physics uses Bullet shapes).
#pragma once

#include <Eigen/Geometry>

#include "engine/mesh.h"
#include "engine/scenario.h"

namespace vtr {

/// Box with edge lengths size_m, centred on the origin: 8 vertices, 12 triangles.
TriangleMesh make_box_mesh(const Eigen::Vector3d& size_m);
/// UV sphere of `radius_m` with `segments` around z and segments/2 rings (segments >= 4).
TriangleMesh make_sphere_mesh(double radius_m, int segments);
/// Closed cylinder along z, centred on the origin.
TriangleMesh make_cylinder_mesh(double radius_m, double length_m, int segments);
/// Thick ring around z between the two radii, centred on the origin: outer and inner walls plus
/// the two flat annular faces.
TriangleMesh make_annulus_mesh(double inner_radius_m, double outer_radius_m, double thickness_m,
                               int segments);
/// Square in the z = 0 plane of half edge `half_size_m` (a renderable stand-in for a plane).
TriangleMesh make_plane_mesh(double half_size_m);

/// Appends `part`, moved by the rigid transform X (part frame -> mesh frame), to `mesh`.
void append_mesh(TriangleMesh& mesh, const TriangleMesh& part, const Eigen::Isometry3d& X);

/// The render mesh of a shape. Planes become squares of half edge `plane_half_size_m`; meshes are
/// returned as loaded. Curved shapes use 64 segments.
TriangleMesh shape_render_mesh(const ShapeSpec& shape, double plane_half_size_m);

}  // namespace vtr
