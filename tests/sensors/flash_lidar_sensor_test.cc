// The flash LiDAR inside a run: scenario keys, recorded files, determinism (label: render).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/runner.h"
#include "interfaces/peregrine_codec.h"
#include "sensors/flash_lidar_model.h"
#include "sensors/lidar_frame_io.h"
#include "tests/test_support.h"

namespace vtr {
namespace flash_lidar_sensor_test {

namespace fs = std::filesystem;

const char* const kPlateScenario = R"(
name: plate
duration_s: 0.2
physics: {dt_s: 0.01}
materials:
  board: {reflectivity: 0.6}
entities:
  - name: rig
    shape: {box: {size_m: [0.1, 0.1, 0.1]}}
  - name: plate
    shape: {box: {size_m: [0.02, 30, 30]}}
    pose: {xyz_m: [12.01, 0, 0]}
    material: board
sensors:
  - name: lidar
    type: flash_lidar
    preset: peregrine_32x128
    mount: {entity: rig, xyz_m: [0.06, 0, 0]}   # just ahead of the rig's front face
    rate_hz: 10
    noise: {enabled: false}
    record: true
)";

TEST(FlashLidarSensor, PresetDefaultsAndOverridesResolve) {
  const Scenario s = test::load_text(kPlateScenario);
  const YAML::Node& p = s.sensors.at(0).params.yaml();
  EXPECT_EQ(p["resolution"][0].as<int>(), 128);
  EXPECT_EQ(p["resolution"][1].as<int>(), 32);
  EXPECT_DOUBLE_EQ(p["fov_deg"][0].as<double>(), 15.0);
  EXPECT_NEAR(p["fov_deg"][1].as<double>(),
              2 * std::atan(std::tan(7.5 * M_PI / 180) / 4) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(p["max_range_m"].as<double>(), 1023.984375 * 0.3048, 1e-3);
  EXPECT_FALSE(p["noise"]["enabled"].as<bool>());
  ScenarioOverrides o;
  o.set = {"sensors.lidar.fov_deg=9", "sensors.lidar.noise.range_sigma_m=0.2"};
  const Scenario t = test::load_text(kPlateScenario, o);
  EXPECT_DOUBLE_EQ(t.sensors[0].params.yaml()["fov_deg"][0].as<double>(), 9.0);
  EXPECT_DOUBLE_EQ(t.sensors[0].params.yaml()["noise"]["range_sigma_m"].as<double>(), 0.2);
  o.set = {"sensors.lidar.rate_hz=30"};
  EXPECT_NE(test::load_error(kPlateScenario, o).find("rate_hz: must divide the physics rate"),
            std::string::npos);
}

TEST(FlashLidarSensor, RecordsFramesThatMatchThePlateGeometry) {
  std::string dir;
  const RunSummary summary =
      test::run_in_temp_dir(test::load_text(kPlateScenario), "lidar-plate", &dir);
  ASSERT_EQ(summary.outcome, "ok") << summary.message;
  EXPECT_EQ(summary.frames["lidar"], 3);  // t = 0, 0.1, 0.2 s at 10 Hz
  const std::string frames = dir + "/frames/lidar/";
  const auto meta = nlohmann::json::parse(test::read_file(frames + "meta.json"));
  EXPECT_EQ(meta["width"], 128);
  EXPECT_EQ(meta["height"], 32);
  const double fx = meta["K"][0], cx = meta["K"][2], fy = meta["K"][4], cy = meta["K"][5];
  EXPECT_NEAR(fx, 64 / std::tan(7.5 * M_PI / 180), 1e-9);
  // Whole numbers are JSON integers (they used to be written 128.0).
  EXPECT_EQ(meta["params"]["resolution"].dump(), "[128,32]");
  // X_BM is the mount frame, X_BS the optical frame (x right, y down, z forward), both in the
  // rig's body frame: with rpy 0 the optical axes are -y, -z and +x of the body.
  EXPECT_EQ(meta["X_BM"]["xyz_m"].dump(), "[0.06,0.0,0.0]");
  EXPECT_EQ(meta["X_BM"]["q_wxyz"].dump(), "[1.0,0.0,0.0,0.0]");
  EXPECT_EQ(meta["X_BS"]["xyz_m"].dump(), "[0.06,0.0,0.0]");
  const auto q_BS = meta["X_BS"]["q_wxyz"].get<std::vector<double>>();
  EXPECT_GE(q_BS[0], 0.0);  // w >= 0, as index.csv writes its quaternions
  const Eigen::Matrix3d R_BS =
      Eigen::Quaterniond(q_BS[0], q_BS[1], q_BS[2], q_BS[3]).toRotationMatrix();
  Eigen::Matrix3d expected_R_BS;
  expected_R_BS << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // columns: S's x, y, z in the body
  EXPECT_LT((R_BS - expected_R_BS).norm(), 1e-12) << R_BS;
  std::vector<float> range;
  int rows = 0, cols = 0;
  ASSERT_TRUE(parse_npy_float32(test::read_file(frames + "000001_range.npy"), range, rows, cols));
  ASSERT_EQ(rows, 32);
  ASSERT_EQ(cols, 128);
  double worst = 0.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = (c + 0.5 - cx) / fx, y = (r + 0.5 - cy) / fy;
      const double expected = 11.94 * std::sqrt(1 + x * x + y * y);  // plate face 11.94 m ahead
      const float measured = range[static_cast<std::size_t>(r) * cols + c];
      ASSERT_TRUE(std::isfinite(measured)) << r << "," << c;
      worst = std::max(worst, std::abs(measured - expected));
    }
  }
  EXPECT_LT(worst, 0.001);
  for (const char* f :
       {"000002_intensity.npy", "000002_range.png", "000002_intensity.png", "000002.pcd"}) {
    EXPECT_TRUE(fs::exists(frames + f)) << f;
  }
  std::ifstream index(frames + "index.csv");
  std::string header, row;
  std::getline(index, header);
  EXPECT_EQ(header.substr(0, 30), "seq,t_s,x_m,y_m,z_m,qw,qx,qy,q");
  int n = 0;
  while (std::getline(index, row)) ++n;
  EXPECT_EQ(n, 3);
  const std::string pcd = test::read_file(frames + "000000.pcd");
  EXPECT_NE(pcd.find("POINTS 4096\n"), std::string::npos);  // every pixel sees the plate
}

// noise.lut_bias inside a run: every return of frame k is the ideal range plus
// lidar_lut_bias_m(noise, seed, "lidar", k) (seed 002 Sec. 4.5), all other noise terms off.
TEST(FlashLidarSensor, LutBiasShiftsEachRecordedFrameByItsOwnDraw) {
  ScenarioOverrides o;
  o.set = {
      "sensors.lidar.noise={range_sigma_m: 0, range_sigma_per_m: 0, range_walk: {enabled: "
      "false}, quantization_m: 0, dead_pixel_fraction: 0, gain_nonuniformity: 0, "
      "lut_bias: {enabled: true}}"};
  const Scenario scenario = test::load_text(kPlateScenario, o);
  const FlashLidarParams& p = scenario.sensors.at(0).params.get<FlashLidarParams>();
  ASSERT_TRUE(p.noise.enabled && p.noise.lut_bias.enabled);
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(scenario, "lidar-lut-bias", &dir);
  ASSERT_EQ(summary.outcome, "ok") << summary.message;
  std::vector<double> biases;
  for (std::uint64_t k = 0; k < 3; ++k) {
    std::vector<float> range;
    int rows = 0, cols = 0;
    ASSERT_TRUE(parse_npy_float32(
        test::read_file(dir + "/frames/lidar/00000" + std::to_string(k) + "_range.npy"), range,
        rows, cols));
    const PinholeCamera k_sensor = make_flash_lidar_geometry(p).sensor;
    const double b = lidar_lut_bias_m(p.noise, scenario.seed, "lidar", k);
    biases.push_back(b);
    double worst = 0.0;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double x = (c + 0.5 - k_sensor.cx) / k_sensor.fx;
        const double y = (r + 0.5 - k_sensor.cy) / k_sensor.fy;
        const double expected = 11.94 * std::sqrt(1 + x * x + y * y) + b;
        const float measured = range[static_cast<std::size_t>(r) * cols + c];
        ASSERT_TRUE(std::isfinite(measured)) << r << "," << c;
        worst = std::max(worst, std::abs(measured - expected));
      }
    }
    EXPECT_LT(worst, 0.001) << "frame " << k << " bias " << b;
  }
  EXPECT_NE(biases[0], biases[1]);
  EXPECT_NE(biases[1], biases[2]);
}

// record_udp: each recorded frame's Peregrine UDP payloads, one Base64 line each, reassemble
// (interfaces/peregrine_codec.h) into the recorded ranges to the codec's 2^-6 ft quantum.
TEST(FlashLidarSensor, RecordsTheUdpPayloadsThatReassembleIntoTheFrame) {
  ScenarioOverrides o;
  o.set = {"sensors.lidar.record_udp=true"};
  std::string dir;
  const RunSummary summary =
      test::run_in_temp_dir(test::load_text(kPlateScenario, o), "lidar-udp", &dir);
  ASSERT_EQ(summary.outcome, "ok") << summary.message;
  const std::string text = test::read_file(dir + "/frames/lidar/000001_udp.b64");
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    ASSERT_NE(end, std::string::npos);
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  ASSERT_EQ(lines.size(), 11u);  // seed 002: a frame is 11 packets
  // Decoding with the library the encoder does not use: an independent Base64 decoder.
  const auto decode = [](const std::string& b64) {
    static const std::string alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    unsigned buffer = 0;
    int bits = 0;
    for (const char c : b64) {
      if (c == '=') break;
      buffer = (buffer << 6) | static_cast<unsigned>(alphabet.find(c));
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        out.push_back(static_cast<char>((buffer >> bits) & 0xff));
      }
    }
    return out;
  };
  PeregrineFrameAssembler assembler(PeregrineStreamConfig{});
  for (const std::string& line : lines) EXPECT_EQ(assembler.accept(decode(line)), "");
  ASSERT_TRUE(assembler.complete());
  const FlashLidarFrame udp = assembler.frame();
  std::vector<float> range;
  int rows = 0, cols = 0;
  ASSERT_TRUE(parse_npy_float32(test::read_file(dir + "/frames/lidar/000001_range.npy"), range,
                                rows, cols));
  ASSERT_EQ(udp.range_m.size(), range.size());
  for (std::size_t i = 0; i < range.size(); ++i)
    ASSERT_NEAR(udp.range_m[i], range[i], 0.3048 / 128 + 1e-6) << i;
  // Off by default: no payload file.
  std::string plain;
  test::run_in_temp_dir(test::load_text(kPlateScenario), "lidar-no-udp", &plain);
  EXPECT_FALSE(fs::exists(plain + "/frames/lidar/000001_udp.b64"));
}

TEST(FlashLidarSensor, SameSeedSameFrameBytesOtherSeedOtherNoise) {
  const std::string base = test::make_temp_dir("lidar-det");
  std::string out;
  for (const char* run : {"a", "b"}) {
    ASSERT_EQ(test::run_shell(std::string(VTR_BINARY) +
                              " run flash_lidar_demo --set duration_s=0.2 --out " + base + "/" +
                              run + " 2>/dev/null"),
              0);
  }
  ASSERT_EQ(test::run_shell(std::string(VTR_BINARY) +
                            " run flash_lidar_demo --set duration_s=0.2 --seed 99 --out " + base +
                            "/c 2>/dev/null"),
            0);
  for (const char* f :
       {"000003_range.npy", "000003_intensity.npy", "000003.pcd", "index.csv", "meta.json"}) {
    const std::string a = test::read_file(base + "/a/frames/lidar/" + f);
    ASSERT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == test::read_file(base + "/b/frames/lidar/" + f)) << f;
  }
  EXPECT_FALSE(test::read_file(base + "/a/frames/lidar/000003_range.npy") ==
               test::read_file(base + "/c/frames/lidar/000003_range.npy"));
  EXPECT_TRUE(test::read_file(base + "/a/truth.csv") == test::read_file(base + "/c/truth.csv"));
}

}  // namespace flash_lidar_sensor_test
}  // namespace vtr
