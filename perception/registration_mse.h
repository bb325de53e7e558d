// Seed 002 Algorithm 1 (Sec. 3.7): the mean squared error of a registration. The reference cloud
// is moved by the registration's rotation and translation; then for every sensed point the
// nearest moved reference point is found (a k-d tree) and the squared distances are averaged
// over the sensed points. The seed assumes the sensed cloud is the smaller one (its LiDAR sees
// only part of the receiver), so every sensed point should have a partner on the model.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace vtr {

/// Algorithm 1's MSE, square metres: (1 / |S|) sum over sensed points s of
/// min over reference points r of |s - X_SR r|^2. Reference points in frame R, sensed points in
/// frame S, X_SR the registration (p_S = X_SR p_R). Exact nearest neighbours (Open3D's k-d tree).
/// Returns NaN when either cloud is empty.
double registration_mse_m2(const std::vector<Eigen::Vector3d>& reference_R,
                           const std::vector<Eigen::Vector3d>& sensed_S,
                           const Eigen::Isometry3d& X_SR);

}  // namespace vtr
