// Flash-LiDAR parameters (sensors/flash_lidar_params.h): the presets against seeds 000 and 002,
// the square-pixel vertical field of view against its closed form, and the declared keys.
#include "sensors/flash_lidar_params.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_support.h"

namespace vtr {
namespace flash_lidar_params_test {

constexpr double kDeg = M_PI / 180.0;

TEST(FlashLidarParams, PresetsFollowTheSeeds) {
  const FlashLidarParams asc = flash_lidar_preset("asc_128");  // seed 000: 128 x 128, 30 deg
  EXPECT_EQ(asc.width, 128);
  EXPECT_EQ(asc.height, 128);
  EXPECT_DOUBLE_EQ(asc.fov_horizontal_deg, 30.0);
  const FlashLidarParams peregrine = flash_lidar_preset("peregrine_32x128");  // seed 002
  EXPECT_EQ(peregrine.width, 128);
  EXPECT_EQ(peregrine.height, 32);
  EXPECT_DOUBLE_EQ(peregrine.fov_horizontal_deg, 15.0);
  EXPECT_DOUBLE_EQ(peregrine.rate_hz, 25.0);
  // Square pixels: tan(v / 2) = tan(h / 2) * 32 / 128.
  EXPECT_NEAR(peregrine.fov_vertical_deg, 2.0 * std::atan(std::tan(7.5 * kDeg) * 0.25) / kDeg,
              1e-12);
  // 2^-6 ft range quantum of seed 002 Table 1.
  EXPECT_NEAR(peregrine.noise.quantization_m, 0.3048 / 64.0, 1e-12);
  const FlashLidarParams measured = flash_lidar_preset("peregrine_32x128_measured");
  EXPECT_DOUBLE_EQ(measured.noise.range_sigma_m, 0.2);  // seed 002: sigma 0.2 m at 30 m
  EXPECT_DOUBLE_EQ(measured.noise.range_sigma_per_m, 0.0);
  // The ideal Peregrine: the same camera with every error term off.
  FlashLidarParams ideal = flash_lidar_preset("peregrine_32x128_ideal");
  EXPECT_FALSE(ideal.noise.enabled);
  ideal.noise.enabled = true;
  ideal.preset = peregrine.preset;
  EXPECT_EQ(YAML::Dump(emit_params(ideal)), YAML::Dump(emit_params(peregrine)));
}

TEST(FlashLidarParams, APresetSetsTheDefaultsOfTheOtherKeys) {
  const Scenario s = test::load_text(R"(
entities:
  - {name: post, shape: {box: {size_m: [0.1, 0.1, 0.1]}}}
sensors:
  - name: lidar
    type: flash_lidar
    preset: peregrine_32x128
    mount: {entity: post}
    resolution: [64, 16]
)");
  const FlashLidarParams& p = s.sensors[0].params.get<FlashLidarParams>();
  EXPECT_EQ(p.preset, "peregrine_32x128");
  EXPECT_EQ(p.width, 64);
  EXPECT_EQ(p.height, 16);
  EXPECT_DOUBLE_EQ(p.fov_horizontal_deg, 15.0);  // from the preset
  EXPECT_NEAR(p.fov_vertical_deg, 2.0 * std::atan(std::tan(7.5 * kDeg) * 16.0 / 64.0) / kDeg,
              1e-12);
}

TEST(FlashLidarParams, EveryKeyIsDeclaredWithADoc) {
  const std::vector<ParamRow> rows = describe_params(FlashLidarParams{});
  std::vector<std::string> keys;
  for (const ParamRow& row : rows) {
    keys.push_back(row.key);
    EXPECT_FALSE(row.doc.empty()) << row.key;
  }
  for (const char* key :
       {"preset", "mount.entity", "resolution", "fov_deg", "rate_hz",
        "noise.range_walk.rise_time_s", "laser.detection_threshold", "record_every"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
}

// Seed 002 Sec. 4.5: "at 12.4 feet the LiDAR returned 11.11, 11.95, and 11.01 feet in 3
// different tests". The defaults of noise.lut_bias are the mean and the sample standard deviation
// of those three errors, in metres; the bias is off in every preset.
TEST(FlashLidarParams, LutBiasDefaultsComeFromSeed002AndAreOffInEveryPreset) {
  constexpr double kFoot = 0.3048;
  const double errors_m[] = {(11.11 - 12.4) * kFoot, (11.95 - 12.4) * kFoot,
                             (11.01 - 12.4) * kFoot};
  const double mean = (errors_m[0] + errors_m[1] + errors_m[2]) / 3.0;
  double ss = 0;
  for (const double e : errors_m) ss += (e - mean) * (e - mean);
  const double sd = std::sqrt(ss / 2.0);  // sample standard deviation, n - 1 = 2
  EXPECT_NEAR(mean, -1.043333 * kFoot, 1e-6);
  EXPECT_NEAR(sd, 0.516269 * kFoot, 1e-6);
  for (const std::string& name : flash_lidar_preset_names()) {
    const LidarLutBiasParams& b = flash_lidar_preset(name).noise.lut_bias;
    EXPECT_FALSE(b.enabled) << name;
    EXPECT_NEAR(b.mean_m, mean, 1e-3) << name;
    EXPECT_NEAR(b.sigma_m, sd, 1e-3) << name;
  }
}

const char* const kLutBiasScenario = R"(
entities:
  - {name: post, shape: {box: {size_m: [0.1, 0.1, 0.1]}}}
sensors:
  - name: lidar
    type: flash_lidar
    preset: peregrine_32x128
    mount: {entity: post}
)";

TEST(FlashLidarParams, LutBiasKeysParseResolveAndAreBounded) {
  const Scenario absent = test::load_text(kLutBiasScenario);
  const FlashLidarParams& d = absent.sensors[0].params.get<FlashLidarParams>();
  EXPECT_FALSE(d.noise.lut_bias.enabled);
  const YAML::Node resolved = absent.sensors[0].params.yaml()["noise"]["lut_bias"];
  ASSERT_TRUE(resolved.IsMap());
  EXPECT_FALSE(resolved["enabled"].as<bool>());
  EXPECT_DOUBLE_EQ(resolved["mean_m"].as<double>(), d.noise.lut_bias.mean_m);
  EXPECT_DOUBLE_EQ(resolved["sigma_m"].as<double>(), d.noise.lut_bias.sigma_m);
  ScenarioOverrides o;
  o.set = {"sensors.lidar.noise.lut_bias={enabled: true, mean_m: -0.25, sigma_m: 0.1}"};
  const Scenario on = test::load_text(kLutBiasScenario, o);
  const LidarLutBiasParams& b = on.sensors[0].params.get<FlashLidarParams>().noise.lut_bias;
  EXPECT_TRUE(b.enabled);
  EXPECT_DOUBLE_EQ(b.mean_m, -0.25);
  EXPECT_DOUBLE_EQ(b.sigma_m, 0.1);
  o.set = {"sensors.lidar.noise.lut_bias.sigma_m=0"};  // sigma 0: a fixed offset, accepted
  EXPECT_DOUBLE_EQ(test::load_text(kLutBiasScenario, o)
                       .sensors[0]
                       .params.get<FlashLidarParams>()
                       .noise.lut_bias.sigma_m,
                   0.0);
  o.set = {"sensors.lidar.noise.lut_bias.sigma_m=-0.1"};
  const std::string negative = test::load_error(kLutBiasScenario, o);
  EXPECT_NE(negative.find("noise.lut_bias.sigma_m"), std::string::npos) << negative;
  o.set = {"sensors.lidar.noise.lut_bias.enabled=3"};
  const std::string not_a_flag = test::load_error(kLutBiasScenario, o);
  EXPECT_NE(not_a_flag.find("noise.lut_bias.enabled"), std::string::npos) << not_a_flag;
  o.set = {"sensors.lidar.noise.lut_bias.sigma=0.1"};  // misspelt key
  const std::string unknown = test::load_error(kLutBiasScenario, o);
  EXPECT_NE(unknown.find("sigma"), std::string::npos) << unknown;
  const std::vector<ParamRow> rows = describe_params(FlashLidarParams{});
  for (const char* key :
       {"noise.lut_bias.enabled", "noise.lut_bias.mean_m", "noise.lut_bias.sigma_m"}) {
    EXPECT_NE(
        std::find_if(rows.begin(), rows.end(), [&](const ParamRow& row) { return row.key == key; }),
        rows.end())
        << key;
  }
}

}  // namespace flash_lidar_params_test
}  // namespace vtr
