// The airborne probe-and-drogue loop (issue 6): the shipped calm scenario captures at the
// RflySimAAR defaults, its hose trail is the published one, the receiver is flown (its
// acceleration stays within the autopilot's limit) and contact pushes the drogue forward; bad
// hose input names the file, line and key.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/csv_table.h"
#include "engine/runner.h"
#include "engine/scenario_loader.h"
#include "tests/test_support.h"

namespace vtr {
namespace airborne_test {

TEST(Airborne, CalmAirCapturesAtTheRflySimDefaults) {
  const Scenario s =
      load_scenario_file(std::string(VTR_SOURCE_DIR) + "/scenarios/airborne_probe_drogue_calm.yaml",
                         ScenarioOverrides{}, test::extensions());
  std::string dir;
  const RunSummary summary = test::run_in_temp_dir(s, "airborne-calm", &dir);
  ASSERT_EQ(summary.outcome, "ok") << summary.message;
  const nlohmann::json& m = summary.metrics;
  // Captured through the paper's Hold: 10 ft of travel past the crossing, the latched drogue on
  // the probe, at the closure rate (3.048 m / ~1.2 m/s).
  EXPECT_EQ(m["outcome"], "captured") << m.dump();
  EXPECT_GE(m["hold_progress_m"].get<double>(), 3.048);
  const double to_hold_s = m["time_to_hold_s"].get<double>() - m["time_to_contact_s"].get<double>();
  EXPECT_GT(to_hold_s, 3.048 / 1.5);
  EXPECT_LT(to_hold_s, 3.048 / 1.0);
  EXPECT_EQ(m["coupling_latches"], 1);
  EXPECT_EQ(m["coupling_releases"], 0);
  EXPECT_NEAR(m["capture_radius_m"].get<double>(), 0.305 - 0.1016, 1e-12);
  EXPECT_LT(m["miss_distance_m"].get<double>(), 0.1);
  EXPECT_GE(m["closure_rate_mps_at_contact"].get<double>(), 1.0);
  EXPECT_LE(m["closure_rate_mps_at_contact"].get<double>(), 1.5);
  EXPECT_EQ(m["final_phase"], "done");
  EXPECT_GT(m["detection_rate"].get<double>(), 0.8);
  // The trail in the tanker's wing wake (the RflySimAAR figures, without a wake, are checked in
  // tests/models/hose_drogue_test.cc): the static trail in the wake's stream sampled along the
  // hose is 13.97 m aft and 5.37 m below; the receiver's bow wave, 20 m behind, moves it 3 mm.
  const nlohmann::json& trail = m["drogue_trail_m"];
  EXPECT_NEAR(trail["aft"].get<double>(), 13.974, 0.02);
  EXPECT_NEAR(trail["below"].get<double>(), 5.368, 0.02);
  EXPECT_NEAR(trail["right"].get<double>(), 0.0, 0.01);
  EXPECT_LT(m["drogue_motion_rms_m"].get<double>(), 0.01);  // calm air, before closure
  EXPECT_NEAR(m["hose_tension_tanker_n"].get<double>(), 1852.0, 30.0);

  // Contact pushes the drogue forward, and the latched drogue rides on the probe through the hold:
  // it goes at least the 10 ft the probe went (the reel takes the hose up).
  const CsvTable hose = read_csv_file(dir + "/hose.csv");
  const double contact_s = m["time_to_contact_s"].get<double>();
  const std::vector<double> t_hose = hose.numbers("t_s"), aft = hose.numbers("drogue_aft_m");
  double least_aft = 1e9;
  for (std::size_t r = 0; r < t_hose.size(); ++r)
    if (t_hose[r] > contact_s) least_aft = std::min(least_aft, aft[r]);
  EXPECT_LT(least_aft, trail["aft"].get<double>() - 3.048);

  // The receiver is flown, never placed: finite-difference acceleration within the 3 m/s^2 limit.
  const CsvTable truth = read_csv_file(dir + "/truth.csv");
  const std::vector<double> vx = truth.numbers("receiver/body.vx_mps"),
                            vy = truth.numbers("receiver/body.vy_mps"),
                            vz = truth.numbers("receiver/body.vz_mps");
  double worst = 0.0;
  for (std::size_t r = 1; r < vx.size(); ++r) {
    const Eigen::Vector3d dv(vx[r] - vx[r - 1], vy[r] - vy[r - 1], vz[r] - vz[r - 1]);
    worst = std::max(worst, dv.norm() / 0.02);
  }
  EXPECT_LT(worst, 3.2);
  EXPECT_GT(worst, 0.1);
}

// The load through the latched coupling during the calm push-in is physical and converged: the
// hose (held in tension by the reel) pulls the drogue forward, so pushing it takes less than the
// canopy drag, 0.5 rho V^2 C_d pi D^2 / 4 = 1530 N at 120 m/s and 3000 m (ISA 0.9093 kg/m^3);
// the same run at 100 solver iterations and 4 substeps gives the same median within 5 %. (A
// rigid latch joint gave 100-800 kN here at the default 10 iterations.)
TEST(Airborne, CouplingLoadIsPhysicalAndSolverConverged) {
  const double drag_n = 0.5 * 0.9093 * 120.0 * 120.0 * 0.8 * 3.14159265358979 * 0.305 * 0.305;
  std::vector<double> medians;
  for (const char* solver : {"physics.solver_iterations=10", "physics.solver_iterations=100"}) {
    ScenarioOverrides overrides;
    overrides.set = {"sensors.lidar.record=false", "record.overlay=false", solver};
    if (medians.size() == 1) overrides.set.push_back("physics.substeps=4");
    const Scenario s = load_scenario_file(
        std::string(VTR_SOURCE_DIR) + "/scenarios/airborne_probe_drogue_calm.yaml", overrides,
        test::extensions());
    const RunSummary summary = test::run_in_temp_dir(s, "airborne-coupling", nullptr);
    ASSERT_EQ(summary.outcome, "ok") << summary.message;
    const nlohmann::json& m = summary.metrics;
    ASSERT_EQ(m["coupling_latches"], 1) << m.dump();
    EXPECT_GT(m["coupling_latched_s"].get<double>(), 3.0);
    medians.push_back(m["coupling_load_median_n"].get<double>());
    std::printf("%s: coupling load median %.0f N, p95 %.0f N\n", solver, medians.back(),
                m["coupling_load_p95_n"].get<double>());
    EXPECT_GT(medians.back(), 0.05 * drag_n);
    EXPECT_LT(medians.back(), drag_n);
  }
  EXPECT_NEAR(medians[0], medians[1], 0.05 * medians[1]);
}

// Issue 18 item 5: in light Dryden turbulence (the drogue wandering 0.2-0.5 m RMS on these
// seeds) the drogue-motion Kalman filter and the tracking closure put the probe through the
// drogue plane inside R_c without leaving the tube (the guidance before it missed all three by
// 0.34-0.45 m), and the latched drogue stays on it through the 10 ft hold.
TEST(Airborne, LightTurbulenceCapturesOnThreeSeeds) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    ScenarioOverrides overrides;
    overrides.seed = seed;
    overrides.set = {"sensors.lidar.record=false", "record.overlay=false"};
    const Scenario s = load_scenario_file(
        std::string(VTR_SOURCE_DIR) + "/scenarios/airborne_probe_drogue_light.yaml", overrides,
        test::extensions());
    std::string dir;
    const RunSummary summary =
        test::run_in_temp_dir(s, "airborne-light-" + std::to_string(seed), &dir);
    ASSERT_EQ(summary.outcome, "ok") << summary.message;
    const nlohmann::json& m = summary.metrics;
    ASSERT_TRUE(m["miss_distance_m"].is_number()) << "seed " << seed << ": " << m.dump();
    EXPECT_LT(m["miss_distance_m"].get<double>(), m["capture_radius_m"].get<double>())
        << "seed " << seed;
    EXPECT_FALSE(m["left_tube"].get<bool>()) << "seed " << seed;
    EXPECT_EQ(m["outcome"], "captured") << "seed " << seed << ": " << m.dump();
    EXPECT_GT(m["drogue_motion_rms_m"].get<double>(), 0.15) << "seed " << seed;  // turbulent
    EXPECT_GE(m["closure_rate_mps_at_contact"].get<double>(), 0.7) << "seed " << seed;
    EXPECT_LE(m["closure_rate_mps_at_contact"].get<double>(), 1.7) << "seed " << seed;
  }
}

TEST(Airborne, HoseWithoutATankerIsRejectedAtItsKey) {
  const std::string dir = test::make_temp_dir("airborne-bad");
  const std::string path = dir + "/bad.yaml";
  std::ofstream(path) << "name: bad\nentities:\n  - name: hose\n    model: hose_drogue\n"
                         "    params: {tanker: tanekr}\n";
  std::string out;
  const int code = test::run_shell(std::string(VTR_BINARY) + " validate " + path + " 2>&1", &out);
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("bad.yaml:5:"), std::string::npos) << out;
  EXPECT_NE(out.find("entities.hose.params.tanker"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown entity 'tanekr' (define it above)"), std::string::npos) << out;
}

// The latched coupling's spring is explicit: one too stiff for the physics step is refused at its
// key (2e6 N/m at 2 ms on 29.5 kg: k h^2 / m = 0.27 > 0.25), and 4 substeps make it acceptable.
TEST(Airborne, CouplingTooStiffForTheStepIsRejectedAtItsKey) {
  const std::string dir = test::make_temp_dir("airborne-stiff");
  const std::string path = dir + "/stiff.yaml";
  const std::string text =
      "name: stiff\nphysics: {dt_s: 0.002SUBSTEPS}\nentities:\n"
      "  - name: tanker\n    model: tanker\n"
      "  - name: hose\n    model: hose_drogue\n"
      "    params: {tanker: tanker, coupling: {stiffness_npm: 2.0e6}}\n";
  for (const bool substeps : {false, true}) {
    std::string yaml = text;
    yaml.replace(yaml.find("SUBSTEPS"), 8, substeps ? ", substeps: 4" : "");
    std::ofstream(path) << yaml;
    std::string out;
    const int code = test::run_shell(std::string(VTR_BINARY) + " validate " + path + " 2>&1", &out);
    if (substeps) {
      EXPECT_EQ(code, 0) << out;
      continue;
    }
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("stiff.yaml:8:"), std::string::npos) << out;
    EXPECT_NE(out.find("entities.hose.params.coupling.stiffness_npm"), std::string::npos) << out;
    EXPECT_NE(out.find("too stiff for the physics step"), std::string::npos) << out;
  }
}

}  // namespace airborne_test
}  // namespace vtr
