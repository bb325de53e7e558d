// onboard.json (onboard/onboard_config.h): every key survives a write and a read bit for bit, and
// bad files fail with the file and the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "onboard/onboard_config.h"

namespace vtr {
namespace onboard_config_test {

std::string error_of(const std::string& json) {
  try {
    parse_onboard_config(json, "cfg.json");
  } catch (const OnboardConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OnboardConfig, EveryValueRoundTripsExactly) {
  OnboardConfig c;
  c.clock = "lockstep";
  c.frame_wait_s = 0.123456789012345678;
  c.idle_timeout_s = 17.25;
  c.camera.camera = {"10.1.2.3", 4950};
  c.camera.local = {"127.0.0.1", 4951};
  c.camera.width = 128;
  c.camera.height = 32;
  c.camera.packets_per_frame = 11;
  c.camera.rate_hz = 25;
  c.camera.K = {1.0 / 3, 0, 63.5, 0, 2.0 / 7, 15.5, 0, 0, 1};
  c.camera.distortion = {-1e-3, 2.5e-7};
  c.camera.fov_horizontal_rad = 15 * M_PI / 180;
  c.camera.fov_vertical_rad = 0.1;
  c.vehicle.link = "serial";
  c.vehicle.device = "/dev/pts/7";
  c.vehicle.baud = 57600;
  c.perception.intensity_floor_counts = 30.1;
  c.perception.intensity_at_1m_counts = 1.8e6;
  c.perception.min_pixels = 12;
  c.perception.method = CircleFitMethod::kHyperSvd;
  c.perception.ransac_centre = true;
  c.perception.ransac_seed = 4000000000u;
  c.guidance.tracking = true;
  c.guidance.closure_speed_mps = 0.4572;
  c.guidance.average_from_precontact = false;
  c.guidance.pan.output_max = std::numeric_limits<double>::infinity();
  c.guidance.yaw.output_min = -std::numeric_limits<double>::infinity();
  c.guidance.lift.kd = 1.0 / 3;
  const OnboardConfig r = parse_onboard_config(onboard_config_json(c), "x.json");
  EXPECT_EQ(onboard_config_json(r), onboard_config_json(c));
  EXPECT_EQ(r.frame_wait_s, c.frame_wait_s);
  EXPECT_EQ(r.camera.camera, c.camera.camera);
  EXPECT_EQ(r.camera.K, c.camera.K);
  EXPECT_EQ(r.camera.distortion, c.camera.distortion);
  EXPECT_EQ(r.vehicle.device, "/dev/pts/7");
  EXPECT_EQ(r.perception.method, CircleFitMethod::kHyperSvd);
  EXPECT_EQ(r.perception.ransac_seed, 4000000000u);
  EXPECT_EQ(r.perception.intensity_floor_counts, 30.1);
  EXPECT_TRUE(r.guidance.tracking);
  EXPECT_FALSE(r.guidance.average_from_precontact);
  EXPECT_EQ(r.guidance.pan.output_max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.guidance.yaw.output_min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.guidance.lift.kd, 1.0 / 3);
}

TEST(OnboardConfig, MissingKeysKeepTheirDefaults) {
  const OnboardConfig r = parse_onboard_config(R"({"camera": {"camera": {"port": 5000}}})", "f");
  const OnboardConfig d;
  EXPECT_EQ(r.camera.camera.port, 5000);
  EXPECT_EQ(r.camera.camera.address, "127.0.0.1");
  EXPECT_EQ(onboard_config_json(parse_onboard_config("{}", "f")), onboard_config_json(d));
}

TEST(OnboardConfig, BadFilesNameTheFileAndTheKey) {
  EXPECT_EQ(error_of(R"({"camera": {"widht": 3}})"), "cfg.json: camera.widht: unknown key");
  EXPECT_EQ(error_of(R"({"perception": {"min_pixels": "ten"}})"),
            "cfg.json: perception.min_pixels: expected an integer");
  EXPECT_EQ(error_of(R"({"perception": {"min_pixels": 2}})"),
            "cfg.json: perception.min_pixels: expected an integer in [3, 16777216]");
  EXPECT_EQ(error_of(R"({"guidance": {"pan": {"kp": true}}})"),
            "cfg.json: guidance.pan.kp: expected a number");
  EXPECT_EQ(error_of(R"({"clock": "sundial"})"),
            "cfg.json: clock: expected one of lockstep, wall, got 'sundial'");
  EXPECT_EQ(error_of(R"({"camera": {"K": [1, 2]}})"),
            "cfg.json: camera.K: expected a list of 9 numbers");
  EXPECT_EQ(error_of(R"({"camera": {"camera": {"port": 70000}}})"),
            "cfg.json: camera.camera.port: expected an integer in [0, 65535]");
  EXPECT_EQ(error_of(R"({"vehicle": {"link": "serial"}})"),
            "cfg.json: vehicle.device: a serial link needs a device path");
  EXPECT_EQ(error_of(R"({"camera": {"width": 4096, "height": 4096, "packets_per_frame": 1}})"),
            "cfg.json: camera.packets_per_frame: 1 packets cannot carry a 4096x4096 frame in UDP "
            "datagrams (65507 bytes at most)");
  EXPECT_EQ(error_of(R"({"camera": {"camera": {"address": "999.1.1.1"}}})"),
            "cfg.json: camera.camera.address: expected an IPv4 address such as 127.0.0.1, got "
            "'999.1.1.1'");
  EXPECT_EQ(error_of("[1, 2]"), "cfg.json: expected a JSON object");
  EXPECT_EQ(error_of("{\n  \"clock\": \"wall\",\n  oops\n}"), "cfg.json:3: not valid JSON");
}

TEST(OnboardConfig, CameraGeometryFillsTheFrame) {
  OnboardCameraConfig camera;
  camera.width = 4;
  camera.height = 2;
  camera.K = {100, 0, 2, 0, 100, 1, 0, 0, 1};
  camera.distortion = {0.01, -0.002};
  camera.fov_horizontal_rad = 0.04;
  camera.fov_vertical_rad = 0.02;
  FlashLidarFrame f;
  apply_camera_geometry(camera, f);
  EXPECT_EQ(f.width, 4);
  EXPECT_EQ(f.height, 2);
  EXPECT_EQ(f.K, camera.K);
  EXPECT_EQ(f.distortion, camera.distortion);
  EXPECT_EQ(f.fov_horizontal_rad, 0.04);
  EXPECT_EQ(f.fov_vertical_rad, 0.02);
}

}  // namespace onboard_config_test
}  // namespace vtr
