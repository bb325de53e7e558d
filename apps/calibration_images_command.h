// `vtr calibration-images`: renders a scenario's checkerboard (models/checkerboard.h) at seeded
// poses across a camera's image and writes the image pairs with the true corner pixels, the
// board geometry and the true calibration, so that calibration code can be tested against truth.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtr {

/// Most views one `vtr calibration-images` renders (--views).
inline constexpr std::uint64_t kMaxCalibrationViews = 1000;

/// Options of `vtr calibration-images`.
struct CalibrationImagesCommand {
  std::string scenario;               ///< scenario file or shipped name
  std::string sensor;                 ///< the camera (mono or stereo) to render with
  std::string out_dir;                ///< output directory (new or empty)
  std::uint64_t views = 20;           ///< board poses, 1 .. kMaxCalibrationViews
  std::optional<std::uint64_t> seed;  ///< root seed (poses and noise); default the scenario's
  std::vector<std::string> set;       ///< --set overrides
};

/// The scenario must hold the camera `sensor` on a static body and exactly one entity with
/// `model: checkerboard` (else InputError, exit 2; its own pose is not used); `out_dir` must be
/// new or empty. Draws the board poses from stream "calibration/views" of the root seed: the
/// pattern's centre on the ray through a pixel of cell k mod 9 of a 3 x 3 grid over the image, at
/// a distance drawn uniformly between where the board (plus the baseline, for a pair) spans 90 %
/// of the image and where the board alone spans 35 % of it, tilted up to +-40 deg about the
/// camera's x and y axes and turned up to +-10 deg about its normal; a pose whose inner corners
/// come within m = max(8 px, 2 % of the width) of an edge of either image, or its outline within
/// m / 2, is drawn again. Renders every view in one run of the scenario (the camera only,
/// recording, no pipelines; the board holds each pose while it is imaged) and writes into
/// out_dir: NNNNNN_left.png (+ NNNNNN_right.png for a pair), corners.csv (view, camera, corner,
/// u_px, v_px: the true inner corners through the true calibration with its distortion,
/// cv::projectPoints, pixel centres at integer coordinates), board.yaml (OpenCV FileStorage:
/// pattern, object points, the board's pose in the left camera per view) and calibration.yaml
/// (the camera's own). Nothing outside out_dir is written; the scratch run below it is removed
/// (kept as out_dir/.calibration-run when the run fails). Progress on stderr; prints out_dir.
/// Returns 0, 1 (the run failed) or 130 (stopped; nothing but out_dir itself is left).
int calibration_images_command(const CalibrationImagesCommand& command,
                               const std::atomic<bool>& stop);

}  // namespace vtr
