// Atomic outputs and the run directory layout, including runs that fail at run time.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/runner.h"
#include "engine/spawn.h"
#include "tests/test_support.h"

namespace vtr {
namespace recorder_test {

namespace fs = std::filesystem;

TEST(AtomicFile, StreamedFileAppearsOnlyOnCommit) {
  const std::string dir = test::make_temp_dir("stream");
  {
    StreamedFile file(dir + "/rows.csv");
    file.stream() << "a,b\n1,2\n";
    EXPECT_FALSE(fs::exists(dir + "/rows.csv"));
    EXPECT_TRUE(fs::exists(dir + "/rows.csv.partial"));
    file.commit();
  }
  EXPECT_EQ(test::read_file(dir + "/rows.csv"), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(dir + "/rows.csv.partial"));
  write_file_atomic(dir + "/x.json", "{}\n");
  EXPECT_EQ(test::read_file(dir + "/x.json"), "{}\n");
  EXPECT_FALSE(fs::exists(dir + "/x.json.tmp"));
}

TEST(Recorder, TruthCsvLayoutAndRate) {
  const Scenario s = test::load_text(R"(
name: layout
duration_s: 0.1
physics: {dt_s: 0.001}
entities:
  - name: floor
    shape: {plane: {}}
  - name: ball
    shape: {sphere: {radius_m: 0.1}}
    pose: {xyz_m: [0, 0, 5]}
    mass_kg: 1
record: {truth_rate_hz: 100}
)");
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(s, "layout", &dir);
  EXPECT_EQ(summary.outcome, "ok");
  std::istringstream csv(test::read_file(dir + "/truth.csv"));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(
      header,
      "t_s,ball.x_m,ball.y_m,ball.z_m,ball.qw,ball.qx,ball.qy,ball.qz,ball.vx_mps,ball.vy_mps,"
      "ball.vz_mps,air.u_mps,air.v_mps,air.w_mps");  // the static floor is not a moving body and
                                                     // has no columns
  int rows = 0;
  std::string last;
  while (std::getline(csv, row)) {
    ++rows;
    last = row;
  }
  EXPECT_EQ(rows, 11);  // t = 0, 0.01, ..., 0.1 at 100 Hz
  EXPECT_EQ(last.substr(0, 4), "0.1,");
  const auto summary_json = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  for (const char* key :
       {"vtr_version", "scenario", "description", "seed", "sim_time_s", "wall_time_s",
        "real_time_factor", "steps", "outcome", "metrics", "frames"}) {
    EXPECT_TRUE(summary_json.contains(key)) << key;
  }
  EXPECT_EQ(summary_json["steps"], 100);
  EXPECT_TRUE(fs::exists(dir + "/scenario.resolved.yaml"));
}

TEST(Recorder, NonFiniteStateEndsTheRunWithAnError) {
  // Valid but absurd input: the first step overflows the velocity to infinity.
  const Scenario s = test::load_text(R"(
name: overflow
duration_s: 3
physics: {dt_s: 1, gravity_mps2: [0, 0, 1.0e308]}
world:
  bounds_m: {min: [-1.0e308, -1.0e308, -1.0e308], max: [1.0e308, 1.0e308, 1.0e308]}
entities:
  - name: rock
    shape: {sphere: {radius_m: 0.1}}
    mass_kg: 1
    velocity: {linear_mps: [0, 0, 1.0e308]}
record: {truth_rate_hz: 1}
)");
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(s, "overflow", &dir);
  EXPECT_EQ(summary.outcome, "error");
  EXPECT_EQ(summary.steps, 1);
  EXPECT_NE(summary.message.find("body 'rock' was dropped by Bullet at t = 1 s"), std::string::npos)
      << summary.message;
  EXPECT_EQ(test::read_file(dir + "/truth.csv").find("inf"), std::string::npos);  // never recorded
  // A NaN that reaches a body's state is caught by the same check.
  World world(s.physics);
  spawn_entities(s, test::extensions(), world);
  world.bullet_body(0)->setLinearVelocity(btVector3(0, std::nan(""), 0));
  try {
    check_world_health(world, s.world);
    ADD_FAILURE() << "no failure for a NaN velocity";
  } catch (const RunFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("body 'rock' has a non-finite state (NaN/Inf)"),
              std::string::npos);
  }
}

// Loading refuses a mount on a part the model does not build (tests/engine/params_test.cc); a
// scenario changed in code after loading (here the room loses its ceiling under the sensor) is
// still caught when the run starts, and fails it cleanly.
TEST(Recorder, SensorOnAMissingModelPartFailsTheRunCleanly) {
  Scenario s = test::load_text(R"(
name: nopart
duration_s: 0.1
entities:
  - name: room
    model: conference_room
    params: {ceiling: true}
sensors:
  - name: lidar
    type: flash_lidar
    mount: {entity: room/ceiling}
)");
  const Scenario no_ceiling =
      test::load_text("name: no_ceiling\nentities:\n  - name: room\n    model: conference_room\n");
  s.entities[0].params = no_ceiling.entities[0].params;
  s.entities[0].parts = no_ceiling.entities[0].parts;
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(s, "nopart", &dir);
  EXPECT_EQ(summary.outcome, "error");
  EXPECT_NE(summary.message.find("mount entity 'room/ceiling' is not a body"), std::string::npos)
      << summary.message;
  EXPECT_TRUE(fs::exists(dir + "/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/truth.csv"));
}

TEST(Recorder, BoundsFailureKeepsEverythingWrittenSoFar) {
  const Scenario s = test::load_text(R"(
name: escape
duration_s: 5
physics: {dt_s: 0.01}
world:
  bounds_m: {min: [-10, -10, -10], max: [10, 10, 10]}
entities:
  - name: rocket
    shape: {sphere: {radius_m: 0.1}}
    mass_kg: 1
    velocity: {linear_mps: [0, 0, 4]}
record: {truth_rate_hz: 100}
)");
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(s, "escape", &dir);
  EXPECT_EQ(summary.outcome, "error");
  EXPECT_EQ(exit_code_for(summary), 1);
  EXPECT_NE(summary.message.find("body 'rocket' left the world bounds"), std::string::npos)
      << summary.message;
  // The apex v^2 / (2 g) = 0.82 m stays inside; the body leaves through z = -10. Reference: the
  // first step with z < -10 under Bullet's semi-implicit Euler.
  int n = 0;
  double z = 0, v = 4;
  while (z >= -10) {
    v -= 9.80665 * 0.01;
    z += v * 0.01;
    ++n;
  }
  EXPECT_EQ(summary.steps, n);
  std::istringstream csv(test::read_file(dir + "/truth.csv"));
  std::string row;
  int rows = -1;  // header
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, n);  // t = 0 .. the last in-bounds step; the failing state is not a truth row
  const auto summary_json = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary_json["outcome"], "error");
  const std::string events = test::read_file(dir + "/events.jsonl");
  EXPECT_NE(events.find("\"type\":\"error\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/truth.csv.partial"));
}

}  // namespace recorder_test
}  // namespace vtr
