// `model: checkerboard` — a camera calibration target: a light board with dark square tiles
// standing slightly proud of it, the pattern cv::findChessboardCorners finds (issue 16 item 4).
//
// Body frame B (the entity frame): the origin is the centre of the pattern, on the front faces of
// the dark tiles; the board lies in the y-z plane and faces -x, so a camera at -x looking along +x
// sees the pattern upright (B's y to its left, z up). Square (c, r), c = 0 .. cols-1 from +y to -y
// (left to right seen from the front) and r = 0 .. rows-1 from +z to -z (top to bottom), is dark
// when c + r is even: the top-left square is dark. Each dark tile is a box s x s, kTileRelief_m
// thick, between x = 0 and x = kTileRelief_m; the light board behind it spans x = kTileRelief_m ..
// kTileRelief_m + thickness_m and (cols s + 2 border_m) x (rows s + 2 border_m) in y-z.
//
// Inner corners: (cols-1) x (rows-1), corner (i, j) with i = 0 .. cols-2 left to right and
// j = 0 .. rows-2 top to bottom, index i + (cols-1) j (OpenCV's row-major order for
// patternSize(cols-1, rows-1)), at p_B = (0, (cols/2 - 1 - i) s, (rows/2 - 1 - j) s).
// OpenCV object frame O: origin at corner (0, 0), x along increasing i (= -y_B), y along
// increasing j (= -z_B), z = x_B (into the board); corner (i, j) is at (i s, j s, 0) in O.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters of a checkerboard.
struct CheckerboardParams {
  std::array<int, 2> squares{9, 6};        ///< squares [cols along -y, rows along -z], >= 3 each
  double square_m = 0.1;                   ///< edge of one square, metres
  double border_m = 0.05;                  ///< light margin around the squares, metres
  double thickness_m = 0.01;               ///< thickness of the light board, metres
  std::string dark_material = "default";   ///< material of the dark tiles
  std::string light_material = "default";  ///< material of the board (squares and border)
  static constexpr double kTileRelief_m = 0.0002;  ///< dark tiles stand this far proud, metres
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, CheckerboardParams& p);

/// Number of dark tiles: the squares with c + r even, ceil(cols rows / 2).
int checkerboard_dark_tile_count(const CheckerboardParams& p);

/// Inner corners in the body frame B, metres, in index order i + (cols-1) j (see above).
std::vector<Eigen::Vector3d> checkerboard_corners_B(const CheckerboardParams& p);

/// Inner corners in OpenCV's object frame O, (i s, j s, 0) metres, in index order.
std::vector<Eigen::Vector3d> checkerboard_object_points(const CheckerboardParams& p);

/// Pose of the object frame O in the body frame B (metres): p_B = X_BO * p_O.
Eigen::Isometry3d checkerboard_X_BO(const CheckerboardParams& p);

/// The four corners of the light board's front face (x = kTileRelief_m) in B, metres: top-left,
/// top-right, bottom-right, bottom-left seen from the front.
std::array<Eigen::Vector3d, 4> checkerboard_outline_B(const CheckerboardParams& p);

/// The registry entry. Parts ENTITY/light (the board) and ENTITY/dark (every tile), static at the
/// entity's pose; when the entity carries a scripted motion (EntitySpec::motion, set by
/// `vtr calibration-images`, not from YAML) both are kinematic on it.
ModelType checkerboard_model_type();

}  // namespace vtr
