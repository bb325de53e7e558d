// seed 003's stereo pose pipeline end to end on the shipped pseudo-receiver scenarios (EO and IR),
// shortened to the last metres of the approach: the pose error against truth within 5 m of the
// left camera, and identical outputs for the same seed (label: integration).
#include "pipelines/stereo_pose_pipeline.h"

#include <gtest/gtest.h>

#include "engine/input_error.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace stereo_pose_pipeline_test {

// The receiver starts 5.6 m from the cameras and drives 2.2 m towards them at 1 m/s: 12 frames
// at 5 Hz, the last 9 within 5 m.
ScenarioOverrides short_approach() {
  ScenarioOverrides o;
  o.set = {"duration_s=2.2",
           "entities.receiver.pose.xyz_m=[6.2, 0, 1.5]",
           "entities.receiver.params.approach_distance_m=2.2",
           "entities.receiver.params.start_delay_s=0",
           "pipelines.pose.expected_xyz_m=[5.6, 0, 1.3]",
           "sensors.eo.record=false"};
  return o;
}

RunSummary run_shipped(const std::string& file, ScenarioOverrides o, const std::string& tag,
                       std::string* dir = nullptr) {
  const Scenario s =
      load_scenario_file(std::string(VTR_SOURCE_DIR) + "/scenarios/" + file, o, test::extensions());
  return test::run_in_temp_dir(s, tag, dir);
}

TEST(StereoPose, EoPairWithinFiveMetres) {
  const RunSummary r = run_shipped("stereo_pseudo_receiver_eo.yaml", short_approach(), "eo");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  const nlohmann::json& m = r.metrics;
  ASSERT_GT(m["frames_within"].get<int>(), 5);
  EXPECT_EQ(m["estimate_rate"].get<double>(), 1.0);
  EXPECT_LT(m["position_error_m_max"].get<double>(), 0.10) << m.dump(1);
  EXPECT_LT(m["angle_error_deg_max"].get<double>(), 2.0) << m.dump(1);
}

TEST(StereoPose, IrPairWithinFiveMetres) {
  ScenarioOverrides o = short_approach();
  o.set.back() = "sensors.ir.record=false";
  const RunSummary r = run_shipped("stereo_pseudo_receiver_ir.yaml", o, "ir");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  const nlohmann::json& m = r.metrics;
  ASSERT_GT(m["frames_within"].get<int>(), 5);
  EXPECT_LT(m["position_error_m_max"].get<double>(), 0.10) << m.dump(1);
  EXPECT_LT(m["angle_error_deg_max"].get<double>(), 2.0) << m.dump(1);
}

TEST(StereoPose, AMonoCameraAndATooSmallBlockAreRefusedAtLoad) {
  const std::string file =
      std::string(VTR_SOURCE_DIR) + "/scenarios/stereo_pseudo_receiver_eo.yaml";
  ScenarioOverrides o;
  o.set = {"sensors.eo.stereo=null"};
  try {
    load_scenario_file(file, o, test::extensions());
    ADD_FAILURE() << "a mono camera was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pipelines.pose.sensor: sensor 'eo' is a mono camera"),
              std::string::npos)
        << e.what();
  }
  o.set = {"pipelines.pose.stereo.block_size=3"};
  try {
    load_scenario_file(file, o, test::extensions());
    ADD_FAILURE() << "block_size 3 was accepted for bm";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block_size: cv::StereoBM needs at least 5"),
              std::string::npos)
        << e.what();
  }
}

// On the IR pair, which also runs it under the sanitizers (golden_outputs holds the EO outputs).
TEST(StereoPose, SameSeedSameEstimates) {
  ScenarioOverrides o = short_approach();
  o.set[0] = "duration_s=0.4";
  o.set.back() = "sensors.ir.record=false";
  std::string a, b;
  run_shipped("stereo_pseudo_receiver_ir.yaml", o, "det-a", &a);
  run_shipped("stereo_pseudo_receiver_ir.yaml", o, "det-b", &b);
  const std::string estimates = test::read_file(a + "/estimates.csv");
  EXPECT_GT(estimates.size(), 100u);
  EXPECT_EQ(test::read_file(b + "/estimates.csv"), estimates);
}

}  // namespace stereo_pose_pipeline_test
}  // namespace vtr
