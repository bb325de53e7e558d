// `type: stereo_pose` — seed 003's stereo pose pipeline, for an EO or an IR pair: each camera
// frame is rectified, block-matched, reprojected to a cloud, cropped around the expected receiver
// and registered (ICP, the reference sampled from the receiver's mesh, seeded with the tanker's
// attitude); the receiver pose is scored against truth in seed 003 Sec. 4.1's conventions.
// Writes estimates.csv (one row per frame) and metrics in summary.json.
#pragma once

#include <string>

#include "engine/extensions.h"
#include "perception/cloud_registration.h"
#include "perception/stereo_disparity.h"

namespace vtr {

/// Resolved settings of one stereo_pose pipeline.
struct StereoPoseParams {
  std::string sensor;    ///< a stereo camera
  std::string receiver;  ///< entity whose pose is estimated (its visual meshes are the reference)
  std::string tanker;    ///< entity carrying the cameras: its attitude seeds ICP, its frame the box
  Eigen::Vector3d imu_xyz_m = Eigen::Vector3d::Zero();  ///< receiver IMU point in its body, m
  Eigen::Vector3d expected_xyz_m{5, 0, 0};  ///< expected receiver position in the tanker frame, m
  Eigen::Vector3d expected_rpy_deg = Eigen::Vector3d::Zero();  ///< expected receiver attitude
                                                               ///< in the tanker frame, degrees
  Eigen::Vector3d crop_half_extent_m{2, 2, 2};  ///< crop box half sides along tanker axes, m
  bool follow_estimate = true;                  ///< re-centre the crop box on the last estimate
  double max_depth_m = 60.0;             ///< cloud points deeper than this are dropped, metres
  std::int64_t reference_points = 4000;  ///< points sampled from the receiver's mesh
  std::int64_t min_cloud_points = 200;   ///< fewer cropped points: no estimate this frame
  double report_within_m = 5.0;  ///< summary errors over frames within this distance, metres
  StereoMatchParams stereo;
  IcpParams icp;
  double fine_correspondence_m = 0.05;  ///< a second ICP pass with this gate, metres; 0 = none
  std::string icp_pairs = "sensed_to_reference";  ///< whose points seek partners: the sensed
                                                  ///< cloud's (hidden model faces stay unpaired) or
                                                  ///< the reference's
};

/// Every key of the pipeline item (besides name and type) with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, StereoPoseParams& p);

/// Registers `type: stereo_pose`.
void register_stereo_pose(Extensions& extensions);

}  // namespace vtr
