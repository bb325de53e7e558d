// The receiver's 7 red markers (seed 004 Sec. 2: "red markers painted on the receiver UAV"; the
// layout is not published): the one default layout that `model: multicopter`'s `markers:` param
// draws and the flight code's pose solver takes as its model points. Header-only, Eigen only.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vtr {

/// Default receiver marker centres in the multicopter body frame (x forward, y left, z up, origin
/// at the centre of mass in the rotor plane), metres. Irregular radii and angles, slightly 3-D,
/// so that no rotation or reflection maps the set (or any 6 of it) onto itself: the pose is
/// unique with one marker hidden. All sit 0.06 m or more above the rotor plane, clear of the
/// hexacopter's rotor discs (tops at 0.024 m) with the default 0.025 m spheres, so a camera
/// above sees every one.
inline std::vector<Eigen::Vector3d> default_receiver_marker_layout_m() {
  return {{0.35, 0.00, 0.06},   {0.10, 0.25, 0.08},  {-0.20, 0.18, 0.06}, {-0.32, -0.02, 0.12},
          {-0.05, -0.15, 0.06}, {0.20, -0.28, 0.09}, {0.00, 0.02, 0.24}};
}

}  // namespace vtr
