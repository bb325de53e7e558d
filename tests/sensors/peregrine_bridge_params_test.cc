// The flash LiDAR's `bridge:` and `wire_format` keys (sensors/peregrine_bridge_params.h): defaults,
// the resolved values, and errors that name the key.
#include <gtest/gtest.h>

#include "interfaces/udp_socket.h"
#include "sensors/flash_lidar_params.h"
#include "tests/test_support.h"

namespace vtr {
namespace peregrine_bridge_params_test {

const std::string kScenario = test::read_file(VTR_SOURCE_DIR "/scenarios/ground_test_sil.yaml");

const FlashLidarParams& lidar_of(const Scenario& s) {
  return s.sensors.at(0).params.get<FlashLidarParams>();
}

TEST(PeregrineBridgeParams, OffByDefaultAndTheShippedSilScenarioTurnsItOn) {
  const PeregrineBridgeParams defaults;
  EXPECT_FALSE(defaults.enabled());
  EXPECT_EQ(defaults.camera_address, "127.0.0.1");
  EXPECT_EQ(defaults.camera_port, 4950);
  EXPECT_EQ(defaults.host_port, 0);
  const Scenario s = test::load_text(kScenario);
  const FlashLidarParams& p = lidar_of(s);
  EXPECT_TRUE(p.bridge.enabled());
  EXPECT_EQ(p.bridge.protocol, "peregrine_udp");
  EXPECT_EQ(p.bridge.camera_port, 4950);
  EXPECT_TRUE(p.publishes_wire_format());  // a bridge publishes what goes on the wire
  EXPECT_EQ(p.wire_format, "float");
  const YAML::Node resolved = s.sensors.at(0).params.yaml();
  EXPECT_EQ(resolved["bridge"]["protocol"].as<std::string>(), "peregrine_udp");
  EXPECT_EQ(resolved["bridge"]["loss_probability"].as<double>(), 0.0);
}

TEST(PeregrineBridgeParams, FaultsAndWireFormatParse) {
  ScenarioOverrides o;
  o.set = {"sensors.lidar.bridge={protocol: none}", "sensors.lidar.wire_format=peregrine",
           "pipelines.ground_test.flight_code.run=in_process",
           "sensors.lidar.bridge.loss_probability=0.25", "sensors.lidar.bridge.delay_s=0.01"};
  const Scenario s = test::load_text(kScenario, o);
  const FlashLidarParams& p = lidar_of(s);
  EXPECT_FALSE(p.bridge.enabled());
  EXPECT_TRUE(p.publishes_wire_format());
  EXPECT_EQ(p.bridge.loss_probability, 0.25);
  EXPECT_EQ(p.bridge.delay_s, 0.01);
}

TEST(PeregrineBridgeParams, BadValuesNameTheKey) {
  const auto error = [](const std::string& set) {
    ScenarioOverrides o;
    o.set = {set};
    return test::load_error(kScenario, o);
  };
  EXPECT_NE(error("sensors.lidar.bridge.camera_address=localhost")
                .find("bridge.camera_address: must be an IPv4 address such as 127.0.0.1, got "
                      "'localhost'"),
            std::string::npos);
  EXPECT_NE(error("sensors.lidar.bridge.host_address=1.2.3").find("bridge.host_address"),
            std::string::npos);
  EXPECT_NE(error("sensors.lidar.bridge.camera_port=70000").find("bridge.camera_port"),
            std::string::npos);
  EXPECT_NE(error("sensors.lidar.bridge.loss_probability=1.5").find("bridge.loss_probability"),
            std::string::npos);
  EXPECT_NE(error("sensors.lidar.bridge.protocol=tcp").find("bridge.protocol"), std::string::npos);
  EXPECT_NE(error("sensors.lidar.wire_format=double").find("wire_format"), std::string::npos);
  EXPECT_NE(error("sensors.lidar.bridge.delay=1").find("delay_s"),
            std::string::npos);  // did-you-mean
}

TEST(PeregrineBridgeParams, Ipv4AddressesAreDottedQuads) {
  EXPECT_TRUE(is_ipv4_address("127.0.0.1"));
  EXPECT_TRUE(is_ipv4_address("0.0.0.0"));
  EXPECT_TRUE(is_ipv4_address("192.168.10.200"));
  EXPECT_FALSE(is_ipv4_address("256.0.0.1"));
  EXPECT_FALSE(is_ipv4_address("localhost"));
  EXPECT_FALSE(is_ipv4_address(""));
  EXPECT_FALSE(is_ipv4_address("::1"));
}

}  // namespace peregrine_bridge_params_test
}  // namespace vtr
