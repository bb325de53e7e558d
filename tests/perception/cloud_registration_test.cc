// ICP of a reference model onto a sensed cloud (seed 003 Sec. 2.7) against a known pose, its
// determinism, and area-weighted mesh sampling against exact areas and centroids.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/cloud_registration.h"

// The OpenMP runtime that vtr_perception links (libgomp); see perception/cloud_registration.cc.
extern "C" int omp_get_max_threads(void);

namespace vtr {
namespace cloud_registration_test {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Appends the 12 triangles of the axis-aligned box [lo, hi].
void add_box(Mesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  }
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    m.triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

// An L of two boxes of different heights: no rotational or mirror symmetry.
Mesh l_shape() {
  Mesh m;
  add_box(m, Eigen::Vector3d(-1.0, -0.5, -0.15), Eigen::Vector3d(1.0, 0.0, 0.15));
  add_box(m, Eigen::Vector3d(-1.0, 0.0, -0.15), Eigen::Vector3d(-0.5, 1.0, 0.45));
  return m;
}

// The true pose of the model in the sensor frame: 10 m ahead, turned 20 deg.
Eigen::Isometry3d true_X_SR() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.8, -0.4, 10.0);
  return X;
}

// An initial guess 0.3 m and 5 deg away from the truth.
Eigen::Isometry3d initial_X_SR() {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() =
      Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  delta.translation() = Eigen::Vector3d(0.2, -0.15, 0.1).normalized() * 0.3;
  return true_X_SR() * delta;
}

std::vector<Eigen::Vector3d> transformed(const Eigen::Isometry3d& X,
                                         const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) out.push_back(X * p);
  return out;
}

double translation_error_m(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() / kDeg;
}

bool same_bits(const IcpResult& a, const IcpResult& b) {
  return std::memcmp(a.X_SR.matrix().data(), b.X_SR.matrix().data(), 16 * sizeof(double)) == 0 &&
         std::memcmp(&a.rms_m, &b.rms_m, sizeof(double)) == 0 &&
         std::memcmp(&a.fitness, &b.fitness, sizeof(double)) == 0 &&
         a.correspondences == b.correspondences;
}

TEST(CloudRegistration, PointToPointRecoversAKnownPose) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S = transformed(true_X_SR(), reference_R);
  ASSERT_GT(translation_error_m(initial_X_SR(), true_X_SR()), 0.29);
  ASSERT_NEAR(rotation_error_deg(initial_X_SR(), true_X_SR()), 5.0, 1e-9);
  const IcpResult r = register_reference_to_sensed(reference_R, sensed_S, initial_X_SR(), {});
  const double dt = translation_error_m(r.X_SR, true_X_SR());
  const double dr = rotation_error_deg(r.X_SR, true_X_SR());
  std::printf("p2p, same samples: %.3g m, %.3g deg, rms %.3g m, fitness %.3f\n", dt, dr, r.rms_m,
              r.fitness);
  EXPECT_LT(dt, 1e-3);
  EXPECT_LT(dr, 0.1);
  EXPECT_EQ(r.correspondences, reference_R.size());
  EXPECT_DOUBLE_EQ(r.fitness, 1.0);
  EXPECT_LT(r.rms_m, 1e-3);
}

// The sensed cloud is a different, denser sampling of the same surface: no exact pairs exist.
class IndependentSamples : public ::testing::TestWithParam<bool> {};

TEST_P(IndependentSamples, RecoversThePoseWithinAMillimetre) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S =
      transformed(true_X_SR(), sample_mesh_surface(m.vertices, m.triangles, 40000, 2));
  IcpParams p;
  p.point_to_plane = GetParam();
  const IcpResult r = register_reference_to_sensed(reference_R, sensed_S, initial_X_SR(), p);
  const double dt = translation_error_m(r.X_SR, true_X_SR());
  const double dr = rotation_error_deg(r.X_SR, true_X_SR());
  std::printf("%s, independent samples: %.3g m, %.3g deg, rms %.3g m, fitness %.3f\n",
              p.point_to_plane ? "p2l" : "p2p", dt, dr, r.rms_m, r.fitness);
  EXPECT_LT(dt, 1e-3);
  EXPECT_LT(dr, 0.1);
  EXPECT_GT(r.fitness, 0.99);
}

TEST_P(IndependentSamples, SameInputGivesIdenticalBits) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S =
      transformed(true_X_SR(), sample_mesh_surface(m.vertices, m.triangles, 40000, 2));
  IcpParams p;
  p.point_to_plane = GetParam();
  const int threads_before = omp_get_max_threads();
  const IcpResult a = register_reference_to_sensed(reference_R, sensed_S, initial_X_SR(), p);
  const IcpResult b = register_reference_to_sensed(reference_R, sensed_S, initial_X_SR(), p);
  EXPECT_TRUE(same_bits(a, b));
  // The calling thread's OpenMP setting is restored.
  EXPECT_EQ(omp_get_max_threads(), threads_before);
}

std::string estimator_name(const ::testing::TestParamInfo<bool>& param_info) {
  return param_info.param ? "PointToPlane" : "PointToPoint";
}

INSTANTIATE_TEST_SUITE_P(CloudRegistration, IndependentSamples, ::testing::Bool(), estimator_name);

TEST(CloudRegistration, EmptyCloudsReturnTheInitialPose) {
  const Mesh m = l_shape();
  const auto cloud = sample_mesh_surface(m.vertices, m.triangles, 100, 3);
  const IcpResult r = register_reference_to_sensed(cloud, {}, initial_X_SR(), {});
  EXPECT_TRUE(r.X_SR.isApprox(initial_X_SR(), 0.0));
  EXPECT_EQ(r.correspondences, 0u);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_EQ(register_reference_to_sensed({}, cloud, initial_X_SR(), {}).correspondences, 0u);
}

TEST(CloudRegistration, RejectsBadParameters) {
  const std::vector<Eigen::Vector3d> cloud{Eigen::Vector3d::Zero()};
  IcpParams p;
  p.max_correspondence_m = 0.0;
  EXPECT_THROW(register_reference_to_sensed(cloud, cloud, Eigen::Isometry3d::Identity(), p),
               std::invalid_argument);
  p = IcpParams{};
  p.max_iterations = -1;
  EXPECT_THROW(register_reference_to_sensed(cloud, cloud, Eigen::Isometry3d::Identity(), p),
               std::invalid_argument);
}

// Seed 002 Sec. 2.3.4.3: FGR on FPFH features, with no initial pose at all, recovers the pose of
// a dense cloud (the same 4000 samples moved by the true pose): within 1 mm and 0.1 deg. The
// L-shape is 2 m across: voxel-scale radii 0.1 m (normals) and 0.25 m (features), 1 : 2 : 5 at a
// 0.05 m voxel.
FgrParams dense_fgr_params() {
  FgrParams p;
  p.normal_radius_m = 0.1;
  p.feature_radius_m = 0.25;
  return p;
}

TEST(CloudRegistration, FastGlobalRegistrationRecoversAKnownPoseWithoutAnInitialGuess) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S = transformed(true_X_SR(), reference_R);
  const FgrResult r = register_fgr(reference_R, sensed_S, dense_fgr_params());
  const double dt = translation_error_m(r.X_SR, true_X_SR());
  const double dr = rotation_error_deg(r.X_SR, true_X_SR());
  std::printf("FGR, same samples: %.3g m, %.3g deg, rms %.3g m, fitness %.3f\n", dt, dr, r.rms_m,
              r.fitness);
  EXPECT_TRUE(r.registered);
  EXPECT_LT(dt, 1e-3);
  EXPECT_LT(dr, 0.1);
  EXPECT_GT(r.fitness, 0.99);
  // Deterministic: the same inputs give the same bits.
  const FgrResult again = register_fgr(reference_R, sensed_S, dense_fgr_params());
  EXPECT_EQ(std::memcmp(r.X_SR.matrix().data(), again.X_SR.matrix().data(), 16 * sizeof(double)),
            0);
}

// Seed 002 Sec. 4.3: "given a LiDAR with such a small resolution, FGR continually fails to find
// the requisite number of correspondences". 60 returns with 0.2 m noise (a 32 x 128 frame's
// share of a receiver at 30 m) against the model: no registration, and vtr says so.
TEST(CloudRegistration, FastGlobalRegistrationOfASparseNoisyCloudReportsNoRegistration) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  auto sensed_S = transformed(true_X_SR(), sample_mesh_surface(m.vertices, m.triangles, 60, 5));
  std::mt19937_64 gen(7);
  std::normal_distribution<double> noise(0.0, 0.2);
  for (Eigen::Vector3d& p : sensed_S) p += Eigen::Vector3d(noise(gen), noise(gen), noise(gen));
  const FgrResult r = register_fgr(reference_R, sensed_S, FgrParams{});
  std::printf("FGR, 60 noisy points: registered %d, %zu inliers\n", r.registered,
              r.correspondences);
  EXPECT_FALSE(r.registered);
  // Open3D gave up: no rotation at all (the centroid offset only).
  EXPECT_TRUE(r.X_SR.linear() == Eigen::Matrix3d::Identity());
  // Too few points to try: not registered, the identity returned.
  const FgrResult two = register_fgr(reference_R, {sensed_S[0], sensed_S[1]}, FgrParams{});
  EXPECT_FALSE(two.registered);
  EXPECT_TRUE(two.X_SR.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  FgrParams bad;
  bad.division_factor = 1.0;
  EXPECT_THROW(register_fgr(reference_R, sensed_S, bad), std::invalid_argument);
}

// A prepared target (its normals fitted once) registers like the unprepared call, to the bit, and
// recovers the known pose; point-to-plane without normals is refused.
TEST(PreparedCloud, IcpAgainstAPreparedTargetIsTheUnpreparedIcp) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S =
      transformed(true_X_SR(), sample_mesh_surface(m.vertices, m.triangles, 40000, 2));
  for (const bool plane : {false, true}) {
    IcpParams p;
    p.point_to_plane = plane;
    const PreparedCloud target =
        plane ? PreparedCloud::with_knn_normals(sensed_S, 20) : PreparedCloud(sensed_S);
    EXPECT_EQ(target.has_normals(), plane);
    EXPECT_FALSE(target.has_features());
    EXPECT_EQ(target.points(), sensed_S);
    const IcpResult prepared = register_icp(reference_R, target, initial_X_SR(), p);
    const IcpResult direct = register_reference_to_sensed(reference_R, sensed_S, initial_X_SR(), p);
    EXPECT_TRUE(same_bits(prepared, direct)) << (plane ? "point-to-plane" : "point-to-point");
    EXPECT_LT(translation_error_m(prepared.X_SR, true_X_SR()), 1e-3);
    // The same target reused: the same bits again.
    EXPECT_TRUE(same_bits(register_icp(reference_R, target, initial_X_SR(), p), prepared));
  }
  IcpParams plane;
  plane.point_to_plane = true;
  EXPECT_THROW(register_icp(reference_R, PreparedCloud(sensed_S), initial_X_SR(), plane),
               std::invalid_argument);
  EXPECT_THROW(PreparedCloud::with_knn_normals(sensed_S, 2), std::invalid_argument);
}

TEST(PreparedCloud, FgrWithAPreparedReferenceIsTheUnpreparedFgr) {
  const Mesh m = l_shape();
  const auto reference_R = sample_mesh_surface(m.vertices, m.triangles, 4000, 1);
  const auto sensed_S = transformed(true_X_SR(), reference_R);
  const PreparedCloud prepared = PreparedCloud::with_fpfh(reference_R, dense_fgr_params());
  EXPECT_TRUE(prepared.has_normals());
  EXPECT_TRUE(prepared.has_features());
  const FgrResult a = register_fgr(prepared, sensed_S, dense_fgr_params());
  const FgrResult b = register_fgr(reference_R, sensed_S, dense_fgr_params());
  EXPECT_TRUE(a.registered);
  EXPECT_EQ(a.registered, b.registered);
  EXPECT_EQ(a.correspondences, b.correspondences);
  EXPECT_EQ(std::memcmp(a.X_SR.matrix().data(), b.X_SR.matrix().data(), 16 * sizeof(double)), 0);
  EXPECT_LT(translation_error_m(a.X_SR, true_X_SR()), 1e-3);
  EXPECT_THROW(register_fgr(PreparedCloud(reference_R), sensed_S, dense_fgr_params()),
               std::invalid_argument);
}

TEST(SampleMeshSurface, DeterministicForASeed) {
  const Mesh m = l_shape();
  const auto a = sample_mesh_surface(m.vertices, m.triangles, 1000, 42);
  const auto b = sample_mesh_surface(m.vertices, m.triangles, 1000, 42);
  const auto c = sample_mesh_surface(m.vertices, m.triangles, 1000, 43);
  ASSERT_EQ(a.size(), 1000u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(Eigen::Vector3d)), 0);
  EXPECT_TRUE(sample_mesh_surface(m.vertices, m.triangles, 0, 1).empty());
}

TEST(SampleMeshSurface, AreaWeightedAndUniformInsideTriangles) {
  // Triangle 0: area 0.5 in z = 0; triangle 1: area 1.5 in z = 1; triangle 2: zero area.
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                       {3, 0, 1}, {0, 1, 1}, {5, 5, 5}, {6, 6, 6}};
  const std::vector<std::array<int, 3>> t{{0, 1, 2}, {3, 4, 5}, {6, 7, 7}};
  const std::size_t n = 40000;
  const auto points = sample_mesh_surface(v, t, n, 9);
  std::size_t on_first = 0;
  Eigen::Vector3d sum0 = Eigen::Vector3d::Zero(), sum1 = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    if (p.z() < 0.5) {
      EXPECT_EQ(p.z(), 0.0);  // all three vertices have z = 0: exact
      ++on_first;
      sum0 += p;
      EXPECT_GE(p.x(), 0.0);
      EXPECT_GE(p.y(), 0.0);
      EXPECT_LE(p.x() + p.y(), 1.0 + 1e-12);
    } else {
      ASSERT_NEAR(p.z(), 1.0, 1e-15);  // never on the degenerate triangle at z 5..6
      sum1 += p;
      EXPECT_LE(p.x() / 3.0 + p.y(), 1.0 + 1e-12);
    }
  }
  // P(first) = 0.5 / 2 = 0.25; binomial sigma 0.0022 for 40000 draws; 4.5 sigma = 0.01.
  EXPECT_NEAR(static_cast<double>(on_first) / n, 0.25, 0.01);
  // Uniform inside a triangle: the mean is its centroid (sigma about 0.0024 m here).
  const Eigen::Vector3d c0 = sum0 / static_cast<double>(on_first);
  const Eigen::Vector3d c1 = sum1 / static_cast<double>(n - on_first);
  EXPECT_LT((c0 - Eigen::Vector3d(1 / 3.0, 1 / 3.0, 0)).norm(), 0.01);
  EXPECT_LT((c1 - Eigen::Vector3d(1.0, 1 / 3.0, 1)).norm(), 0.02);
}

TEST(SampleMeshSurface, RejectsBadMeshes) {
  const std::vector<Eigen::Vector3d> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(sample_mesh_surface(v, {{0, 1, 3}}, 10, 1), std::invalid_argument);
  EXPECT_THROW(sample_mesh_surface(v, {{0, -1, 2}}, 10, 1), std::invalid_argument);
  EXPECT_THROW(sample_mesh_surface(v, {{0, 1, 1}}, 10, 1), std::invalid_argument);
  EXPECT_THROW(sample_mesh_surface(v, {}, 10, 1), std::invalid_argument);
}

}  // namespace cloud_registration_test
}  // namespace vtr
