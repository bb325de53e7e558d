// The seed 000 ground test closed loop (Sec. 3.5-3.6): the shipped scenarios, several seeds, judged
// by the AARD catch criteria. The expected outcomes are the paper's: every 30 and 45 deg run
// captures; the 9 deg, 1 %-energy run sees only the tape, loses part of the ring out of the
// narrow view near the end, corrects, and captures too (Sec. 3.6, Fig. 14c).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <sstream>

#include "engine/runner.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace {

struct ShippedRun {
  RunSummary summary;
  std::string dir;
};

ShippedRun run_shipped(const std::string& name, std::uint64_t seed,
                       std::vector<std::string> set = {}) {
  ScenarioOverrides overrides;
  overrides.seed = seed;
  overrides.set = std::move(set);
  const Scenario s = load_scenario_file(
      std::string(VTR_SOURCE_DIR) + "/scenarios/" + name + ".yaml", overrides, test::extensions());
  ShippedRun run;
  run.summary = test::run_in_temp_dir(s, name + "-" + std::to_string(seed), &run.dir);
  return run;
}

void expect_capture(const std::string& name, std::uint64_t seed, double min_detection_rate) {
  const ShippedRun run = run_shipped(name, seed);
  ASSERT_EQ(run.summary.outcome, "ok") << run.summary.message;
  const nlohmann::json& m = run.summary.metrics;
  EXPECT_EQ(m["outcome"], "captured") << name << " seed " << seed << ": " << m.dump();
  // R_c = 27 in / 2 - 4 in (Sec. 3.6).
  EXPECT_NEAR(m["capture_radius_m"].get<double>(), 0.5 * 0.6858 - 0.1016, 1e-12);
  EXPECT_LT(m["miss_distance_m"].get<double>(), m["capture_radius_m"].get<double>());
  EXPECT_FALSE(m["left_tube"].get<bool>());
  EXPECT_EQ(m["final_phase"], "done");
  EXPECT_GE(m["detection_rate"].get<double>(), min_detection_rate);
  EXPECT_GT(m["frames"].get<int>(), 500);
  // The sensor starts 29.33 m out and closes at <= 0.6 m/s with two 2 s stations: >= 50 s.
  EXPECT_GT(m["time_to_capture_s"].get<double>(), 50.0);
  EXPECT_LT(m["time_to_capture_s"].get<double>(), 90.0);
}

TEST(GroundTest, Fov30CapturesForSeveralSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u}) expect_capture("ground_test_fov30", seed, 0.95);
}

TEST(GroundTest, Fov45CapturesForSeveralSeeds) {
  // Sec. 3.5: at 90 ft the drogue is tiny through the 45 deg lens, so early frames are skipped.
  for (std::uint64_t seed : {1u, 2u}) expect_capture("ground_test_fov45", seed, 0.6);
}

TEST(GroundTest, Ma3DrogueMeshIsCapturedToo) {
  expect_capture("ground_test_ma3", 1, 0.95);
}

TEST(GroundTest, Fov30CentreErrorsAreSmall) {
  const ShippedRun run = run_shipped("ground_test_fov30", 4);
  const nlohmann::json& m = run.summary.metrics;
  EXPECT_LT(m["center_error_px_mean"].get<double>(), 0.5);
  EXPECT_LT(m["center_error_px_p95"].get<double>(), 1.0);
  // The mean range lies between the canopy ring and the centre-body ring 0.3 m nearer
  // (Sec. 3.6 "a bounded number"), so the centre's 3-D and range errors stay under 0.3 m.
  EXPECT_LT(m["center_error_m_mean"].get<double>(), 0.3);
  EXPECT_LT(m["range_error_m_mean"].get<double>(), 0.3);
}

// Rows of estimates.csv as column -> values.
std::map<std::string, std::vector<std::string>> read_csv(const std::string& path) {
  std::istringstream in(test::read_file(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::size_t k = 0;
    for (std::string cell; k < header.size(); ++k) {
      if (!std::getline(row, cell, ',')) cell.clear();
      columns[header[k]].push_back(cell);
    }
  }
  return columns;
}

TEST(GroundTest, Fov9SeesOnlyTheTapeLosesPartOfTheRingAndStillCaptures) {
  const ShippedRun run = run_shipped("ground_test_fov9", 1);
  const nlohmann::json& m = run.summary.metrics;
  EXPECT_EQ(m["outcome"], "captured") << m.dump();
  auto csv = read_csv(run.dir + "/estimates.csv");
  // Frames with a valid estimate while the canopy ring (r = 0.3429 m) reaches past the 9 deg
  // image's edge: projected radius + centre offset > 64 px.
  const double f = 64.0 / std::tan(4.5 * M_PI / 180);
  int partly_out = 0, valid_partly_out = 0;
  for (std::size_t i = 0; i < csv["t_s"].size(); ++i) {
    if (csv["perceiving"][i] != "1" || csv["true_z_S_m"][i].empty()) continue;
    const double z = std::stod(csv["true_z_S_m"][i]);
    const double du = std::stod(csv["true_u_px"][i]) - 64, dv = std::stod(csv["true_v_px"][i]) - 64;
    if (0.3429 * f / z + std::max(std::abs(du), std::abs(dv)) > 64) {
      ++partly_out;
      valid_partly_out += csv["valid"][i] == "1";
    }
  }
  EXPECT_GT(partly_out, 25);  // the last ~4.4 m of the closure
  EXPECT_GT(valid_partly_out, 0.9 * partly_out);
}

TEST(GroundTest, EstimatesCsvAndOverlaysAreWritten) {
  const ShippedRun run = run_shipped("ground_test_fov30", 1,
                                     {"duration_s=0.2", "sensors.lidar.record=true",
                                      "sensors.lidar.record_every=1", "record.overlay=true"});
  auto csv = read_csv(run.dir + "/estimates.csv");
  ASSERT_EQ(csv["t_s"].size(), 6u);  // frames at 0, 0.04, ..., 0.2 s
  EXPECT_EQ(csv["phase"][0], "trail");
  EXPECT_EQ(csv["valid"][0], "1");
  EXPECT_NEAR(std::stod(csv["true_range_m"][0]), 29.33, 0.01);  // the 96.2 ft start
  for (const char* stem : {"000000", "000005"}) {
    const std::string png = test::read_file(run.dir + "/frames/lidar/" + stem + "_overlay.png");
    ASSERT_GT(png.size(), 8u) << stem;
    EXPECT_EQ(png.substr(1, 3), "PNG");
  }
  EXPECT_EQ(run.summary.metrics["outcome"], "timeout");  // 0.2 s is far too short to close in
}

TEST(GroundTest, ShippedScenarioRecordsEveryFiftiethFrameWithItsOverlay) {
  const ShippedRun run = run_shipped("ground_test_fov30", 1, {"duration_s=2.04"});  // frames 0-51
  const std::string frames = run.dir + "/frames/lidar/";
  for (const char* stem : {"000000", "000050"}) {
    EXPECT_TRUE(std::filesystem::exists(frames + stem + "_overlay.png")) << stem;
    EXPECT_TRUE(std::filesystem::exists(frames + stem + "_range.npy")) << stem;
  }
  for (const char* stem : {"000001", "000049", "000051"})
    EXPECT_FALSE(std::filesystem::exists(frames + stem + "_range.npy")) << stem;
  const std::string index = test::read_file(frames + "index.csv");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 3) << index;  // header + 2 frames
  EXPECT_EQ(run.summary.frames["lidar"], 52);
}

}  // namespace
}  // namespace vtr
