// Seed 001's ground refuelling in the loop (issue 20 items 3-5 and 7; label: integration): the
// shipped scenario with the D435 on a sphere around the adaptor (mount.orbit) and the arm parked,
// scored against truth; the visual servo bringing the nozzle to the face; the same seed giving
// the same estimates.csv; bad pairings refused at load. The lug-symmetric angle is checked
// against hand-built rotations.
#include "pipelines/ground_refuel_adaptor_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <cmath>

#include "engine/input_error.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace ground_refuel_adaptor_pipeline_test {

const std::string kScenario = std::string(VTR_SOURCE_DIR) + "/scenarios/ground_refuel_adaptor.yaml";

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double deg) {
  return Eigen::AngleAxisd(deg * kDeg, axis.normalized()).toRotationMatrix();
}

TEST(AdaptorSymmetricAngle, IsTheGeodesicAngleModuloTheLugSymmetry) {
  const Eigen::Matrix3d R = rot({0.3, -0.5, 0.8}, 37.0);
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R, R), 0.0, 1e-7);
  // A turn of 120 or 240 deg about the adaptor's own +z is no error.
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R * rot(Eigen::Vector3d::UnitZ(), 120), R), 0.0, 1e-7);
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R * rot(Eigen::Vector3d::UnitZ(), -120), R), 0.0, 1e-7);
  // 60 deg about +z is the largest roll error there is; 70 deg reads as 50.
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R * rot(Eigen::Vector3d::UnitZ(), 60), R), 60 * kDeg,
              1e-9);
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R * rot(Eigen::Vector3d::UnitZ(), 70), R), 50 * kDeg,
              1e-9);
  // A tilt of the face (about its x) is not reduced.
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R * rot(Eigen::Vector3d::UnitX(), 10), R), 10 * kDeg,
              1e-9);
  EXPECT_NEAR(adaptor_symmetric_angle_rad(R, R * rot(Eigen::Vector3d::UnitX(), 10)), 10 * kDeg,
              1e-9);
}

std::string load_error(const std::vector<std::string>& set) {
  ScenarioOverrides o;
  o.set = set;
  try {
    load_scenario_file(kScenario, o, test::extensions());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GroundRefuelAdaptor, BadPairingsAreRefusedAtLoad) {
  EXPECT_NE(load_error({"sensors.d435.align_depth_to_color=false"})
                .find("does not align its depth to the colour image"),
            std::string::npos);
  EXPECT_NE(load_error({"pipelines.refuel.arm=\"\""}).find("the servo needs an arm"),
            std::string::npos);
  EXPECT_NE(load_error({"pipelines.refuel.arm=apron"}).find("is not a robot_arm entity"),
            std::string::npos);
  EXPECT_NE(load_error({"pipelines.refuel.adaptor=aircraft"}).find("must be a model"),
            std::string::npos);
  EXPECT_NE(load_error({"sensors.d435.mount.orbit={distance_m: 0}"}).find("distance_m"),
            std::string::npos);
  EXPECT_EQ(load_error({}), "");
}

// The arm parked, the D435 on a sphere around the face centre: `distance_m` from it, `polar_deg`
// off the face normal; `seconds` of frames at 15 Hz.
ScenarioOverrides fixed_view(double distance_m, double polar_deg, double seconds) {
  ScenarioOverrides o;
  o.set = {"duration_s=" + std::to_string(seconds),
           "entities.arm.pose.xyz_m=[3, -3, 0]",
           "entities.truck_deck.pose.xyz_m=[3, -3, 0.55]",
           "pipelines.refuel.arm=\"\"",
           "pipelines.refuel.servo=false",
           "sensors.d435.record=false",
           "sensors.d435.mount={entity: adaptor/body, orbit: {distance_m: " +
               std::to_string(distance_m) + ", polar_deg: " + std::to_string(polar_deg) + "}}"};
  return o;
}

RunSummary run(const ScenarioOverrides& o, const std::string& tag, std::string* dir = nullptr) {
  return test::run_in_temp_dir(load_scenario_file(kScenario, o, test::extensions()), tag, dir);
}

// Item 7: the end-to-end ADE at 1 m on the fixed seed, with the oracle box (pose error apart from
// detection). The depth error at 1 m: sigma_z = z^2 sigma_d / (f b) = 0.08 / (337.2 * 0.05) =
// 4.7 mm per pixel at 640 px (87 deg), which the median over the face ring's ~400 pixels brings
// to a fraction of a millimetre; rs2::align's nearest-wins splat keeps the lowest of the 2-4
// depth samples that land on a colour pixel, 0.56-1.03 sigma short (sensors/rgbd_depth_model.h):
// 2.6-4.9 mm. So the ADE at 1 m is that bias, a few millimetres, and LE (across the image) a
// fraction of a pixel at 1 m: 1 px = 2.1 mm.
TEST(GroundRefuelAdaptor, OracleBoxAtOneMetreGivesTheAlignBiasAsAde) {
  ScenarioOverrides o = fixed_view(1.0, 0.0, 0.5);
  o.set.push_back("pipelines.refuel.detector=oracle");
  const RunSummary r = run(o, "oracle-1m");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  const nlohmann::json& m = r.metrics;
  RecordProperty("metrics", m.dump());
  EXPECT_EQ(m["frames_visible"].get<int>(), m["frames"].get<int>()) << m.dump(1);
  EXPECT_EQ(m["detection_rate"].get<double>(), 1.0) << m.dump(1);
  EXPECT_EQ(m["iou_mean"].get<double>(), 1.0) << m.dump(1);  // sigma 0: the truth box itself
  EXPECT_EQ(m["position_rate"].get<double>(), 1.0) << m.dump(1);
  EXPECT_GT(m["ade_m_mean"].get<double>(), 0.0015) << m.dump(1);
  EXPECT_LT(m["ade_m_mean"].get<double>(), 0.006) << m.dump(1);
  EXPECT_LT(m["le_m_mean"].get<double>(), 0.003) << m.dump(1);
}

// The classical detector face-on over the seed's 0.2-2 m: every frame detected, the box within
// IoU 0.9 of the object-id box, the ADE within the align bias bound 1.03 sigma_z(z) (sigma_z =
// z^2 sigma_d / (f b), the depth stream's f = 337.2 px at 640 px and b = 0.05 m), the PnP
// orientation within 1 deg and its position within 0.6 % of the range.
TEST(GroundRefuelAdaptor, ClassicalDetectorFaceOnFromTwentyCentimetresToTwoMetres) {
  for (const double z : {0.2, 0.3, 0.5, 1.0, 1.5, 2.0}) {
    const RunSummary r = run(fixed_view(z, 0.0, 0.2), "classical");
    ASSERT_EQ(r.outcome, "ok") << r.message;
    const nlohmann::json& m = r.metrics;
    const double sigma_z = z * z * 0.08 / (337.2 * 0.05);
    EXPECT_EQ(m["detection_rate"].get<double>(), 1.0) << z << " m: " << m.dump(1);
    EXPECT_GT(m["iou_min"].get<double>(), 0.9) << z << " m: " << m.dump(1);
    EXPECT_LT(m["ade_m_mean"].get<double>(), 1.03 * sigma_z + 1e-4) << z << " m: " << m.dump(1);
    EXPECT_EQ(m["pnp_rate"].get<double>(), 1.0) << z << " m: " << m.dump(1);
    EXPECT_LT(m["pnp_angle_error_deg_mean"].get<double>(), 1.0) << z << " m: " << m.dump(1);
    EXPECT_LT(m["pnp_position_error_m_mean"].get<double>(), 0.006 * z) << z << " m: " << m.dump(1);
  }
}

// Oblique views at 0.4 m (the scenario's detector thresholds, lowered for them): PnP alone
// returns nearly the face-on pose (the image points come from the fronto-parallel face model, so
// its error is about the tilt), while the plane fitted to the face ring's aligned depth gives the
// normal within 0.3 deg (depth noise at 0.4 m: sigma_z = 0.16 x 0.08 / (337.2 x 0.05) = 0.8 mm
// over ~2000 ring pixels), and the pose used by the servo (PnP's roll, the depth normal) within
// 1.5 deg (its roll from the lug phase).
TEST(GroundRefuelAdaptor, ObliqueViewsTakeTheTiltFromTheDepthPlane) {
  for (const double tilt_deg : {20.0, 30.0}) {
    const RunSummary r = run(fixed_view(0.4, tilt_deg, 0.2), "oblique");
    ASSERT_EQ(r.outcome, "ok") << r.message;
    const nlohmann::json& m = r.metrics;
    ASSERT_EQ(m["pnp_rate"].get<double>(), 1.0) << tilt_deg << " deg: " << m.dump(1);
    EXPECT_GT(m["pnp_angle_error_deg_mean"].get<double>(), 0.8 * tilt_deg) << m.dump(1);
    EXPECT_LT(m["normal_angle_error_deg_mean"].get<double>(), 0.3) << tilt_deg << " deg";
    EXPECT_LT(m["pose_angle_error_deg_mean"].get<double>(), 1.5) << tilt_deg << " deg";
  }
}

// The servo from 0.4 m below the face (0.1 m before the 0.3 m stand-off; insertion at 0.1 m/s):
// approach on the fused pose, the blind insertion, mated. The nozzle ends within 6 mm of the face
// centre (the estimate's ADE and LE at the stand-off, a few mm, plus the 2 mm switch tolerance)
// and its axis within 1 deg of the adaptor's (the depth normal's error at the stand-off).
TEST(GroundRefuelAdaptor, ServoMatesFromFortyCentimetres) {
  ScenarioOverrides o;
  o.set = {"duration_s=8", "sensors.d435.record=false",
           "entities.arm.params.initial_joints_deg=[80.3309, -49.69, 87.6517, -133.8771, 91.006, "
           "0]",
           "pipelines.refuel.servo_params.insert_max_linear_mps=0.1"};
  std::string dir;
  const RunSummary r = run(o, "mate", &dir);
  ASSERT_EQ(r.outcome, "ok") << r.message;
  // estimates.csv: every row, with a detection or without (the insertion's oblique frames), has
  // the header's columns.
  std::istringstream csv(test::read_file(dir + "/estimates.csv"));
  std::string line;
  std::getline(csv, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0, undetected = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << "row " << rows << ": " << line;
    // The sixth column, `detected`.
    std::size_t at = 0;
    for (int k = 0; k < 5; ++k) at = line.find(',', at) + 1;
    if (line.compare(at, 2, "0,") == 0) ++undetected;
  }
  EXPECT_GT(rows, 30);
  EXPECT_GT(undetected, 0);  // the path without a detection was taken
  const nlohmann::json& m = r.metrics;
  RecordProperty("metrics", m.dump());
  ASSERT_TRUE(m["mated"].get<bool>()) << m.dump(1);
  EXPECT_LT(m["final_nozzle_offset_m"].get<double>(), 0.006) << m.dump(1);
  EXPECT_LT(m["final_nozzle_axis_angle_deg"].get<double>(), 1.0) << m.dump(1);
}

// The servo scenario as shipped for its first 0.4 s (7 colour frames; also the sanitizers' run of
// the arm, the servo and the classical detector).
TEST(GroundRefuelAdaptor, SameSeedSameEstimates) {
  ScenarioOverrides o;
  o.set = {"duration_s=0.4", "sensors.d435.record=false"};
  std::string a, b;
  ASSERT_EQ(run(o, "det-a", &a).outcome, "ok");
  ASSERT_EQ(run(o, "det-b", &b).outcome, "ok");
  const std::string estimates = test::read_file(a + "/estimates.csv");
  EXPECT_GT(estimates.size(), 1000u);
  EXPECT_EQ(test::read_file(b + "/estimates.csv"), estimates);
  EXPECT_EQ(test::read_file(b + "/truth.csv"), test::read_file(a + "/truth.csv"));
}

}  // namespace ground_refuel_adaptor_pipeline_test
}  // namespace vtr
