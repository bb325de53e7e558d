// `type: rgbd` keys: the d435 preset's figures (and the square-pixel focal lengths they give),
// the resolved YAML, and bad input named by key.
#include "sensors/rgbd_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "engine/render/range_renderer.h"
#include "tests/test_support.h"

namespace vtr {
namespace rgbd_params_test {

constexpr double kPiD = 3.14159265358979323846;

const char* const kScenario = R"(
name: rgbd
duration_s: 0.1
physics: {dt_s: 0.01}
entities:
  - name: rig
    shape: {box: {size_m: [0.1, 0.1, 0.1]}}
sensors:
  - name: d435
    type: rgbd
    mount: {entity: rig}
    color: {rate_hz: 25}
    depth: {rate_hz: 50}
)";

TEST(RgbdParams, D435PresetIsTheDatasheet) {
  const RgbdParams p = rgbd_preset("d435");
  EXPECT_EQ(rgbd_preset_names(), std::vector<std::string>{"d435"});
  EXPECT_EQ(p.color.width, 1920);
  EXPECT_EQ(p.color.height, 1080);
  EXPECT_DOUBLE_EQ(p.color.fov_horizontal_deg, 69.0);
  EXPECT_EQ(p.depth.width, 1280);
  EXPECT_EQ(p.depth.height, 720);
  EXPECT_DOUBLE_EQ(p.depth.fov_horizontal_deg, 87.0);
  EXPECT_DOUBLE_EQ(p.depth.baseline_m, 0.050);
  EXPECT_DOUBLE_EQ(p.depth.subpixel_sigma_px, 0.08);
  EXPECT_DOUBLE_EQ(p.depth.depth_unit_m, 0.001);
  EXPECT_DOUBLE_EQ(p.depth.min_m, 0.2);
  EXPECT_DOUBLE_EQ(p.depth.max_m, 10.0);
  EXPECT_TRUE(p.depth.emitter);
  EXPECT_EQ(p.color.xyz_m, Eigen::Vector3d(0, 0.015, 0));
  // Square pixels from the horizontal fields: f = 960 / tan(34.5 deg) = 1396.8 px (vertical
  // 2 atan(540 / f) = 42.3 deg, datasheet 42) and 640 / tan(43.5 deg) = 674.4 px (56.2 deg, 58).
  const PinholeCamera color =
      pinhole_from_fov(p.color.width, p.color.height, p.color.fov_horizontal_deg * kPiD / 180);
  const PinholeCamera depth =
      pinhole_from_fov(p.depth.width, p.depth.height, p.depth.fov_horizontal_deg * kPiD / 180);
  EXPECT_NEAR(color.fx, 1396.8, 0.1);
  EXPECT_NEAR(color.fy, color.fx, 1e-9);
  EXPECT_NEAR(2.0 * std::atan(540.0 / color.fy) * 180 / kPiD, 42.3, 0.05);
  EXPECT_NEAR(depth.fx, 674.4, 0.1);
  EXPECT_NEAR(2.0 * std::atan(360.0 / depth.fy) * 180 / kPiD, 56.2, 0.05);
}

TEST(RgbdParams, KeysParseAndTheResolvedYamlReloads) {
  ScenarioOverrides o;
  o.set = {"sensors.d435.depth.resolution=[424, 240]", "sensors.d435.depth.emitter=false",
           "sensors.d435.align_depth_to_color=true", "sensors.d435.color.xyz_m=[0, 0.02, 0]"};
  const Scenario s = test::load_text(kScenario, o);
  const RgbdParams& p = s.sensors[0].params.get<RgbdParams>();
  EXPECT_EQ(p.depth.width, 424);
  EXPECT_EQ(p.depth.height, 240);
  EXPECT_FALSE(p.depth.emitter);
  EXPECT_TRUE(p.align_depth_to_color);
  EXPECT_DOUBLE_EQ(p.color.rate_hz, 25.0);
  EXPECT_DOUBLE_EQ(p.depth.rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(p.color.xyz_m.y(), 0.02);
  const YAML::Node y = s.sensors[0].params.yaml();
  EXPECT_EQ(y["depth"]["resolution"][0].as<int>(), 424);
  EXPECT_DOUBLE_EQ(y["depth"]["subpixel_sigma_px"].as<double>(), 0.08);
  EXPECT_EQ(y["color"]["noise"]["bit_depth"].as<int>(), 8);
  EXPECT_EQ(y["preset"].as<std::string>(), "d435");
}

TEST(RgbdParams, BadInputNamesTheKey) {
  const auto error = [](const std::string& set) {
    ScenarioOverrides o;
    o.set = {set};
    return test::load_error(kScenario, o);
  };
  EXPECT_NE(error("sensors.d435.depth.rate_hz=30").find("depth.rate_hz: must divide"),
            std::string::npos)
      << error("sensors.d435.depth.rate_hz=30");
  EXPECT_NE(error("sensors.d435.color.rate_hz=7").find("color.rate_hz"), std::string::npos);
  EXPECT_NE(error("sensors.d435.depth.max_m=0.1").find("max_m: must exceed min_m"),
            std::string::npos);
  EXPECT_NE(error("sensors.d435.depth.depth_unit_m=0.0001").find("depth_unit_m"),
            std::string::npos);
  EXPECT_NE(error("sensors.d435.depth.texture_block_px=8").find("texture_block_px: must be odd"),
            std::string::npos);
  EXPECT_NE(error("sensors.d435.depth.resolution=[10, 10]").find("resolution"), std::string::npos);
  EXPECT_NE(error("sensors.d435.depth.colour=1").find("colour"), std::string::npos);
  EXPECT_NE(error("sensors.d435.preset=d415").find("preset"), std::string::npos);
}

TEST(RgbdParams, OrbitReplacesXyzAndRpyAndRefusesOtherValuesOfThem) {
  ScenarioOverrides o;
  o.set = {"sensors.d435.mount.orbit={distance_m: 2, polar_deg: 90, azimuth_deg: 0}"};
  const Scenario s = test::load_text(kScenario, o);
  const RgbdParams& p = s.sensors[0].params.get<RgbdParams>();
  ASSERT_TRUE(p.mount_orbit.has_value());
  EXPECT_NEAR((p.mount_xyz_m - Eigen::Vector3d(2, 0, 0)).norm(), 0.0, 1e-12);
  // The resolved scenario repeats the orbit's own xyz_m / rpy_deg: those reload.
  const auto text = [](const Eigen::Vector3d& v) {
    std::ostringstream out;
    out << std::setprecision(17) << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
    return out.str();
  };
  ScenarioOverrides again = o;
  again.set.push_back("sensors.d435.mount.xyz_m=" + text(p.mount_xyz_m));
  again.set.push_back("sensors.d435.mount.rpy_deg=" + text(p.mount_rpy_deg));
  EXPECT_EQ(test::load_text(kScenario, again).sensors[0].params.get<RgbdParams>().mount_xyz_m,
            p.mount_xyz_m);
  // A position of the user's own beside the orbit would be dropped silently: refused.
  for (const char* key : {"xyz_m=[5, 5, 5]", "rpy_deg=[0, 30, 0]"}) {
    ScenarioOverrides both = o;
    both.set.push_back(std::string("sensors.d435.mount.") + key);
    const std::string e = test::load_error(kScenario, both);
    EXPECT_NE(e.find("mount.orbit: orbit places the unit itself and replaces mount.xyz_m"),
              std::string::npos)
        << e;
  }
}

}  // namespace rgbd_params_test
}  // namespace vtr
