// Registration of a reference model to a sensed point cloud (seed 003 Sec. 2.7 and Sec. 3: ICP
// "matching the reference point cloud to the sensed point cloud"; the pose of the reference model
// is the pose estimate), with Open3D's ICP and its Fast Global Registration on FPFH features
// (seed 002 Sec. 2.3.4.3 and 3.6), and deterministic area-weighted sampling of a mesh surface to
// build the reference cloud.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace vtr {

/// ICP settings (Open3D RegistrationICP / ICPConvergenceCriteria).
struct IcpParams {
  double max_correspondence_m = 0.5;  ///< pairs farther apart than this are ignored, metres
  int max_iterations = 60;            ///< ICP iterations at most
  double relative_fitness = 1e-7;     ///< stop when the fitness changes by less than this
  double relative_rmse = 1e-7;        ///< ... and the inlier RMS changes by less than this, metres
  bool point_to_plane = false;        ///< false: point-to-point (the seed's); true: point-to-plane
  int normal_neighbours = 20;         ///< point_to_plane: neighbours per sensed-point normal (KNN)
};

/// Outcome of one registration.
struct IcpResult {
  /// Pose of the reference frame R in the sensed frame S: p_S = X_SR * p_R maps reference points
  /// onto the sensed cloud (the pose estimate of the object in the sensor frame).
  Eigen::Isometry3d X_SR = Eigen::Isometry3d::Identity();
  double rms_m = 0.0;    ///< RMS distance of the final correspondences, metres
  double fitness = 0.0;  ///< correspondences / points of the first cloud (reference_R), 0..1
  std::size_t correspondences = 0;  ///< points of the first cloud with a partner within range
};

/// Seed 003 Sec. 2.7: ICP of the reference cloud (frame R) onto the sensed cloud (frame S),
/// starting from X_SR_initial (the seed starts from the tanker's orientation to avoid local
/// minima). Deterministic: the same inputs give bit-identical results (Open3D's OpenMP regions
/// run with one thread on the calling thread for the duration of the call). An empty reference
/// or sensed cloud returns X_SR_initial with no correspondences. Throws std::invalid_argument
/// when max_correspondence_m <= 0 or max_iterations < 0.
IcpResult register_reference_to_sensed(const std::vector<Eigen::Vector3d>& reference_R,
                                       const std::vector<Eigen::Vector3d>& sensed_S,
                                       const Eigen::Isometry3d& X_SR_initial,
                                       const IcpParams& params);

/// Fast Global Registration settings (seed 002 Sec. 3.6: the FGR authors' defaults, which the seed
/// used, and the voxel : normal radius : feature radius ratio 1 : 2 : 5 at a 0.2 m voxel).
struct FgrParams {
  double normal_radius_m = 0.4;       ///< neighbourhood radius of the normals FPFH needs, metres
  double feature_radius_m = 1.0;      ///< FPFH feature radius, metres
  int max_neighbours = 100;           ///< neighbours at most per normal / feature search
  double division_factor = 1.4;       ///< graduated non-convexity: mu divided by this (div_factor)
  bool use_absolute_scale = false;    ///< false: distances relative to the clouds' size
  double max_correspondence = 0.025;  ///< max_corr_dist (relative unless use_absolute_scale);
                                      ///< also, in metres, the inlier distance of the result
  int iteration_number = 64;          ///< optimisation iterations
  double tuple_scale = 0.95;          ///< tuple test: edge-length similarity
  int tuple_max_count = 1000;         ///< tuple test: tuples at most
  /// Fewer tuple-tested correspondences than this and Open3D does not optimise (it returns the
  /// clouds' centroid offset): vtr reports that as "no registration". Open3D's own limit is 10.
  std::size_t min_correspondences = 10;
  std::uint64_t seed = 1;  ///< Open3D's random generator (the tuple test draws triples)
};

/// Outcome of one Fast Global Registration.
struct FgrResult {
  bool registered = false;  ///< false: too few feature correspondences survived the tuple test
  Eigen::Isometry3d X_SR = Eigen::Isometry3d::Identity();  ///< as IcpResult::X_SR
  double rms_m = 0.0;    ///< RMS of the result's inlier pairs (within max_correspondence m)
  double fitness = 0.0;  ///< inlier pairs / reference points, 0..1
  std::size_t correspondences = 0;  ///< reference points with a sensed point within
                                    ///< max_correspondence metres after the transform
};

/// A fixed cloud prepared once for many registrations against it (a receiver's reference
/// model): its points, with normals when point-to-plane ICP or FGR needs them, and FPFH features
/// for FGR. Copies share the prepared data (it is immutable).
class PreparedCloud {
 public:
  /// Points only (metres): enough for point-to-point ICP.
  explicit PreparedCloud(std::vector<Eigen::Vector3d> points);
  /// With each point's normal fitted to its `normal_neighbours` nearest points (Open3D KNN), as
  /// point-to-plane ICP's target needs. Throws std::invalid_argument when normal_neighbours < 3.
  static PreparedCloud with_knn_normals(std::vector<Eigen::Vector3d> points, int normal_neighbours);
  /// With normals within params.normal_radius_m and FPFH features within
  /// params.feature_radius_m (at most params.max_neighbours each), as register_fgr needs. Throws
  /// std::invalid_argument on non-positive radii or max_neighbours < 3.
  static PreparedCloud with_fpfh(std::vector<Eigen::Vector3d> points, const FgrParams& params);

  /// The points, metres.
  const std::vector<Eigen::Vector3d>& points() const;
  /// True when normals were fitted (with_knn_normals or with_fpfh).
  bool has_normals() const;
  /// True when FPFH features were computed (with_fpfh).
  bool has_features() const;

  struct Data;  ///< Open3D's cloud and features (defined in the .cc)
  /// The prepared data, for the registration functions.
  const Data& data() const { return *data_; }

 private:
  explicit PreparedCloud(std::shared_ptr<const Data> data);
  std::shared_ptr<const Data> data_;
};

/// ICP of `source_S` onto the prepared `target_T` from X_TS_initial: IcpResult::X_SR is then the
/// pose X_TS that maps source points onto the target (p_T = X_TS p_S), correspondences count
/// source points. Point-to-plane uses the target's normals (throws std::invalid_argument when it
/// has none). Deterministic (one OpenMP thread). An empty cloud returns X_TS_initial with no
/// correspondences. Throws std::invalid_argument when max_correspondence_m <= 0 or
/// max_iterations < 0.
IcpResult register_icp(const std::vector<Eigen::Vector3d>& source_S, const PreparedCloud& target_T,
                       const Eigen::Isometry3d& X_TS_initial, const IcpParams& params);

/// register_fgr with the reference's normals and features prepared once (PreparedCloud::with_fpfh
/// at the same radii; throws std::invalid_argument when it has no features).
FgrResult register_fgr(const PreparedCloud& reference_R,
                       const std::vector<Eigen::Vector3d>& sensed_S, const FgrParams& params);

/// Seed 002 Sec. 2.3.4.3: FPFH features on both clouds (normals within normal_radius_m, features
/// within feature_radius_m), then Open3D's Fast Global Registration of the reference (frame R)
/// onto the sensed cloud (frame S). No initial pose: FGR is global. Deterministic (one OpenMP
/// thread, Open3D's generator seeded with `seed`). Fewer than 3 points in either cloud, or feature
/// matching that leaves Open3D too few correspondences to run (it throws on a single one): not
/// registered. Throws std::invalid_argument on non-positive radii, factors or counts.
FgrResult register_fgr(const std::vector<Eigen::Vector3d>& reference_R,
                       const std::vector<Eigen::Vector3d>& sensed_S, const FgrParams& params);

/// `count` points drawn uniformly over the surface of a triangle mesh (metres, the vertices'
/// frame): a triangle is chosen with probability proportional to its area, then a point
/// uniformly inside it. Deterministic for a seed (std::mt19937_64 and bit-level conversion to
/// doubles, so the result does not depend on the standard library's distributions). Triangles
/// index `vertices`; zero-area triangles are never chosen. Throws std::invalid_argument on an
/// out-of-range index, or when count > 0 and the mesh has no area.
std::vector<Eigen::Vector3d> sample_mesh_surface(const std::vector<Eigen::Vector3d>& vertices,
                                                 const std::vector<std::array<int, 3>>& triangles,
                                                 std::size_t count, std::uint64_t seed);

}  // namespace vtr
