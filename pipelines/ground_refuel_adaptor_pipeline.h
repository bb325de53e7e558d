// `type: ground_refuel_adaptor` — seed 001's ground refuelling of a parked airliner: an RGB-D
// camera (type: rgbd) on a robot arm (model: robot_arm) finds the pressure refuelling adaptor
// (model: refuelling_adaptor), reads its position from the aligned depth inside the box, smooths
// it with the Eq. 10-13 Kalman filter, takes its orientation from cv::solvePnP on the lugs and the
// face ring (its tilt replaced by the face-ring plane of the aligned depth), and a position-based
// visual servo drives the nozzle to it. Each colour frame is scored against truth: ADE (Eq. 28), LE
// (Eq. 29), the box IoU, detection, the PnP pose error; the run's end gives the nozzle-to-adaptor
// offset. Writes estimates.csv (one row per colour frame) and metrics in summary.json.
//
// Frames: C the colour optical frame (x right, y down, z forward) at the image; A the adaptor
// frame (interfaces/refuelling_adaptor.h); B the arm's base (with an arm) — the adaptor is parked,
// so its estimate is kept and filtered in B, where it does not move while the arm does; without
// an arm the camera is fixed and B is the first image's C.
#pragma once

#include <string>

#include "controllers/visual_servo.h"
#include "engine/extensions.h"
#include "perception/adaptor_depth.h"
#include "perception/adaptor_detector.h"
#include "perception/adaptor_face_plane.h"
#include "perception/adaptor_pnp.h"
#include "perception/constant_acceleration_kalman.h"
#include "perception/depth_hole_filling.h"
#include "perception/depth_spatial_filter.h"
#include "perception/depth_temporal_filter.h"

namespace vtr {

/// The depth post-processing run on the aligned depth before the read-out (seed 001 Fig. 10's
/// chain without decimation, which would break the pixel correspondence with the colour image).
struct GroundRefuelDepthFilters {
  bool spatial = false;               ///< perception/depth_spatial_filter.h, Intel's defaults
  bool temporal = false;              ///< perception/depth_temporal_filter.h, Intel's defaults
  std::string hole_filling = "none";  ///< none | fill_from_left | farest_from_around (Intel's
                                      ///< spelling) | nearest_from_around
  SpatialFilterParams spatial_params;
  TemporalFilterParams temporal_params;
};

/// Resolved settings of one ground_refuel_adaptor pipeline.
struct GroundRefuelAdaptorParams {
  std::string sensor;   ///< an rgbd sensor with align_depth_to_color
  std::string adaptor;  ///< the refuelling_adaptor entity (truth only)
  std::string arm;      ///< the robot_arm carrying the sensor; "" = a fixed camera, no servo
  std::string detector = "classical";   ///< classical | oracle
  double oracle_corner_sigma_px = 0.0;  ///< oracle: sigma of each box edge's shift, px
  AdaptorDetectorParams classical;
  AdaptorDepthParams depth;
  GroundRefuelDepthFilters filters;
  AdaptorPnpParams pnp;
  /// pnp_depth_normal: PnP's roll about the face normal, the normal from the face-ring plane of
  /// the aligned depth (perception/adaptor_face_plane.h), smoothed over frames in B by
  /// AdaptorNormalFilter; pnp: PnP alone.
  std::string orientation = "pnp_depth_normal";
  AdaptorFacePlaneParams face_plane;
  AdaptorNormalFilterParams normal_filter;  ///< the normal's gated mean over frames, in B
  /// A plane whose normal_sigma_rad exceeds this is not used (far faces, few pixels): PnP's
  /// orientation as it is for that frame, rad.
  double max_normal_sigma_rad = 0.01;
  double kalman_process_sigma_mps2 = 0.05;    ///< Eq. 10-13 per-frame acceleration change, m/s^2
  double kalman_measurement_sigma_m = 0.005;  ///< sqrt of R's diagonal (Eq. 13), m
  bool servo = true;                          ///< drive the arm (needs `arm`)
  VisualServoParams servo_params;
  bool end_when_mated = true;  ///< end the run once the servo holds the nozzle at the face
};

/// Every key of the pipeline item (besides name and type) with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, GroundRefuelAdaptorParams& p);

/// Angle between two adaptor orientations (rotations A -> C) modulo the adaptor's 120 deg lug
/// symmetry about its +z: min over k of the geodesic angle between R_a and R_b Rz(k 120 deg),
/// radians in [0, pi].
double adaptor_symmetric_angle_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

/// Registers `type: ground_refuel_adaptor`.
void register_ground_refuel_adaptor(Extensions& extensions);

}  // namespace vtr
