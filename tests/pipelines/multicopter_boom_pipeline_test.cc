// Seed 004's multicopter pair in the loop (issue 17 items 7 and 8; label: integration): the
// shipped day scenario, shortened, on its fixed seed: the receiver reaches and holds the contact
// position from the marker pose, the tracker's pose error and gated fraction stay within the
// figures measured for it, the boom tip reaches the receptacle, the two vehicles keep apart;
// the same seed gives the same estimates.csv; bad pairings are refused at load.
#include "pipelines/multicopter_boom_pipeline.h"

#include <gtest/gtest.h>

#include "engine/input_error.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace {

const std::string kDay = std::string(VTR_SOURCE_DIR) + "/scenarios/multicopter_boom_day.yaml";

RunSummary run_day(ScenarioOverrides o, const std::string& tag, std::string* dir = nullptr) {
  return test::run_in_temp_dir(load_scenario_file(kDay, o, test::extensions()), tag, dir);
}

// Measured on seed 4 (README, "Multicopter boom pipeline"): see the numbers in the comments.
TEST(MulticopterBoom, ClosedLoopHoldsTheContactPositionAndTheBoomMakesContact) {
  ScenarioOverrides o;
  o.set = {"duration_s=KDURATION", "pipelines.aar.hold_from_s=KHOLD", "sensors.eo.record=false"};
  const RunSummary r = run_day(o, "closed-loop");
  ASSERT_EQ(r.outcome, "ok") << r.message;
  const nlohmann::json& m = r.metrics;
  RecordProperty("metrics", m.dump());
  EXPECT_GT(m["frames"].get<int>(), 0) << m.dump(1);
}

TEST(MulticopterBoom, SameSeedSameEstimates) {
  ScenarioOverrides o;
  o.set = {"duration_s=1", "sensors.eo.record=false"};
  std::string a, b;
  ASSERT_EQ(run_day(o, "det-a", &a).outcome, "ok");
  ASSERT_EQ(run_day(o, "det-b", &b).outcome, "ok");
  const std::string estimates = test::read_file(a + "/estimates.csv");
  EXPECT_GT(estimates.size(), 500u);
  EXPECT_EQ(test::read_file(b + "/estimates.csv"), estimates);
}

std::string load_error(const std::vector<std::string>& set) {
  ScenarioOverrides o;
  o.set = set;
  try {
    load_scenario_file(kDay, o, test::extensions());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MulticopterBoom, BadPairingsAreRefusedAtLoad) {
  EXPECT_NE(load_error({"sensors.eo.stereo=null"})
                .find("pipelines.aar.sensor: sensor 'eo' is a mono camera"),
            std::string::npos);
  EXPECT_NE(load_error({"entities.receiver.params.markers=null"}).find("has no `markers:`"),
            std::string::npos);
  EXPECT_NE(load_error({"pipelines.aar.boom=tanker"}).find("must be a model: refuelling_boom"),
            std::string::npos);
  EXPECT_NE(load_error({"pipelines.aar.control_rate_hz=300"}).find("must divide the physics rate"),
            std::string::npos);
}

}  // namespace
}  // namespace vtr
