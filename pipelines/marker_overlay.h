// Overlay picture of one marker-tracker frame in the style of seed 004 Fig. 4: on the left the
// left camera's image with the detected blobs (feature extraction, Sec. 2.1) circled, green when
// matched to a marker (labelled with its index) and grey otherwise; on the right the right
// camera's image with the markers reprojected by the estimated pose (crosses), yellow when the
// pose is this frame's and orange when the gate sent the last good one (Sec. 2.2).
#pragma once

#include <string>
#include <vector>

#include "interfaces/camera_frame.h"
#include "perception/marker_pose_tracker.h"
#include "pipelines/drogue_overlay.h"

namespace vtr {

/// The overlay's pixels: the two 8-bit RGB images side by side, 8 pixels of grey 40 between
/// them (a mono frame: the left panel only, the reprojection drawn on it). Model points (marker
/// layout, metres) are reprojected through the calibration's K and distortion. Throws
/// std::invalid_argument unless the frame's images are 8-bit RGB.
OverlayImage marker_overlay_image(const StereoCameraFrame& frame, const MarkerTrackerOutput& output,
                                  const std::vector<Eigen::Vector3d>& model_points_m);

/// PNG bytes of marker_overlay_image.
std::string marker_overlay_png(const StereoCameraFrame& frame, const MarkerTrackerOutput& output,
                               const std::vector<Eigen::Vector3d>& model_points_m);

/// Pixels where the model points appear in camera `right` (0 left, 1 right) of the frame's
/// calibration with `pose` (left optical frame), lens distortion included; NaN behind the camera.
std::vector<Eigen::Vector2d> reproject_markers(const StereoCalibration& calibration, bool right,
                                               const MarkerPose& pose,
                                               const std::vector<Eigen::Vector3d>& model_points_m);

}  // namespace vtr
