// The RGB-D camera inside a run (label: render): a D435 at 424x240 depth / 320x180 colour looks
// at a box 1 m away in front of a wall 3 m away. The recorded 16-bit depth shows the occlusion
// shadow on the box's left side with the analytic width f b (1/z_near - 1/z_far), none on its
// right, the box and wall depths, the aligned depth in colour pixels, meta.json's depth unit and
// intrinsics, and byte-identical files for the same seed.
#include "sensors/rgbd_sensor.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace vtr {
namespace rgbd_sensor_test {

constexpr double kPiD = 3.14159265358979323846;

std::string box_scenario(int seed, const std::string& extra = "") {
  return R"(
name: rgbd_box
seed: )" +
         std::to_string(seed) +
         R"(
duration_s: 0.04
physics: {dt_s: 0.01}
environment:
  lighting: {sun_azimuth_deg: 180, sun_elevation_deg: 20, sun_irradiance_wpm2: 1000,
             ambient_fraction: 0.2}
materials:
  grey: {color_rgb: [0.5, 0.5, 0.5]}
entities:
  - name: rig
    shape: {box: {size_m: [0.1, 0.1, 0.1]}}
    pose: {xyz_m: [-0.2, 0, 0]}
  - name: wall
    shape: {box: {size_m: [0.1, 40, 40]}}
    pose: {xyz_m: [3.05, 0, 0]}
    material: grey
  - name: block
    shape: {box: {size_m: [0.2, 0.4, 0.4]}}
    pose: {xyz_m: [1.1, 0, 0]}
    material: grey
sensors:
  - name: d435
    type: rgbd
    mount: {entity: rig, xyz_m: [0.2, 0, 0]}
    color: {resolution: [320, 180], rate_hz: 50}
    depth: {resolution: [424, 240], rate_hz: 50}
    align_depth_to_color: true
    record: true
)" + extra;
}

std::string run(const std::string& yaml, const std::string& tag) {
  std::string run_dir;
  const RunSummary summary = test::run_in_temp_dir(test::load_text(yaml), tag, &run_dir);
  EXPECT_EQ(summary.outcome, "ok") << summary.message;
  return run_dir + "/frames/d435";
}

// Length of the run of zero pixels in `row` ending just before column `end` (exclusive).
int zero_run_before(const cv::Mat& depth, int row, int end) {
  int n = 0;
  for (int c = end - 1; c >= 0 && depth.at<std::uint16_t>(row, c) == 0; --c) ++n;
  return n;
}

TEST(RgbdSensor, ShadowOfANearBoxFallsOnItsLeftWithTheStereoWidth) {
  const std::string dir = run(box_scenario(5), "rgbd_box");
  const cv::Mat depth = cv::imread(dir + "/000001_depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 424);
  ASSERT_EQ(depth.rows, 240);
  const double f = 212.0 / std::tan(43.5 * kPiD / 180.0);  // 223.4 px
  const double fb = f * 0.05;
  const double band = fb * (1.0 / 1.0 - 1.0 / 3.0);  // 7.45 px
  // The box's edges in the left image: x = -0.2 m and +0.2 m at z = 1 m.
  const double u_left = 212.0 - f * 0.2, u_right = 212.0 + f * 0.2;
  for (const int row : {100, 120, 140}) {
    // The first box pixel with depth, scanning right from the wall.
    int first_box = -1, last_box = -1;
    for (int c = 0; c < 424; ++c) {
      const int d = depth.at<std::uint16_t>(row, c);
      if (d > 900 && d < 1100) {
        if (first_box < 0) first_box = c;
        last_box = c;
      }
    }
    ASSERT_GT(first_box, 0);
    // Valid box depth starts within a pixel of the edge (the edge pixel itself is a
    // discontinuity) and the wall right of the box is valid again within two pixels.
    EXPECT_NEAR(first_box, u_left + 0.5, 1.5) << row;
    EXPECT_NEAR(last_box, u_right - 0.5, 1.5) << row;
    const int left_band = zero_run_before(depth, row, first_box);
    EXPECT_NEAR(left_band, band, 1.5) << "row " << row;
    int right_band = 0;
    for (int c = last_box + 1; c < 424 && depth.at<std::uint16_t>(row, c) == 0; ++c) ++right_band;
    EXPECT_LE(right_band, 2) << "no shadow on the right of the box, row " << row;
    EXPECT_GT(left_band, right_band + 3);
    std::printf("row %d: shadow band %d px left of the box (analytic %.2f), %d px right\n", row,
                left_band, band, right_band);
  }
  // Depths: the box at 1000 mm, the wall at 3000 mm (medians; sigma 7 mm and 64 mm).
  std::vector<int> box, wall;
  for (int r = 90; r < 150; ++r) {
    for (int c = 0; c < 424; ++c) {
      const int d = depth.at<std::uint16_t>(r, c);
      if (d == 0) continue;
      (c > u_left + 3 && c < u_right - 3 ? box : wall).push_back(d);
    }
  }
  ASSERT_GT(box.size(), 4000u);
  std::nth_element(box.begin(), box.begin() + box.size() / 2, box.end());
  std::nth_element(wall.begin(), wall.begin() + wall.size() / 2, wall.end());
  EXPECT_NEAR(box[box.size() / 2], 1000, 2);
  EXPECT_NEAR(wall[wall.size() / 2], 3000, 6);

  // Aligned depth: colour pixels of the box (colour imager 15 mm to the left: the box spans
  // colour columns 160 + 232.8 * [-0.185, 0.215]).
  const cv::Mat aligned = cv::imread(dir + "/000001_aligned_depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(aligned.type(), CV_16UC1);
  ASSERT_EQ(aligned.cols, 320);
  ASSERT_EQ(aligned.rows, 180);
  std::vector<int> aligned_box;
  for (int r = 70; r < 110; ++r)
    for (int c = 130; c < 200; ++c)
      if (aligned.at<std::uint16_t>(r, c) != 0)
        aligned_box.push_back(aligned.at<std::uint16_t>(r, c));
  ASSERT_GT(aligned_box.size(), 2000u);
  std::nth_element(aligned_box.begin(), aligned_box.begin() + aligned_box.size() / 2,
                   aligned_box.end());
  // rs2::align fills the inclusive rectangle between a depth pixel's rounded corners, so at
  // about one colour pixel per depth pixel each colour pixel gets 2-4 depth pixels and keeps
  // the nearest: the minimum of 2-4 draws of sigma 7.2 mm lies 0.56-1.03 sigma below 1000.
  const double sigma = 1000.0 * 0.08 / fb;  // counts (mm) at z = 1 m
  const int aligned_median = aligned_box[aligned_box.size() / 2];
  EXPECT_GE(aligned_median, 1000 - 1.03 * sigma - 2);
  EXPECT_LE(aligned_median, 1000 - 0.56 * sigma + 2);

  const cv::Mat color = cv::imread(dir + "/000001_color.png", cv::IMREAD_UNCHANGED);
  EXPECT_EQ(color.type(), CV_8UC3);
  EXPECT_EQ(color.cols, 320);
  const nlohmann::json meta = nlohmann::json::parse(test::read_file(dir + "/meta.json"));
  EXPECT_DOUBLE_EQ(meta["depth_unit_m"].get<double>(), 0.001);
  EXPECT_NEAR(meta["depth_intrinsics"]["fx"].get<double>(), f, 1e-9);
  EXPECT_DOUBLE_EQ(meta["depth_intrinsics"]["ppx"].get<double>(), 211.5);
  EXPECT_NEAR(meta["color_intrinsics"]["fx"].get<double>(), 160.0 / std::tan(34.5 * kPiD / 180.0),
              1e-9);
  EXPECT_NEAR(meta["depth_to_color_extrinsics"]["translation_m"][0].get<double>(), 0.015, 1e-12);
  EXPECT_NE(test::read_file(dir + "/index.csv").find("depth,1,0.02,"), std::string::npos);
}

TEST(RgbdSensor, SameSeedSameBytesOtherSeedOtherNoise) {
  const std::string a = run(box_scenario(5), "rgbd_a"), b = run(box_scenario(5), "rgbd_b");
  const std::string c = run(box_scenario(6), "rgbd_c");
  for (const char* file : {"/000001_depth.png", "/000001_color.png", "/000001_aligned_depth.png"}) {
    EXPECT_EQ(test::read_file(a + file), test::read_file(b + file)) << file;
    EXPECT_NE(test::read_file(a + file), test::read_file(c + file)) << file;
  }
}

}  // namespace rgbd_sensor_test
}  // namespace vtr
