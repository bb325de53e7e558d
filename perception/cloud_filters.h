// Point-cloud thinning before registration (seed 002 Sec. 3.5-3.6): a box filter that keeps the
// points around the expected receiver position (the seed's static or "dynamic filter", which
// follows the last estimate), and voxel downsampling (the seed's 0.2 m voxel, PCL's setLeafSize;
// here Open3D's VoxelDownSample).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace vtr {

/// The points inside the axis-aligned box (bounds included), in their input order. The box is in
/// the points' frame; an empty box (min > max on an axis) keeps nothing.
std::vector<Eigen::Vector3d> points_in_box(const std::vector<Eigen::Vector3d>& points,
                                           const Eigen::AlignedBox3d& box);

/// The points inside a box of half extents `half_extent_m` centred on `centre` and turned by
/// `orientation` (all in the points' frame): the box around an expected receiver pose.
std::vector<Eigen::Vector3d> points_in_oriented_box(const std::vector<Eigen::Vector3d>& points,
                                                    const Eigen::Isometry3d& centre,
                                                    const Eigen::Vector3d& half_extent_m);

/// One point per occupied voxel of edge `voxel_m` metres (the mean of the points in it), voxels
/// on a grid anchored half a voxel below the cloud's minimum corner (Open3D's grid), in Open3D's
/// (deterministic) output order. Throws std::invalid_argument unless voxel_m > 0 and the cloud
/// spans fewer than 2^31 voxels per axis.
std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points,
                                              double voxel_m);

}  // namespace vtr
