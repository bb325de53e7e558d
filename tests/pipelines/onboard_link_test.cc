// vtr's end of a SIL run (pipelines/onboard_link.h): the `flight_code:` keys, the load-time check
// that an onboard pipeline's sensor has a bridge, and the link's own failures. The whole loop with
// a vtr-onboard process is tests/integration/sil_bridge_test.cc.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/input_error.h"
#include "pipelines/ground_test_pipeline.h"
#include "pipelines/onboard_link.h"
#include "tests/test_support.h"

namespace vtr {
namespace onboard_link_test {

const std::string kScenario = test::read_file(VTR_SOURCE_DIR "/scenarios/ground_test_sil.yaml");

std::string error_with(const std::vector<std::string>& sets) {
  ScenarioOverrides o;
  o.set = sets;
  return test::load_error(kScenario, o);
}

TEST(OnboardLink, FlightCodeKeysResolve) {
  const OnboardLinkParams defaults;
  EXPECT_FALSE(defaults.onboard());
  EXPECT_EQ(defaults.mode, "lockstep");
  EXPECT_EQ(defaults.vehicle_port, 4952);
  const Scenario s = test::load_text(kScenario);
  const auto& p = s.pipelines.at(0).params.get<DrogueGroundTestParams>();
  EXPECT_TRUE(p.flight_code.onboard());
  EXPECT_EQ(p.flight_code.mode, "lockstep");
  EXPECT_EQ(p.flight_code.latency_s, 0.0);
}

TEST(OnboardLink, AnOnboardPipelineNeedsASensorWithABridge) {
  EXPECT_NE(error_with({"sensors.lidar.bridge.protocol=none"})
                .find("flight_code: run: onboard needs sensor 'lidar' to be a flash_lidar with a "
                      "bridge"),
            std::string::npos);
  // In process, a sensor without a bridge is fine.
  ScenarioOverrides o;
  o.set = {"sensors.lidar.bridge.protocol=none",
           "pipelines.ground_test.flight_code.run=in_process"};
  EXPECT_NO_THROW(test::load_text(kScenario, o));
}

TEST(OnboardLink, BadFlightCodeValuesNameTheKey) {
  EXPECT_NE(error_with({"pipelines.ground_test.flight_code.mode=async"}).find("flight_code.mode"),
            std::string::npos);
  EXPECT_NE(error_with({"pipelines.ground_test.flight_code.vehicle_address=vtr.local"})
                .find("flight_code.vehicle_address: must be an IPv4 address"),
            std::string::npos);
  EXPECT_NE(error_with({"pipelines.ground_test.flight_code.real_time_factor=0"})
                .find("flight_code.real_time_factor"),
            std::string::npos);
  EXPECT_NE(error_with({"pipelines.ground_test.flight_code.command_timeout_s=-1"})
                .find("flight_code.command_timeout_s"),
            std::string::npos);
}

TEST(OnboardLink, WithoutAnOnboardProcessItTimesOutAfterWritingItsConfiguration) {
  const std::string dir = test::make_temp_dir("onboard-link");
  PeregrineCamera camera({{"127.0.0.1", 0}, std::nullopt, 8, 4, {}}, RandomStream(1, "camera"));
  OnboardLinkParams p;
  p.run = "onboard";
  p.vehicle_port = 0;
  p.connect_timeout_s = 0.2;
  OnboardConfig config;
  config.camera.width = 8;
  config.camera.height = 4;
  try {
    OnboardLink link(p, "gt", camera, dir, config);
    FAIL() << "no RunFailure";
  } catch (const RunFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("pipeline 'gt': flight_code onboard: vtr-onboard did not connect within 0.2 s "
                     "(camera not configured, vehicle link silent)"),
              std::string::npos)
        << m;
  }
  // onboard.json names the camera's and the link's actual ports and the lockstep clock.
  const OnboardConfig written =
      parse_onboard_config(test::read_file(dir + "/onboard.json"), "onboard.json");
  EXPECT_EQ(written.camera.camera, camera.local());
  EXPECT_NE(written.vehicle.address.port, 0);
  EXPECT_EQ(written.clock, "lockstep");
  EXPECT_EQ(written.camera.width, 8);
  // bridge.csv was never completed: only its partial file can be there, never the final name.
  EXPECT_FALSE(std::filesystem::exists(dir + "/bridge.csv"));
}

}  // namespace onboard_link_test
}  // namespace vtr
