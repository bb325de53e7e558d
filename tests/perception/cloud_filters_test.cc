// The box filters against a direct test of each point, voxel downsampling against clusters whose
// voxels and means are known.
#include "perception/cloud_filters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

namespace vtr {
namespace cloud_filters_test {

std::vector<Eigen::Vector3d> random_cloud(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(u(gen), u(gen), u(gen));
  return points;
}

TEST(CloudFilters, BoxKeepsExactlyThePointsInsideInOrder) {
  const auto cloud = random_cloud(5000, 1);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, 0), Eigen::Vector3d(2, 1, 2.5));
  std::vector<Eigen::Vector3d> expected;
  for (const auto& p : cloud)
    if (p.x() >= -1 && p.x() <= 2 && p.y() >= -2 && p.y() <= 1 && p.z() >= 0 && p.z() <= 2.5)
      expected.push_back(p);
  EXPECT_EQ(points_in_box(cloud, box), expected);
  EXPECT_GT(expected.size(), 500u);
  EXPECT_TRUE(points_in_box(cloud, Eigen::AlignedBox3d()).empty());  // an empty box
}

TEST(CloudFilters, OrientedBoxIsTheAlignedBoxMovedWithTheCloud) {
  // A cloud filtered by an aligned box, then moved, equals the moved cloud filtered by the box
  // moved with it.
  const auto cloud = random_cloud(5000, 2);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  X.translation() = Eigen::Vector3d(10, -4, 30);
  const Eigen::Vector3d half(1.0, 0.5, 2.0);
  std::vector<Eigen::Vector3d> moved, expected;
  for (const auto& p : cloud) moved.push_back(X * p);
  for (const auto& p : points_in_box(cloud, Eigen::AlignedBox3d(-half, half)))
    expected.push_back(X * p);
  const auto kept = points_in_oriented_box(moved, X, half);
  ASSERT_EQ(kept.size(), expected.size());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_LT((kept[i] - expected[i]).norm(), 1e-12);
}

TEST(CloudFilters, VoxelDownsampleGivesOneMeanPerOccupiedVoxel) {
  // Clusters of 5 points within 0.2 voxel of the centres (i, j, k) * v of a 3 x 3 x 2 grid, one
  // grid cell left empty: Open3D's grid starts half a voxel below the minimum point, so every
  // cluster lies inside one voxel and each output point is its cluster's mean.
  const double v = 0.2;
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> jitter(-0.2 * v, 0.2 * v);
  std::vector<Eigen::Vector3d> cloud, means;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) {
        if (i == 1 && j == 1 && k == 1) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int n = 0; n < 5; ++n) {
          const Eigen::Vector3d p =
              Eigen::Vector3d(i, j, k) * v + Eigen::Vector3d(jitter(gen), jitter(gen), jitter(gen));
          cloud.push_back(p);
          sum += p;
        }
        means.push_back(sum / 5.0);
      }
  auto out = voxel_downsample(cloud, v);
  ASSERT_EQ(out.size(), means.size());
  const auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(out.begin(), out.end(), less);
  std::sort(means.begin(), means.end(), less);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_LT((out[i] - means[i]).norm(), 1e-12);
  // One voxel bigger than the cloud: its mean.
  const auto all = voxel_downsample(cloud, 10.0);
  ASSERT_EQ(all.size(), 1u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) mean += p;
  EXPECT_LT((all[0] - mean / static_cast<double>(cloud.size())).norm(), 1e-12);
  EXPECT_TRUE(voxel_downsample({}, v).empty());
  EXPECT_THROW(voxel_downsample(cloud, 0.0), std::invalid_argument);
  EXPECT_THROW(voxel_downsample({Eigen::Vector3d::Zero(), Eigen::Vector3d(1e12, 0, 0)}, 1e-6),
               std::invalid_argument);
}

}  // namespace cloud_filters_test
}  // namespace vtr
