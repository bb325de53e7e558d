// Seed 002's experiment end to end on the shipped scenarios (label: integration): the airborne
// out-and-back approach (15 -> 50 -> 15 m at 1.8 m/s, the LiDAR at the experiment's 10 Hz) with
// the measured Peregrine reproduces the seed's findings, asserted per 5 m range bin on a fixed
// seed: FGR registers no frame at any range (Sec. 4.3), ICP works near the contact point and its
// error grows with range (Sec. 4.2), and a noise-free camera of the same resolution registers
// better at every range (Sec. 4.5: the sensor's noise, not the method, is the limit). Also the
// ground carts, determinism, the report's figures and the pipeline's input errors.
#include "pipelines/boom_lidar_registration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "engine/csv_table.h"
#include "engine/input_error.h"
#include "engine/report/run_report.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace boom_lidar_registration_test {

const char* const kBins[] = {"range_15_20m", "range_20_25m", "range_25_30m", "range_30_35m",
                             "range_35_40m", "range_40_45m", "range_45_50m"};

RunSummary run_shipped(const std::string& file, ScenarioOverrides o, const std::string& tag,
                       std::string* dir = nullptr) {
  o.set.push_back("sensors.lidar.record=false");
  const Scenario s =
      load_scenario_file(std::string(VTR_SOURCE_DIR) + "/scenarios/" + file, o, test::extensions());
  return test::run_in_temp_dir(s, tag, dir);
}

double metric(const nlohmann::json& m, const std::string& name) {
  EXPECT_TRUE(m.contains(name)) << name;
  return m.contains(name) && m[name].is_number() ? m[name].get<double>() : NAN;
}

TEST(RangeBinName, FiveMetreBinsByTheirLowerEdge) {
  EXPECT_EQ(range_bin_name(15.0, 5.0), "range_15_20m");
  EXPECT_EQ(range_bin_name(19.999, 5.0), "range_15_20m");
  EXPECT_EQ(range_bin_name(20.0, 5.0), "range_20_25m");
  EXPECT_EQ(range_bin_name(3.78, 1.0), "range_3_4m");
  EXPECT_EQ(range_bin_name(0.2, 0.5), "range_0_0.5m");
  EXPECT_EQ(range_bin_name(16.45, 0.1), "range_16.4_16.5m");  // not 16.400000000000002
}

TEST(BoomLidar, MeasuredPeregrineReproducesSeed002AndAnIdealCameraDoesBetterAtEveryRange) {
  ScenarioOverrides measured;
  const RunSummary r = run_shipped("boom_lidar_approach.yaml", measured, "measured");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  const nlohmann::json& m = r.metrics;
  // 15 -> 50 -> 15 m (2 x 35.004 m) at 1.8 m/s after a 1 s hold: over at 39.89 s, so the
  // frames at 0, 0.1, ..., 39.8 s: 399.
  EXPECT_EQ(m["frames"].get<int>(), 399);
  for (const char* bin : kBins) {
    SCOPED_TRACE(bin);
    const std::string b = bin;
    // Sec. 4.3: "FGR continually fails to find the requisite number of correspondences and
    // therefore produces no registrations".
    EXPECT_LE(metric(m, "fgr_" + b + "_registered_fraction"), 0.05);
    // Both ICPs register every frame (the dynamic box keeps the receiver).
    EXPECT_EQ(metric(m, "icp_point_to_point_" + b + "_registered_fraction"), 1.0);
    EXPECT_EQ(metric(m, "icp_point_to_plane_" + b + "_registered_fraction"), 1.0);
  }
  // Sec. 4.2: ICP works near the contact point (30 m, Sec. 1.3): decimetres within 35 m ...
  for (const char* bin : {"range_15_20m", "range_20_25m", "range_25_30m", "range_30_35m"}) {
    SCOPED_TRACE(bin);
    EXPECT_LT(metric(m, std::string("icp_point_to_point_") + bin + "_position_error_m_mean"), 0.2);
    EXPECT_LT(metric(m, std::string("icp_point_to_plane_") + bin + "_position_error_m_mean"), 0.3);
    EXPECT_LT(metric(m, std::string("icp_point_to_point_") + bin + "_angle_error_deg_mean"), 1.0);
  }
  // ... and "its accuracy decreases the further away a target moves": the 45-50 m bin's error
  // is several times the 15-20 m bin's (measured: 7x point-to-point, 12x point-to-plane).
  for (const char* method : {"icp_point_to_point", "icp_point_to_plane"}) {
    SCOPED_TRACE(method);
    const std::string p = method;
    EXPECT_GT(metric(m, p + "_range_45_50m_position_error_m_mean"),
              4.0 * metric(m, p + "_range_15_20m_position_error_m_mean"));
    EXPECT_GT(metric(m, p + "_range_40_45m_position_error_m_mean"),
              2.0 * metric(m, p + "_range_25_30m_position_error_m_mean"));
  }
  // The first method's metrics also carry no prefix (for sweeps over methods).
  EXPECT_EQ(metric(m, "position_error_m_mean"),
            metric(m, "icp_point_to_point_position_error_m_mean"));

  // The same camera without noise (range noise, walk, quantisation, defects): point-to-plane
  // ICP's error at most half the measured camera's in every bin (measured: 2 to 6 cm against
  // 0.1 to 1.3 m). Point-to-point ICP is not better with the ideal camera: on the receding leg
  // it lags along the receiver's fuselage axis, which noise-free returns on the fuselage and
  // wing do not pin down for it (see the closing note of issue 19).
  ScenarioOverrides ideal;
  ideal.set = {"sensors.lidar.preset=peregrine_32x128_ideal",
               "pipelines.registration.methods=[icp_point_to_plane]"};
  const RunSummary i = run_shipped("boom_lidar_approach.yaml", ideal, "ideal");
  ASSERT_EQ(i.outcome, "ok") << i.message;
  for (const char* bin : kBins) {
    SCOPED_TRACE(bin);
    const std::string key = std::string("icp_point_to_plane_") + bin + "_position_error_m_mean";
    EXPECT_LT(metric(i.metrics, key), 0.5 * metric(m, key));
    EXPECT_LT(metric(i.metrics, key), 0.1);
  }
}

// FGR's own box never leaves expected_xyz_m (it follows FGR's registrations, and there are none),
// so beyond 25 m the box above holds no voxels. With the oracle box, centred on the receiver every
// frame, FGR sees hundreds of voxels at every range and still registers none (Sec. 4.3).
TEST(BoomLidar, FgrRegistersNoFrameEvenWithTheBoxOnTheReceiver) {
  ScenarioOverrides o;
  o.set = {"pipelines.registration.methods=fgr", "pipelines.registration.box.oracle=true"};
  std::string dir;
  const RunSummary r = run_shipped("boom_lidar_approach.yaml", o, "fgr-oracle", &dir);
  ASSERT_EQ(r.outcome, "ok") << r.message;
  for (const char* bin : kBins) {
    SCOPED_TRACE(bin);
    EXPECT_LE(metric(r.metrics, std::string("fgr_") + bin + "_registered_fraction"), 0.05);
  }
  const CsvTable est = read_csv_file(dir + "/estimates.csv");
  const std::vector<double> range = est.numbers("range_m"), voxels = est.numbers("voxel_points");
  double fewest_beyond_25m = 1e9;
  for (std::size_t i = 0; i < range.size(); ++i)
    if (range[i] >= 25.0) fewest_beyond_25m = std::min(fewest_beyond_25m, voxels[i]);
  EXPECT_GT(fewest_beyond_25m, 100.0);
}

// Seed 002's ground test with the generalised LUT's per-frame bias on: 15 ft -> 6 ft. The
// noise-free camera registers the faux receiver within centimetres while it fills the view;
// the measured one (sigma 0.2 m on a 1.8 m target, plus the LUT's -0.32 m) is off by decimetres:
// the seed's "too much noise to support AAR" (Sec. 4.5).
TEST(BoomLidar, GroundCartsNoiseAndLutBiasCostDecimetres) {
  ScenarioOverrides ideal;
  ideal.set = {"sensors.lidar.preset=peregrine_32x128_ideal",
               "pipelines.registration.methods=[icp_point_to_point]"};
  const RunSummary i = run_shipped("boom_lidar_ground_carts.yaml", ideal, "ground-ideal");
  ASSERT_EQ(i.outcome, "ok") << i.message;
  for (const char* bin : {"range_3_4m", "range_4_5m"}) {
    SCOPED_TRACE(bin);
    EXPECT_EQ(metric(i.metrics, std::string(bin) + "_registered_fraction"), 1.0);
    EXPECT_LT(metric(i.metrics, std::string(bin) + "_position_error_m_median"), 0.05);
  }
  const RunSummary r = run_shipped("boom_lidar_ground_carts.yaml", {}, "ground-measured");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  EXPECT_GT(metric(r.metrics, "icp_point_to_point_range_4_5m_position_error_m_median"), 0.2);
  EXPECT_LT(metric(r.metrics, "fgr_registered_fraction"), 0.1);
}

TEST(BoomLidar, SameSeedSameOutputsAndTheReportDrawsTheFigures) {
  ScenarioOverrides o;
  o.set = {"duration_s=3"};
  std::string a, b;
  ASSERT_EQ(run_shipped("boom_lidar_approach.yaml", o, "det-a", &a).outcome, "ok");
  ASSERT_EQ(run_shipped("boom_lidar_approach.yaml", o, "det-b", &b).outcome, "ok");
  for (const char* file : {"estimates.csv", "registration_clouds.csv"}) {
    SCOPED_TRACE(file);
    const std::string text = test::read_file(a + "/" + file);
    EXPECT_GT(text.size(), 1000u);
    EXPECT_EQ(test::read_file(b + "/" + file), text);
  }
  // 3 s at 10 Hz: 31 frames x 3 methods, one timing row each.
  const CsvTable timing = read_csv_file(a + "/registration_timing.csv");
  EXPECT_EQ(timing.rows.size(), 93u);
  const CsvTable clouds = read_csv_file(a + "/registration_clouds.csv");
  EXPECT_GT(clouds.rows.size(), 100u);
  write_run_report(a);
  for (const char* figure :
       {"registration_position_error_vs_range", "registration_mse_vs_range",
        "registration_fraction_vs_range", "registration_cloud_top_icp_point_to_point",
        "registration_cloud_side_icp_point_to_plane", "registration_cloud_top_fgr"}) {
    SCOPED_TRACE(figure);
    EXPECT_TRUE(std::filesystem::exists(a + "/report/" + std::string(figure) + ".png"));
  }
}

TEST(BoomLidar, BadSettingsAreRefusedAtTheirKeys) {
  const std::string file = std::string(VTR_SOURCE_DIR) + "/scenarios/boom_lidar_approach.yaml";
  const auto error_of = [&](const std::string& setting) {
    ScenarioOverrides o;
    o.set = {setting};
    try {
      load_scenario_file(file, o, test::extensions());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = error_of("pipelines.registration.methods=[icp, fgr]");
  EXPECT_NE(unknown.find("pipelines.registration.methods[0]"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown method 'icp'"), std::string::npos) << unknown;
  const std::string twice = error_of("pipelines.registration.methods=[fgr, fgr]");
  EXPECT_NE(twice.find("listed twice"), std::string::npos) << twice;
  const std::string none = error_of("pipelines.registration.methods=[]");
  EXPECT_NE(none.find("at least one method"), std::string::npos) << none;
  const std::string kernel = error_of("pipelines.registration.median_kernel=4");
  EXPECT_NE(kernel.find("pipelines.registration.median_kernel"), std::string::npos) << kernel;
  EXPECT_NE(kernel.find("0 (off), 3 or 5"), std::string::npos) << kernel;
  const std::string box = error_of("pipelines.registration.box.half_extent_m=[9, 0, 3]");
  EXPECT_NE(box.find("half_extent_m"), std::string::npos) << box;
  const std::string voxel = error_of("pipelines.registration.voxel_m=0");
  EXPECT_NE(voxel.find("voxel_m"), std::string::npos) << voxel;
  const std::string same = error_of("pipelines.registration.tanker=receiver");
  EXPECT_NE(same.find("pipelines.registration.tanker"), std::string::npos) << same;
  EXPECT_NE(same.find("must differ from receiver"), std::string::npos) << same;
  const std::string mount = error_of("sensors.lidar.mount.entity=receiver/airframe");
  EXPECT_NE(mount.find("rides on 'receiver/airframe', not on tanker 'tanker'"), std::string::npos)
      << mount;
  // A single method may be given without a list.
  EXPECT_EQ(error_of("pipelines.registration.methods=fgr"), "");
}

}  // namespace boom_lidar_registration_test
}  // namespace vtr
