// Bad `drogue_ground_test` and `ground_robot` input: FILE:LINE:COL, the key path, what is wrong.
#include <gtest/gtest.h>

#include "tests/test_support.h"

namespace vtr {
namespace ground_test_pipeline_test {

// mount_part: the robot's part the LiDAR rides on (one that robot_model has).
std::string scenario(const std::string& pipeline_extra,
                     const std::string& robot_model = "ground_robot",
                     const std::string& mount_part = "head") {
  return R"(name: gt
materials:
  tape: {retroreflective: true}
entities:
  - name: robot
    model: )" +
         robot_model + R"(
  - name: drogue
    model: mock_drogue
    params: {tape_material: tape}
sensors:
  - name: lidar
    type: flash_lidar
    mount: {entity: robot/)" +
         mount_part + R"(}
pipelines:
  - name: gt
    type: drogue_ground_test
    sensor: lidar
    robot: robot
    drogue: drogue
)" + pipeline_extra;
}

void expect_error(const std::string& yaml, const std::string& where, const std::string& what) {
  const std::string m = test::load_error(yaml);
  EXPECT_EQ(m.rfind(where, 0), 0u) << m;
  EXPECT_NE(m.find(what), std::string::npos) << m;
}

TEST(DrogueGroundTestValidation, AValidPipelineResolvesEveryDefault) {
  const Scenario s = test::load_text(scenario(""));
  ASSERT_EQ(s.pipelines.size(), 1u);
  EXPECT_EQ(s.pipelines[0].params.yaml()["perception"]["method"].as<std::string>(),
            "taubin_newton");
  EXPECT_NEAR(s.pipelines[0].params.yaml()["catch"]["capture_radius_m"].as<double>(), 0.2413,
              1e-12);
  EXPECT_NEAR(s.pipelines[0].params.yaml()["guidance"]["closure_speed_mps"].as<double>(), 0.4572,
              1e-12);
}

TEST(DrogueGroundTestValidation, UnknownMethodNamesTheKeyAndSuggests) {
  expect_error(scenario("    perception: {method: taubin_newtn}\n"), "test.yaml:20:26:",
               "pipelines.gt.perception.method: unknown value 'taubin_newtn' (did you mean "
               "'taubin_newton'?)");
}

TEST(DrogueGroundTestValidation, RobotMustBeAGroundRobot) {
  expect_error(scenario("", "conference_room", "floor"), "test.yaml:18:12:",
               "pipelines.gt.robot: entity 'robot' must be a model: ground_robot");
}

TEST(DrogueGroundTestValidation, StationsMustBeOrdered) {
  expect_error(scenario("    guidance: {precontact_distance_m: 30}\n"), "test.yaml:20:39:",
               "pipelines.gt.guidance.precontact_distance_m: must be less than trail_distance_m");
}

TEST(DrogueGroundTestValidation, GroundRobotParamsAreChecked) {
  const std::string m = test::load_error(
      "name: r\nentities:\n  - name: robot\n    model: ground_robot\n    params: {lift_initial_m: "
      "0.6}\n");
  EXPECT_NE(m.find("test.yaml:5:"), std::string::npos) << m;
  EXPECT_NE(m.find("entities.robot.params.lift_initial_m: must lie in [0, lift_travel_m]"),
            std::string::npos)
      << m;
}

}  // namespace ground_test_pipeline_test
}  // namespace vtr
