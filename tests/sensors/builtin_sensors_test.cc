// The built-in sensor registry (sensors/builtin_sensors.h): exactly the shipped sensor types, each
// complete, publishing the output kinds that SensorOutputs names, and each type's declared
// parameters describable, with described defaults equal to what resolving a minimal item gives.
#include "sensors/builtin_sensors.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/input_error.h"
#include "engine/params.h"
#include "engine/sensor_outputs.h"
#include "sensors/flash_lidar_params.h"
#include "tests/test_support.h"

namespace vtr {
namespace builtin_sensors_test {

Extensions registered() {
  Extensions e;
  register_builtin_sensors(e);
  return e;
}

// The scenario loaded so far: dt 0.002 s (500 Hz, which 25 Hz divides) and an entity to ride on.
Scenario scenario_so_far() {
  Scenario s;
  s.physics.dt_s = 0.002;
  s.materials["default"] = MaterialSpec{};
  EntitySpec robot;
  robot.name = "robot";
  robot.shape = ShapeSpec{};
  s.entities.push_back(robot);
  return s;
}

ConfigNode item_node(const std::string& yaml) {
  auto doc = std::make_shared<ConfigDocument>();
  doc->file = "test.yaml";
  return ConfigNode(YAML::Load(yaml), "sensors.lidar", doc);
}

const char* const kMinimalItem = "{name: lidar, type: flash_lidar, mount: {entity: robot}}";

TEST(BuiltinSensors, RegistersExactlyTheShippedSensorTypes) {
  const Extensions e = registered();
  EXPECT_EQ(e.sensors.names(), (std::vector<std::string>{"camera", "flash_lidar", "rgbd"}));
  EXPECT_TRUE(e.models.names().empty());
  EXPECT_TRUE(e.pipelines.names().empty());
}

TEST(BuiltinSensors, FlashLidarIsACompleteSensorType) {
  const Extensions e = registered();
  const ComponentType* type = e.sensors.find("flash_lidar");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->name, "flash_lidar");
  EXPECT_FALSE(type->description.empty());
  EXPECT_TRUE(static_cast<bool>(type->resolve));
  EXPECT_TRUE(static_cast<bool>(type->describe));
  EXPECT_TRUE(static_cast<bool>(type->create_sensor));
  EXPECT_FALSE(static_cast<bool>(type->create_pipeline));  // a sensor, not a pipeline
  // The kinds it publishes are the SensorOutputs names of the frame and its truth.
  const std::vector<std::string> kinds = {OutputKind<FlashLidarFrame>::name,
                                          OutputKind<FlashLidarTruth>::name};
  EXPECT_EQ(type->outputs, kinds);
  EXPECT_EQ(type->outputs, (std::vector<std::string>{"lidar_frame", "lidar_truth"}));
}

TEST(BuiltinSensors, EveryDeclaredParameterIsDescribedOnce) {
  const Extensions e = registered();
  for (const std::string& name : e.sensors.names()) {
    const std::vector<ParamRow> rows = e.sensors.find(name)->describe();
    ASSERT_FALSE(rows.empty()) << name;
    std::set<std::string> keys;
    for (const ParamRow& row : rows) {
      EXPECT_TRUE(keys.insert(row.key).second) << name << ": " << row.key << " listed twice";
      EXPECT_FALSE(row.type.empty()) << name << "." << row.key;
      EXPECT_FALSE(row.doc.empty()) << name << "." << row.key;
      EXPECT_NE(row.key, "name") << name;  // name and type are the list item's, not the type's
      EXPECT_NE(row.key, "type") << name;
    }
  }
}

TEST(BuiltinSensors, DescribedDefaultsAreWhatResolvingAMinimalItemGives) {
  const Extensions e = registered();
  const Scenario scenario = scenario_so_far();
  const ComponentType* type = e.sensors.find("flash_lidar");
  ASSERT_NE(type, nullptr);
  ParamSet resolved;
  ASSERT_NO_THROW(resolved = type->resolve(item_node(kMinimalItem), scenario));
  ASSERT_TRUE(resolved.holds<FlashLidarParams>());
  EXPECT_EQ(resolved.get<FlashLidarParams>().mount_entity, "robot");
  const YAML::Node yaml = resolved.yaml();
  std::set<std::string> emitted;
  test::dotted_keys(yaml, "", emitted);
  std::set<std::string> described;
  for (const ParamRow& row : type->describe()) {
    if (row.type == "number (optional)" && row.default_value.empty()) continue;
    described.insert(row.key);
    const YAML::Node value = test::node_at_path(yaml, row.key);
    ASSERT_TRUE(value.IsDefined()) << row.key;
    if (row.type == "number" || row.type == "integer") {
      EXPECT_DOUBLE_EQ(value.as<double>(), YAML::Load(row.default_value).as<double>())
          << row.key << " described " << row.default_value;
    } else if (row.type == "bool" || row.type == "choice" || row.type == "text" ||
               row.type == "material") {
      EXPECT_EQ(value.as<std::string>(), row.default_value) << row.key;
    } else if (value.IsSequence()) {  // [x, y, z] and the custom [a, b] keys
      const YAML::Node d = YAML::Load(row.default_value);
      ASSERT_TRUE(d.IsSequence()) << row.key << " described " << row.default_value;
      ASSERT_EQ(d.size(), value.size()) << row.key;
      for (std::size_t i = 0; i < d.size(); ++i)
        EXPECT_DOUBLE_EQ(value[i].as<double>(), d[i].as<double>()) << row.key << "[" << i << "]";
    }
  }
  EXPECT_EQ(described, emitted);
}

TEST(BuiltinSensors, ResolvingNeedsTheMountAndRejectsUnknownKeys) {
  const Extensions e = registered();
  const Scenario scenario = scenario_so_far();
  const ComponentType* type = e.sensors.find("flash_lidar");
  ASSERT_NE(type, nullptr);
  try {
    type->resolve(item_node("{name: lidar, type: flash_lidar, mount: {entity: robt}}"), scenario);
    ADD_FAILURE() << "accepted an unknown mount entity";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key_path(), "sensors.lidar.mount.entity");
    EXPECT_NE(error.message().find("did you mean 'robot'"), std::string::npos) << error.what();
  }
  try {
    type->resolve(
        item_node("{name: lidar, type: flash_lidar, mount: {entity: robot}, rate_hx: 10}"),
        scenario);
    ADD_FAILURE() << "accepted an unknown key";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key_path(), "sensors.lidar.rate_hx");
    EXPECT_NE(error.message().find("did you mean 'rate_hz'"), std::string::npos) << error.what();
  }
}

}  // namespace builtin_sensors_test
}  // namespace vtr
