#include "apps/calibration_images_command.h"

#include <unistd.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/progress_bar.h"
#include "apps/scenario_source.h"
#include "engine/atomic_file.h"
#include "engine/did_you_mean.h"
#include "engine/input_error.h"
#include "engine/motion.h"
#include "engine/number_format.h"
#include "engine/random_stream.h"
#include "engine/render/range_renderer.h"
#include "engine/rotation.h"
#include "engine/runner.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "models/checkerboard.h"
#include "sensors/camera_distortion.h"
#include "sensors/camera_params.h"
#include "sensors/sensor_mount.h"

namespace vtr {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = 0.017453292519943295;
constexpr int kMaxDrawsPerView = 20000;    // pose draws before a view is given up
constexpr double kMaxTiltDeg = 40.0;       // about the camera's x and y axes
constexpr double kMaxTurnDeg = 10.0;       // about the board's normal
constexpr double kMinFill = 0.35;          // board span / image span at the farthest distance
constexpr double kMaxFill = 0.9;           // (board + baseline) span / image span at the nearest
constexpr double kMaxObliquityDeg = 75.0;  // angle between the board normal and a line of sight

// The camera (pair) as OpenCV sees it, and where the left optical frame L sits in the world.
struct CameraGeometry {
  int width = 0, height = 0;
  bool stereo = false;
  cv::Mat K[2], D[2];                     // intrinsics and distortion of left, right
  cv::Mat rvec[2], tvec[2];               // L -> camera (identity for the left)
  Eigen::Vector3d centre_L[2];            // optical centres in L, metres
  Eigen::Isometry3d X_WL;                 // left optical frame in the world
  double undistorted_radius_limit = 0.0;  // largest normalised radius inside the image
  double near_m = 0.1;
};

cv::Mat eigen_to_cv(const Eigen::Matrix3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

// Fills rvec/tvec/centres/undistorted limit from K, D, R, T (R, T: p_R = R p_L + T).
void finish_geometry(CameraGeometry& g, const cv::Mat& R, const cv::Mat& T) {
  g.rvec[0] = cv::Mat::zeros(3, 1, CV_64F);
  g.tvec[0] = cv::Mat::zeros(3, 1, CV_64F);
  g.centre_L[0] = Eigen::Vector3d::Zero();
  g.centre_L[1] = Eigen::Vector3d::Zero();
  if (g.stereo) {
    cv::Rodrigues(R, g.rvec[1]);
    g.tvec[1] = T.reshape(1, 3).clone();
    const cv::Mat c = -R.t() * g.tvec[1];
    g.centre_L[1] = Eigen::Vector3d(c.at<double>(0), c.at<double>(1), c.at<double>(2));
  }
  // Beyond the image corners' own (undistorted) radius a strong lens model folds back.
  const std::vector<cv::Point2d> corners = {
      {-0.5, -0.5}, {g.width - 0.5, -0.5}, {g.width - 0.5, g.height - 0.5}, {-0.5, g.height - 0.5}};
  g.undistorted_radius_limit = 0.0;
  for (int which = 0; which < (g.stereo ? 2 : 1); ++which) {
    std::vector<cv::Point2d> normalised;
    cv::undistortPoints(corners, normalised, g.K[which], g.D[which]);
    for (const auto& p : normalised)
      g.undistorted_radius_limit = std::max(g.undistorted_radius_limit, std::hypot(p.x, p.y));
  }
}

// Pixels of points given in L, through camera `which` with its distortion (cv::projectPoints).
std::vector<cv::Point2d> project(const CameraGeometry& g, int which,
                                 const std::vector<Eigen::Vector3d>& p_L) {
  std::vector<cv::Point3d> object;
  object.reserve(p_L.size());
  for (const auto& p : p_L) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(object, g.rvec[which], g.tvec[which], g.K[which], g.D[which], pixels);
  return pixels;
}

// Points in camera `which`'s optical frame.
Eigen::Vector3d in_camera(const CameraGeometry& g, int which, const Eigen::Vector3d& p_L) {
  if (which == 0) return p_L;
  cv::Mat R;
  cv::Rodrigues(g.rvec[1], R);
  Eigen::Matrix3d Re;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Re(r, c) = R.at<double>(r, c);
  const Eigen::Vector3d t(g.tvec[1].at<double>(0), g.tvec[1].at<double>(1),
                          g.tvec[1].at<double>(2));
  return Re * p_L + t;
}

bool inside(const cv::Point2d& p, const CameraGeometry& g, double margin_px) {
  return p.x >= margin_px - 0.5 && p.x <= g.width - 0.5 - margin_px && p.y >= margin_px - 0.5 &&
         p.y <= g.height - 0.5 - margin_px;
}

// True when the board at X_LB shows every inner corner inside both images with the margin, its
// whole outline inside them with half the margin, and faces both cameras.
bool acceptable(const CameraGeometry& g, const CheckerboardParams& board,
                const Eigen::Isometry3d& X_LB, const WorldSpec& bounds) {
  const Eigen::Vector3d p_WB = g.X_WL * X_LB.translation();
  if ((p_WB.array() < bounds.bounds_min_m.array()).any() ||
      (p_WB.array() > bounds.bounds_max_m.array()).any())
    return false;
  std::vector<Eigen::Vector3d> corners_L, outline_L;
  for (const auto& p : checkerboard_corners_B(board)) corners_L.push_back(X_LB * p);
  const auto outline = checkerboard_outline_B(board);
  for (int e = 0; e < 4; ++e) {
    for (int k = 0; k < 8; ++k) {
      const double f = k / 8.0;
      outline_L.push_back(X_LB * ((1 - f) * outline[e] + f * outline[(e + 1) % 4]));
    }
  }
  const double margin = std::max(8.0, 0.02 * g.width);
  const Eigen::Vector3d normal_L = -X_LB.linear().col(0);  // the pattern faces -x_B
  for (int which = 0; which < (g.stereo ? 2 : 1); ++which) {
    const Eigen::Vector3d to_camera = (g.centre_L[which] - X_LB.translation()).normalized();
    if (normal_L.dot(to_camera) < std::cos(kMaxObliquityDeg * kDegToRad)) return false;
    for (const auto* points : {&corners_L, &outline_L}) {
      for (const auto& p : *points) {
        const Eigen::Vector3d c = in_camera(g, which, p);
        if (c.z() < 2 * g.near_m) return false;
        if (std::hypot(c.x() / c.z(), c.y() / c.z()) > g.undistorted_radius_limit) return false;
      }
    }
    for (const auto& px : project(g, which, corners_L))
      if (!inside(px, g, margin)) return false;
    for (const auto& px : project(g, which, outline_L))
      if (!inside(px, g, 0.5 * margin)) return false;
  }
  return true;
}

// Poses of the board in L, one per view (see the header for the distribution).
std::vector<Eigen::Isometry3d> draw_board_poses(const CameraGeometry& g,
                                                const CheckerboardParams& board,
                                                std::uint64_t views, std::uint64_t seed,
                                                const WorldSpec& bounds,
                                                const std::string& board_name,
                                                const std::string& scenario_file) {
  RandomStream rng(seed, "calibration/views");
  const double fx = g.K[0].at<double>(0, 0), fy = g.K[0].at<double>(1, 1);
  const double cx = g.K[0].at<double>(0, 2), cy = g.K[0].at<double>(1, 2);
  const double board_w = board.squares[0] * board.square_m + 2 * board.border_m;
  const double board_h = board.squares[1] * board.square_m + 2 * board.border_m;
  const double baseline = g.centre_L[1].norm();
  // Nearest: the board with the baseline added spans kMaxFill of the image (a pair: the part both
  // cameras see); farthest: the board alone spans kMinFill of it.
  const double near_m =
      std::max(fx * (board_w + baseline) / g.width, fy * board_h / g.height) / kMaxFill;
  const double far_m =
      std::max(near_m, std::max(fx * board_w / g.width, fy * board_h / g.height) / kMinFill);
  // Board frame facing the camera upright: x_B along the optical z, y_B = -x_L, z_B = -y_L.
  Eigen::Matrix3d R_LB0;
  R_LB0.col(0) = Eigen::Vector3d::UnitZ();
  R_LB0.col(1) = -Eigen::Vector3d::UnitX();
  R_LB0.col(2) = -Eigen::Vector3d::UnitY();
  const Eigen::Vector3d middle_L = 0.5 * (g.centre_L[0] + g.centre_L[1]);
  std::vector<Eigen::Isometry3d> poses;
  for (std::uint64_t k = 0; k < views; ++k) {
    const int cell = static_cast<int>(k % 9);
    const double cell_u = cell % 3, cell_v = cell / 3;
    bool placed = false;
    for (int attempt = 0; attempt < kMaxDrawsPerView && !placed; ++attempt) {
      const double depth = rng.uniform(near_m, far_m);
      const double u = (cell_u + rng.uniform()) * g.width / 3.0 - 0.5;
      const double v = (cell_v + rng.uniform()) * g.height / 3.0 - 0.5;
      const double tilt_x = rng.uniform(-kMaxTiltDeg, kMaxTiltDeg) * kDegToRad;
      const double tilt_y = rng.uniform(-kMaxTiltDeg, kMaxTiltDeg) * kDegToRad;
      const double turn = rng.uniform(-kMaxTurnDeg, kMaxTurnDeg) * kDegToRad;
      Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
      X_LB.linear() = (Eigen::AngleAxisd(tilt_x, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(tilt_y, Eigen::Vector3d::UnitY()))
                          .toRotationMatrix() *
                      R_LB0 * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitX()).toRotationMatrix();
      X_LB.translation() = middle_L + Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0) * depth;
      if (acceptable(g, board, X_LB, bounds)) {
        poses.push_back(X_LB);
        placed = true;
      }
    }
    if (!placed) {
      SourceLocation loc;
      loc.file = scenario_file;
      throw InputError(loc, "entities." + board_name + ".params",
                       "the checkerboard cannot be placed with all of it inside " +
                           std::string(g.stereo ? "both images" : "the image") +
                           " and its centre inside the world bounds in image cell " +
                           std::to_string(cell) + " of a 3 x 3 grid (view " + std::to_string(k) +
                           "); make it smaller or the field of view wider");
    }
  }
  return poses;
}

// Roll, pitch, yaw in degrees of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rpy_deg_of(const Eigen::Matrix3d& R) {
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(rad_to_deg(roll), rad_to_deg(pitch), rad_to_deg(yaw));
}

std::string camera_names(const Scenario& s) {
  std::string out;
  for (const SensorSpec& spec : s.sensors)
    if (spec.params.holds<CameraParams>()) out += (out.empty() ? "" : ", ") + spec.name;
  return out.empty() ? "(none)" : out;
}

cv::Mat read_mat(const cv::FileStorage& fs, const char* key) {
  cv::Mat m;
  fs[key] >> m;
  if (m.empty()) throw std::runtime_error(std::string("calibration.yaml has no ") + key);
  m.convertTo(m, CV_64F);
  return m;
}

}  // namespace

int calibration_images_command(const CalibrationImagesCommand& c, const std::atomic<bool>& stop) {
  if (c.views == 0 || c.views > kMaxCalibrationViews)
    throw_option_error("--views",
                       "expected a whole number from 1 to " + std::to_string(kMaxCalibrationViews));
  if (c.sensor.empty()) throw_option_error("--sensor", "name the camera to render with");
  if (c.out_dir.empty()) throw_option_error("--out", "name the output directory");
  std::error_code ec;
  if (fs::exists(c.out_dir, ec) &&
      (!fs::is_directory(c.out_dir, ec) || !fs::is_empty(c.out_dir, ec)))
    throw_option_error("--out", c.out_dir + " already holds files; give a new or empty directory");
  const Extensions extensions = builtin_extensions();
  ScenarioOverrides overrides;
  overrides.set = c.set;
  overrides.seed = c.seed;
  const Scenario base = load_named_scenario(c.scenario, overrides, extensions);
  const std::string scenario_file = c.scenario.empty() ? "(default scenario)" : c.scenario;

  // The camera.
  const SensorSpec* camera = nullptr;
  std::vector<std::string> sensor_names;
  for (const SensorSpec& spec : base.sensors) {
    sensor_names.push_back(spec.name);
    if (spec.name == c.sensor) camera = &spec;
  }
  if (camera == nullptr)
    throw_option_error("--sensor", "the scenario has no sensor named '" + c.sensor + "'" +
                                       did_you_mean(c.sensor, sensor_names) +
                                       "; its cameras: " + camera_names(base));
  if (!camera->params.holds<CameraParams>())
    throw_option_error("--sensor",
                       "sensor '" + c.sensor + "' is a " + camera->type +
                           ", not a camera; the scenario's cameras: " + camera_names(base));
  const CameraParams& cam = camera->params.get<CameraParams>();

  // The checkerboard.
  std::vector<std::size_t> boards;
  for (std::size_t i = 0; i < base.entities.size(); ++i)
    if (base.entities[i].model == "checkerboard") boards.push_back(i);
  if (boards.size() != 1) {
    SourceLocation loc;
    loc.file = scenario_file;
    throw InputError(loc, "entities",
                     "calibration-images needs exactly one entity with model: checkerboard, "
                     "found " +
                         std::to_string(boards.size()));
  }
  const EntitySpec& board_entity = base.entities[boards[0]];
  const CheckerboardParams& board = board_entity.params.get<CheckerboardParams>();

  // Where the camera is: its mount body must stay put.
  CameraGeometry g;
  {
    World world(base.physics);
    spawn_entities(base, extensions, world);
    const auto body = world.find_body(cam.mount_entity);
    if (!body)
      throw_option_error("--sensor", "camera '" + c.sensor + "' rides on '" + cam.mount_entity +
                                         "', which is not a body of the world (model parts are "
                                         "named ENTITY/PART)");
    if (world.body_kind(*body) != BodyKind::kStatic)
      throw_option_error("--sensor", "camera '" + c.sensor + "' rides on '" + cam.mount_entity +
                                         "', which moves; calibration-images needs a camera on a "
                                         "static body (mass_kg 0, no motion)");
    SensorMount mount;
    mount.p_BM_m = cam.mount_xyz_m;
    mount.R_BM = quaternion_from_rpy_deg(cam.mount_rpy_deg);
    g.X_WL = optical_pose_in_world(world.state(*body).pose(), mount);
  }
  g.width = cam.width;
  g.height = cam.height;
  g.stereo = cam.stereo.enabled;
  g.near_m = cam.near_m;
  // The calibration the camera writes (CameraSensor): K from the field of view, its distortion,
  // the right camera +baseline along the left's optical x.
  const PinholeCamera pinhole =
      pinhole_from_fov(cam.width, cam.height, cam.fov_horizontal_deg * kDegToRad);
  g.K[0] = g.K[1] = eigen_to_cv(opencv_camera_matrix(pinhole));
  g.D[0] = g.D[1] = cv::Mat(1, 5, CV_64F, const_cast<double*>(cam.distortion.data())).clone();
  finish_geometry(g, cv::Mat::eye(3, 3, CV_64F),
                  (cv::Mat_<double>(3, 1) << -cam.stereo.baseline_m, 0.0, 0.0));

  const std::vector<Eigen::Isometry3d> X_LB =
      draw_board_poses(g, board, c.views, base.seed, base.world, board_entity.name, scenario_file);

  // One run: the board holds view k's pose around the camera's k-th frame (and its right image).
  const double dt_s = base.physics.dt_s;
  const std::int64_t stride = std::max<std::int64_t>(1, std::llround(1.0 / (cam.rate_hz * dt_s)));
  const std::int64_t skew_steps =
      cam.stereo.enabled ? std::llround(cam.stereo.trigger_skew_s / dt_s) : 0;
  const double period_s = static_cast<double>(stride) * dt_s;
  const double skew_s = static_cast<double>(skew_steps) * dt_s;
  const double lead_s = 0.25 * (period_s - skew_s);
  Scenario run = base;
  EntitySpec& moving_board = run.entities[boards[0]];
  MotionSpec motion;
  std::vector<Eigen::Isometry3d> X_WB(X_LB.size());
  for (std::size_t k = 0; k < X_LB.size(); ++k) {
    const Eigen::Isometry3d pose = g.X_WL * X_LB[k];
    WaypointSpec w;
    w.xyz_m = pose.translation();
    w.rpy_deg = rpy_deg_of(pose.linear());
    const double t_k = static_cast<double>(k) * period_s;
    w.t_s = k == 0 ? 0.0 : t_k - lead_s;
    motion.waypoints.push_back(w);
    w.t_s = t_k + skew_s + lead_s;
    motion.waypoints.push_back(w);
  }
  moving_board.motion = motion;
  // The true pose at each capture, as the world evaluates it (the waypoints hold rounded angles).
  const KinematicTrajectory trajectory(motion, moving_board.pose);
  for (std::size_t k = 0; k < X_LB.size(); ++k) {
    const KinematicState state = trajectory.evaluate(static_cast<double>(k) * period_s);
    X_WB[k] = Eigen::Isometry3d::Identity();
    X_WB[k].linear() = state.q_WB.normalized().toRotationMatrix();
    X_WB[k].translation() = state.p_W_m;
  }
  CameraParams recorded = cam;
  recorded.record = true;
  recorded.record_every = 1;
  SensorSpec camera_spec = *camera;
  camera_spec.params = ParamSet::of(recorded);
  run.sensors = {camera_spec};
  run.pipelines.clear();
  run.record.overlay = false;
  run.duration_s =
      static_cast<double>((static_cast<std::int64_t>(c.views) - 1) * stride + skew_steps) * dt_s;

  fs::create_directories(c.out_dir);
  const std::string scratch = c.out_dir + "/.calibration-run";
  std::cerr << "vtr calibration-images: " << c.views << " view(s) of '" << board_entity.name
            << "' with camera '" << c.sensor << "'" << std::endl;
  RunOptions options;
  options.run_dir = scratch;
  options.stop = &stop;
  if (isatty(STDERR_FILENO)) {
    options.progress = [](std::int64_t step, std::int64_t total, bool last) {
      std::cerr << progress_bar_text(step, total, last) << std::flush;
    };
  }
  const RunSummary summary = run_scenario(run, extensions, options);
  if (summary.outcome == "interrupted") {
    std::cerr << "vtr calibration-images: " << summary.message << "; nothing written" << std::endl;
    fs::remove_all(scratch, ec);
    return 130;
  }
  const auto frames_it = summary.frames.find(c.sensor);
  const std::uint64_t frames =
      frames_it == summary.frames.end() ? 0 : frames_it->get<std::uint64_t>();
  if (summary.outcome != "ok" || frames != c.views) {
    std::cerr << "vtr calibration-images: the run failed (" << frames << " of " << c.views
              << " frames): " << summary.message << "; its files are in " << scratch << std::endl;
    return 1;
  }

  // The true calibration, as the camera wrote it, projects the true corners.
  const std::string frame_dir = scratch + "/frames/" + c.sensor;
  std::string calibration_text;
  {
    std::ifstream in(frame_dir + "/calibration.yaml", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    calibration_text = text.str();
  }
  cv::FileStorage cal(calibration_text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  g.K[0] = read_mat(cal, "K1");
  g.D[0] = read_mat(cal, "D1");
  cv::Mat R = cv::Mat::eye(3, 3, CV_64F), T = cv::Mat::zeros(3, 1, CV_64F);
  if (g.stereo) {
    g.K[1] = read_mat(cal, "K2");
    g.D[1] = read_mat(cal, "D2");
    R = read_mat(cal, "R");
    T = read_mat(cal, "T");
  }
  finish_geometry(g, R, T);

  const Eigen::Isometry3d X_LW = g.X_WL.inverse();
  const Eigen::Isometry3d X_BO = checkerboard_X_BO(board);
  const std::vector<Eigen::Vector3d> corners_B = checkerboard_corners_B(board);
  std::string csv = "view,camera,corner,u_px,v_px\n";
  cv::Mat rvecs(static_cast<int>(c.views), 3, CV_64F), tvecs(static_cast<int>(c.views), 3, CV_64F);
  for (std::uint64_t k = 0; k < c.views; ++k) {
    const Eigen::Isometry3d X_LBk = X_LW * X_WB[k];
    std::vector<Eigen::Vector3d> corners_L;
    for (const auto& p : corners_B) corners_L.push_back(X_LBk * p);
    for (int which = 0; which < (g.stereo ? 2 : 1); ++which) {
      const std::vector<cv::Point2d> px = project(g, which, corners_L);
      for (std::size_t i = 0; i < px.size(); ++i) {
        csv += std::to_string(k) + (which == 0 ? ",left," : ",right,") + std::to_string(i) + "," +
               format_number(px[i].x) + "," + format_number(px[i].y) + "\n";
      }
    }
    const Eigen::Isometry3d X_LO = X_LBk * X_BO;
    const Eigen::AngleAxisd aa(X_LO.linear());
    const Eigen::Vector3d rv = aa.angle() * aa.axis();
    for (int i = 0; i < 3; ++i) {
      rvecs.at<double>(static_cast<int>(k), i) = rv[i];
      tvecs.at<double>(static_cast<int>(k), i) = X_LO.translation()[i];
    }
  }

  cv::FileStorage out("board.yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                                        cv::FileStorage::FORMAT_YAML);
  out.writeComment(
      "Checkerboard of vtr calibration-images. Corner index = i + (cols-1) j, i left to right and "
      "j top to bottom seen from the front (the top-left square is dark); object_points are in "
      "the board frame O (origin at corner 0, x along i, y along j, z into the board), metres. "
      "rvecs/tvecs: per view, O in the left camera (p_left = R(rvec) p_O + tvec), metres. X_BO: "
      "O in the model's body frame (models/checkerboard.h).");
  out << "squares" << std::vector<int>{board.squares[0], board.squares[1]};
  out << "pattern_size" << cv::Size(board.squares[0] - 1, board.squares[1] - 1);
  out << "square_m" << board.square_m << "border_m" << board.border_m;
  cv::Mat object(static_cast<int>(corners_B.size()), 3, CV_64F);
  const std::vector<Eigen::Vector3d> object_points = checkerboard_object_points(board);
  for (std::size_t i = 0; i < object_points.size(); ++i)
    for (int a = 0; a < 3; ++a) object.at<double>(static_cast<int>(i), a) = object_points[i][a];
  out << "object_points" << object;
  cv::Mat X_BO_cv(4, 4, CV_64F);
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) X_BO_cv.at<double>(r, col) = X_BO.matrix()(r, col);
  out << "X_BO" << X_BO_cv;
  out << "views" << static_cast<int>(c.views) << "stereo" << static_cast<int>(g.stereo);
  out << "rvecs" << rvecs << "tvecs" << tvecs;
  const std::string board_yaml = out.releaseAndGetString();

  for (std::uint64_t k = 0; k < c.views; ++k) {
    for (const char* side : {"_left.png", "_right.png"}) {
      if (!g.stereo && std::string(side) == "_right.png") continue;
      const std::string name = sequence_stem(k) + side;
      fs::rename(frame_dir + "/" + name, c.out_dir + "/" + name);
    }
  }
  write_file_atomic(c.out_dir + "/corners.csv", csv);
  write_file_atomic(c.out_dir + "/board.yaml", board_yaml);
  write_file_atomic(c.out_dir + "/calibration.yaml", calibration_text);
  fs::remove_all(scratch);
  std::cerr << "vtr calibration-images: " << c.views << " view(s) in " << c.out_dir << std::endl;
  std::cout << c.out_dir << std::endl;
  return 0;
}

}  // namespace vtr
