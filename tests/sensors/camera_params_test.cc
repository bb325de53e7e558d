// `type: camera` keys: the presets, the resolved YAML and the mono / stereo forms.
#include "sensors/camera_params.h"

#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace vtr {
namespace {

const char* const kScenario = R"(
name: cam
duration_s: 0.1
physics: {dt_s: 0.01}
entities:
  - name: rig
    shape: {box: {size_m: [0.1, 0.1, 0.1]}}
sensors:
  - name: cam
    type: camera
    mount: {entity: rig}
    rate_hz: 25
)";

TEST(CameraParams, PresetsAreSeed003sCameras) {
  const CameraParams eo = camera_preset("eo_gt1290c");
  EXPECT_EQ(eo.width, 1280);
  EXPECT_EQ(eo.height, 960);
  EXPECT_DOUBLE_EQ(eo.fov_horizontal_deg, 56.0);
  EXPECT_EQ(eo.band, "visible");
  EXPECT_EQ(eo.noise.bit_depth, 8);
  const CameraParams ir = camera_preset("ir_lwir_1024");
  EXPECT_EQ(ir.width, 1024);
  EXPECT_EQ(ir.height, 768);
  EXPECT_DOUBLE_EQ(ir.fov_horizontal_deg, 56.0);
  EXPECT_EQ(ir.band, "lwir");
  EXPECT_EQ(camera_preset_names(), (std::vector<std::string>{"eo_gt1290c", "ir_lwir_1024"}));
}

TEST(CameraParams, MonoByDefaultStereoWhenGivenAndTheResolvedYamlReloads) {
  const Scenario mono = test::load_text(kScenario);
  EXPECT_FALSE(mono.sensors[0].params.get<CameraParams>().stereo.enabled);
  EXPECT_TRUE(mono.sensors[0].params.yaml()["stereo"].IsNull());
  ScenarioOverrides o;
  o.set = {"sensors.cam.stereo={baseline_m: 0.3}", "sensors.cam.preset=ir_lwir_1024"};
  const Scenario pair = test::load_text(kScenario, o);
  const CameraParams& p = pair.sensors[0].params.get<CameraParams>();
  EXPECT_TRUE(p.stereo.enabled);
  EXPECT_DOUBLE_EQ(p.stereo.baseline_m, 0.3);
  EXPECT_EQ(p.width, 1024);
  EXPECT_EQ(p.band, "lwir");
  const YAML::Node resolved = pair.sensors[0].params.yaml();
  EXPECT_DOUBLE_EQ(resolved["stereo"]["baseline_m"].as<double>(), 0.3);
  EXPECT_DOUBLE_EQ(resolved["stereo"]["trigger_skew_s"].as<double>(), 0.0);
  EXPECT_EQ(resolved["resolution"][0].as<int>(), 1024);
}

TEST(CameraParams, RateMustDivideThePhysicsRate) {
  ScenarioOverrides o;
  o.set = {"sensors.cam.rate_hz=30"};
  EXPECT_NE(test::load_error(kScenario, o).find("rate_hz: must divide the physics rate"),
            std::string::npos);
  o.set = {"sensors.cam.noise.bit_depth=20"};
  EXPECT_NE(test::load_error(kScenario, o).find("bit_depth"), std::string::npos);
}

}  // namespace
}  // namespace vtr
