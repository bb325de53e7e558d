// Whether a mesh bounds a solid, so that a renderer may skip its back faces: from outside a
// closed, consistently wound surface, every ray first meets a face turned towards it.
#pragma once

#include "engine/mesh.h"

namespace vtr {

/// The closure of a triangle mesh, with vertices welded by position (seams count as joined).
struct MeshClosure {
  bool closed = false;          ///< every edge joins exactly two triangles, wound oppositely
  double signed_volume_m3 = 0;  ///< > 0: faces wound counter-clockwise seen from outside
};

/// Checks `mesh` (zero-area triangles are ignored).
MeshClosure mesh_closure(const TriangleMesh& mesh);

}  // namespace vtr
