// Seed 002's registration chain (median blur, box, voxels, ICP / FGR, Algorithm 1) on flash-LiDAR
// frames ray-cast by brute force against a known receiver-like mesh: the poses recovered against
// the pose the frames were cast from, the dynamic box against the static one, and "no
// registration" when the box holds nothing.
#include "perception/receiver_registration.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "perception/cloud_filters.h"
#include "perception/range_median_filter.h"
#include "perception/registration_mse.h"

namespace vtr {
namespace receiver_registration_test {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// Adds an axis-aligned box (centre, half sides) as 12 outward triangles.
void add_box(Mesh& m, const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(c + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                             (i & 4) ? h.z() : -h.z()));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.push_back({base + f[0], base + f[1], base + f[2]});
    m.triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

// A receiver-like body (metres, body frame x forward, y left, z up): a fuselage, a wing offset
// forward, and a fin on one side of the top, so that no symmetry leaves a pose ambiguous.
Mesh receiver_mesh() {
  Mesh m;
  add_box(m, {0.0, 0.0, 0.0}, {2.5, 0.5, 0.5});
  add_box(m, {0.6, 0.0, -0.3}, {0.6, 3.0, 0.08});
  add_box(m, {-2.0, 0.25, 0.9}, {0.4, 0.06, 0.45});
  return m;
}

// Nearest ray parameter of the mesh moved by X_SR along the ray from the origin (Moller-Trumbore
// over every triangle); infinity when the ray misses.
double cast(const Mesh& m, const Eigen::Isometry3d& X_SR, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = X_SR * m.vertices[t[0]], b = X_SR * m.vertices[t[1]],
                          c = X_SR * m.vertices[t[2]];
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d s = -a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double r = e2.dot(q) / det;
    if (r > 1e-9 && r < best) best = r;
  }
  return best;
}

// An ideal equiangular frame of the mesh at X_SR (every hit a valid return).
FlashLidarFrame cast_frame(const Mesh& m, const Eigen::Isometry3d& X_SR, int width, int height,
                           double fov_h_rad) {
  FlashLidarFrame f;
  f.width = width;
  f.height = height;
  f.fov_horizontal_rad = fov_h_rad;
  f.fov_vertical_rad = fov_h_rad * height / width;
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const Eigen::Vector3d d =
          lidar_pixel_direction(row, col, width, height, f.fov_horizontal_rad, f.fov_vertical_rad,
                                LidarProjection::kEquiangular);
      const double r = cast(m, X_SR, d);
      f.range_m.push_back(std::isfinite(r) ? static_cast<float>(r)
                                           : std::numeric_limits<float>::quiet_NaN());
      f.flags.push_back(std::isfinite(r) ? kLidarValid : 0);
    }
  f.intensity_counts.assign(f.size(), 100);
  return f;
}

constexpr std::size_t kReferencePoints = 20000;

// Dense surface points of the mesh in its body frame: the reference.
std::vector<Eigen::Vector3d> reference() {
  const Mesh m = receiver_mesh();
  return sample_mesh_surface(m.vertices, m.triangles, kReferencePoints, 7);
}

double mesh_area_m2(const Mesh& m) {
  double area = 0.0;
  for (const auto& t : m.triangles)
    area += 0.5 *
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  return area;
}

// The receiver 12 m ahead of the sensor, turned so that its top, left side and nose face it.
Eigen::Isometry3d true_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-1.9, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.2, -0.1, 12.0);
  return X;
}

// The pose displaced by (dx, dy, dz) metres and turned by angle_rad about a skew axis.
Eigen::Isometry3d offset(const Eigen::Isometry3d& X, const Eigen::Vector3d& shift,
                         double angle_rad) {
  Eigen::Isometry3d Y = X;
  Y.translation() += shift;
  Y.linear() = Eigen::AngleAxisd(angle_rad, Eigen::Vector3d(1, 2, 3).normalized()) * X.linear();
  return Y;
}

double rotation_error_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

ReceiverRegistrationParams chain_params() {
  ReceiverRegistrationParams p;
  p.median_kernel = 0;
  p.projection = LidarProjection::kEquiangular;
  p.box_half_extent_m = {4.0, 4.0, 4.0};
  p.voxel_m = 0.05;
  p.icp.max_correspondence_m = 1.0;
  p.icp.max_iterations = 100;
  p.fine_correspondence_m = 0.1;
  return p;
}

TEST(ReceiverRegistration, MethodNamesRoundTrip) {
  for (const std::string& name : registration_method_names())
    EXPECT_STREQ(registration_method_name(*registration_method_from_name(name)), name.c_str());
  EXPECT_FALSE(registration_method_from_name("pcl_icp").has_value());
}

TEST(ReceiverRegistration, BothIcpMethodsRecoverTheCastPose) {
  const Mesh mesh = receiver_mesh();
  const Eigen::Isometry3d X_true = true_pose();
  const FlashLidarFrame frame = cast_frame(mesh, X_true, 160, 120, 0.5);
  // Navigation's guess: 0.3 m and 3 degrees off.
  const Eigen::Isometry3d X_expected = offset(X_true, {0.2, -0.15, 0.15}, 3.0 * M_PI / 180.0);
  for (const RegistrationMethod method :
       {RegistrationMethod::kIcpPointToPoint, RegistrationMethod::kIcpPointToPlane}) {
    SCOPED_TRACE(registration_method_name(method));
    ReceiverRegistration chain(method, chain_params(), reference());
    const ReceiverRegistrationResult r = chain.register_frame(frame, X_expected);
    ASSERT_TRUE(r.registered);
    EXPECT_GT(r.cloud_points, 3000u);
    EXPECT_EQ(r.boxed_points, r.cloud_points);  // the whole view lies inside the 8 m box
    // Noise-free returns on the mesh: the cast pose within 5 mm and 0.1 degree (the voxel means
    // sit on the faces except along the edges; the reference is sampled, not exact).
    EXPECT_LT((r.X_SR.translation() - X_true.translation()).norm(), 0.005);
    EXPECT_LT(rotation_error_deg(r.X_SR, X_true), 0.1);
    // Algorithm 1 at the result is the library's MSE of the voxels registered.
    EXPECT_DOUBLE_EQ(r.mse_m2, registration_mse_m2(reference(), r.sensed_S, r.X_SR));
    // A perfect registration leaves the mean squared distance to the nearest of N points spread
    // uniformly over area A: 1 / (pi N / A) for a planar Poisson sample (the edges aside).
    EXPECT_NEAR(r.mse_m2, 1.0 / (M_PI * kReferencePoints / mesh_area_m2(mesh)),
                0.15 / (M_PI * kReferencePoints / mesh_area_m2(mesh)));
    ASSERT_TRUE(chain.last_estimate().has_value());
  }
}

TEST(ReceiverRegistration, AnEmptyBoxIsNoRegistrationAndKeepsTheTrack) {
  const Mesh mesh = receiver_mesh();
  const FlashLidarFrame frame = cast_frame(mesh, true_pose(), 64, 48, 0.5);
  ReceiverRegistration chain(RegistrationMethod::kIcpPointToPoint, chain_params(), reference());
  // Expected 20 m to the side: the 8 m box holds no return.
  const Eigen::Isometry3d X_expected = offset(true_pose(), {20.0, 0.0, 0.0}, 0.0);
  const ReceiverRegistrationResult r = chain.register_frame(frame, X_expected);
  EXPECT_FALSE(r.registered);
  EXPECT_EQ(r.boxed_points, 0u);
  EXPECT_TRUE(r.sensed_S.empty());
  EXPECT_TRUE(std::isnan(r.mse_m2));
  EXPECT_TRUE(r.X_SR.isApprox(X_expected));  // the seed pose is reported
  EXPECT_FALSE(chain.last_estimate().has_value());
}

TEST(ReceiverRegistration, TheDynamicBoxFollowsWhereTheStaticBoxLosesTheReceiver) {
  const Mesh mesh = receiver_mesh();
  ReceiverRegistrationParams p = chain_params();
  p.box_half_extent_m = {3.5, 3.5, 3.5};
  ReceiverRegistrationParams fixed = p;
  fixed.follow_estimate = false;
  ReceiverRegistration dynamic(RegistrationMethod::kIcpPointToPoint, p, reference());
  ReceiverRegistration stationary(RegistrationMethod::kIcpPointToPoint, fixed, reference());
  const Eigen::Isometry3d X_start = true_pose();
  ReceiverRegistrationResult last_dynamic, last_static;
  // The receiver backs away 0.6 m per frame along the line of sight; navigation keeps
  // expecting it where it started.
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Isometry3d X_true = offset(X_start, {0.0, 0.0, 0.6 * k}, 0.0);
    const FlashLidarFrame frame = cast_frame(mesh, X_true, 96, 72, 0.5);
    last_dynamic = dynamic.register_frame(frame, X_start);
    last_static = stationary.register_frame(frame, X_start);
    ASSERT_TRUE(last_dynamic.registered) << "frame " << k;
    EXPECT_LT((last_dynamic.X_SR.translation() - X_true.translation()).norm(), 0.01)
        << "frame " << k;
  }
  // 6 m away the static box (3.5 m half sides around the start) holds only the receiver's near
  // end: its registration, if any, is far off; the dynamic one is on the receiver.
  const Eigen::Vector3d p_true = offset(X_start, {0.0, 0.0, 6.0}, 0.0).translation();
  EXPECT_LT(last_static.boxed_points, last_dynamic.boxed_points / 2);
  EXPECT_TRUE(!last_static.registered || (last_static.X_SR.translation() - p_true).norm() > 0.1);
}

// FGR's accuracy on a known transform is cloud_registration_test's; here the chain must hand
// FGR the voxel clouds with the seed's 1 : 2 : 5 radii and report its result unchanged.
TEST(ReceiverRegistration, FgrIsOpen3dFgrOnTheVoxelCloudsWithTheOneTwoFiveRadii) {
  const Mesh mesh = receiver_mesh();
  const Eigen::Isometry3d X_true = true_pose();
  const FlashLidarFrame frame = cast_frame(mesh, X_true, 200, 150, 0.5);
  ReceiverRegistrationParams p = chain_params();
  p.voxel_m = 0.05;
  ReceiverRegistration chain(RegistrationMethod::kFgr, p, reference());
  const ReceiverRegistrationResult r = chain.register_frame(frame, X_true);
  ASSERT_FALSE(r.sensed_S.empty());
  FgrParams direct = p.fgr;
  direct.normal_radius_m = 0.1;
  direct.feature_radius_m = 0.25;
  const std::vector<Eigen::Vector3d> voxel_reference = voxel_downsample(reference(), 0.05);
  EXPECT_EQ(chain.voxel_reference(), voxel_reference);
  const FgrResult expected = register_fgr(voxel_reference, r.sensed_S, direct);
  EXPECT_EQ(r.registered, expected.registered);
  EXPECT_EQ(r.correspondences, expected.correspondences);
  if (expected.registered) {
    EXPECT_TRUE(r.X_SR.matrix() == expected.X_SR.matrix());
  }
  EXPECT_DOUBLE_EQ(r.mse_m2, registration_mse_m2(reference(), r.sensed_S, r.X_SR));
}

// A pipeline builds the frame's cloud once for every method: registering that cloud is
// registering the frame, to the bit.
TEST(ReceiverRegistration, RegisteringTheSharedCloudIsRegisteringTheFrame) {
  const Mesh mesh = receiver_mesh();
  const FlashLidarFrame frame = cast_frame(mesh, true_pose(), 96, 72, 0.5);
  ReceiverRegistrationParams p = chain_params();
  p.median_kernel = 3;
  const Eigen::Isometry3d X_expected = offset(true_pose(), {0.2, -0.1, 0.1}, 0.02);
  ReceiverRegistration by_frame(RegistrationMethod::kIcpPointToPlane, p, reference());
  ReceiverRegistration by_cloud(RegistrationMethod::kIcpPointToPlane, p, reference());
  const std::vector<Eigen::Vector3d> cloud = receiver_frame_cloud(frame, 3, p.projection);
  EXPECT_EQ(cloud, lidar_frame_to_points(median_blur_range(frame, 3), p.projection));
  const ReceiverRegistrationResult a = by_frame.register_frame(frame, X_expected);
  const ReceiverRegistrationResult b = by_cloud.register_cloud(cloud, X_expected);
  ASSERT_TRUE(a.registered);
  EXPECT_TRUE(a.X_SR.matrix() == b.X_SR.matrix());
  EXPECT_EQ(a.sensed_S, b.sensed_S);
  EXPECT_EQ(a.cloud_points, cloud.size());
  EXPECT_EQ(a.correspondences, b.correspondences);
}

TEST(ReceiverRegistration, RejectsBadSettings) {
  ReceiverRegistrationParams p = chain_params();
  p.median_kernel = 4;
  EXPECT_THROW(ReceiverRegistration(RegistrationMethod::kFgr, p, reference()),
               std::invalid_argument);
  EXPECT_THROW(ReceiverRegistration(RegistrationMethod::kFgr, chain_params(), {}),
               std::invalid_argument);
  p = chain_params();
  p.voxel_m = 0.0;
  EXPECT_THROW(ReceiverRegistration(RegistrationMethod::kFgr, p, reference()),
               std::invalid_argument);
}

}  // namespace receiver_registration_test
}  // namespace vtr
