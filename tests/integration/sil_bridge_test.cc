// Software in the loop (issue 21): vtr plays the Peregrine camera and the ground robot, the
// flight code runs in a separate vtr-onboard process. Both are real processes on loopback, with
// ports the OS chooses (written to the run's onboard.json); every wait is bounded.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_support.h"

namespace vtr {
namespace sil_bridge_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;
const std::string kOnboard = VTR_ONBOARD_BINARY;

// Starts `binary ARGS...` with stdout and stderr to files; returns its pid (-1 on failure).
pid_t spawn(const std::string& binary, const std::vector<std::string>& args,
            const std::string& log_prefix) {
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, (log_prefix + ".out").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (log_prefix + ".err").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The exit code of `pid`, waiting at most limit_s (then it is killed: a hang is a failure).
int wait_exit_code(pid_t pid, double limit_s = 300.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "process " << pid << " did not end within " << limit_s << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool wait_for_file(const std::string& path, double limit_s = 120.0) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (!fs::exists(path)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

nlohmann::json summary_of(const std::string& run_dir) {
  return nlohmann::json::parse(test::read_file(run_dir + "/summary.json"));
}

// `vtr run ground_test_sil` with OS-chosen ports and the extra settings.
std::vector<std::string> sil_args(const std::string& run_dir,
                                  const std::vector<std::string>& sets) {
  std::vector<std::string> args = {"run",   "ground_test_sil",
                                   "--out", run_dir,
                                   "--set", "sensors.lidar.bridge.camera_port=0",
                                   "--set", "pipelines.ground_test.flight_code.vehicle_port=0"};
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  return args;
}

struct SilRun {
  int vtr_exit = -1;
  int onboard_exit = -1;
};

// Runs vtr and, once its onboard.json exists, vtr-onboard; waits for both.
SilRun run_sil_pair(const std::string& dir, const std::vector<std::string>& sets) {
  SilRun r;
  const pid_t vtr = spawn(kVtr, sil_args(dir + "/run", sets), dir + "/vtr");
  EXPECT_GT(vtr, 0);
  if (!wait_for_file(dir + "/run/onboard.json")) {
    ADD_FAILURE() << "vtr wrote no onboard.json: " << test::read_file(dir + "/vtr.err");
    r.vtr_exit = wait_exit_code(vtr);
    return r;
  }
  const pid_t onboard = spawn(kOnboard, {"--config", dir + "/run/onboard.json"}, dir + "/onboard");
  EXPECT_GT(onboard, 0);
  r.onboard_exit = wait_exit_code(onboard);
  r.vtr_exit = wait_exit_code(vtr);
  return r;
}

TEST(SilBridge, LockstepIsTheInProcessRunOfTheSameFrames) {
  const std::string dir = test::make_temp_dir("sil-lockstep");
  const SilRun sil = run_sil_pair(dir, {"duration_s=12"});
  ASSERT_EQ(sil.vtr_exit, 0) << test::read_file(dir + "/vtr.err");
  ASSERT_EQ(sil.onboard_exit, 0) << test::read_file(dir + "/onboard.err");
  // The reference: the flight code in process, fed the frames as the wire carries them.
  const pid_t in_process = spawn(
      kVtr,
      {"run", "ground_test_sil", "--out", dir + "/in_process", "--set", "duration_s=12", "--set",
       "sensors.lidar.bridge.protocol=none", "--set", "sensors.lidar.wire_format=peregrine",
       "--set", "pipelines.ground_test.flight_code.run=in_process"},
      dir + "/in_process");
  ASSERT_EQ(wait_exit_code(in_process), 0) << test::read_file(dir + "/in_process.err");
  const std::string truth = test::read_file(dir + "/run/truth.csv");
  EXPECT_GT(std::count(truth.begin(), truth.end(), '\n'), 500);
  EXPECT_TRUE(truth == test::read_file(dir + "/in_process/truth.csv"))
      << "truth.csv of the SIL run differs from the in-process run";
  const auto sil_summary = summary_of(dir + "/run");
  const auto in_summary = summary_of(dir + "/in_process");
  EXPECT_EQ(sil_summary["metrics"]["final_phase"], in_summary["metrics"]["final_phase"]);
  EXPECT_EQ(sil_summary["metrics"]["outcome"], in_summary["metrics"]["outcome"]);
  const auto& bridge = sil_summary["metrics"]["bridge"];
  // 12 s at 25 Hz: frames 0..300, each sent as 11 packets, each answered with a command.
  EXPECT_EQ(bridge["frames_sent"], 301);
  EXPECT_EQ(bridge["answers"], 301);
  EXPECT_EQ(bridge["frames_skipped_by_host"], 0);
  EXPECT_EQ(bridge["camera_packets_sent"], 301 * 11);
  EXPECT_EQ(bridge["host_frames_completed"], 301);
  EXPECT_EQ(bridge["host_frames_dropped"], 0);
  EXPECT_EQ(bridge["commands_late"], 0);
  // bridge.csv: one row per frame, every one a command.
  const std::string rows = test::read_file(dir + "/run/bridge.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 302);
  EXPECT_EQ(rows.find(",skipped,"), std::string::npos);
}

TEST(SilBridge, AirborneLockstepIsTheInProcessRunOfTheSameFrames) {
  // The probe-and-drogue guidance in vtr-onboard: receiver_feedback out (navigation, the LiDAR's
  // pose as a rotation matrix), receiver_command back; 8 s reaches the closure.
  const std::string dir = test::make_temp_dir("sil-airborne");
  const std::vector<std::string> common = {"run", "airborne_probe_drogue_calm", "--set",
                                           "duration_s=8"};
  std::vector<std::string> sil = common;
  sil.insert(sil.end(), {"--out", dir + "/run", "--set",
                         "sensors.lidar.bridge={protocol: peregrine_udp, camera_port: 0}", "--set",
                         "pipelines.refuel.flight_code={run: onboard, vehicle_port: 0}"});
  const pid_t vtr = spawn(kVtr, sil, dir + "/vtr");
  ASSERT_GT(vtr, 0);
  ASSERT_TRUE(wait_for_file(dir + "/run/onboard.json")) << test::read_file(dir + "/vtr.err");
  const pid_t onboard = spawn(kOnboard, {"--config", dir + "/run/onboard.json"}, dir + "/onboard");
  EXPECT_EQ(wait_exit_code(onboard), 0) << test::read_file(dir + "/onboard.err");
  ASSERT_EQ(wait_exit_code(vtr), 0) << test::read_file(dir + "/vtr.err");
  std::vector<std::string> in_process = common;
  in_process.insert(in_process.end(),
                    {"--out", dir + "/in_process", "--set", "sensors.lidar.wire_format=peregrine"});
  ASSERT_EQ(wait_exit_code(spawn(kVtr, in_process, dir + "/in_process")), 0)
      << test::read_file(dir + "/in_process.err");
  EXPECT_TRUE(test::read_file(dir + "/run/truth.csv") ==
              test::read_file(dir + "/in_process/truth.csv"))
      << "truth.csv of the airborne SIL run differs from the in-process run";
  const auto sil_metrics = summary_of(dir + "/run")["metrics"];
  const auto in_metrics = summary_of(dir + "/in_process")["metrics"];
  EXPECT_EQ(sil_metrics["final_phase"], "closure");
  EXPECT_EQ(sil_metrics["final_phase"], in_metrics["final_phase"]);
  EXPECT_EQ(sil_metrics["closure_started_s"], in_metrics["closure_started_s"]);
  EXPECT_EQ(sil_metrics["bridge"]["answers"], 201);  // 8 s at 25 Hz
  EXPECT_EQ(sil_metrics["bridge"]["host_commands_sent"], 201);
}

TEST(SilBridge, TenPercentPacketLossCompletesWithTheFramesCounted) {
  const std::string dir = test::make_temp_dir("sil-loss");
  const SilRun sil = run_sil_pair(dir, {"duration_s=4", "sensors.lidar.bridge.loss_probability=0.1",
                                        "pipelines.ground_test.flight_code.frame_wait_s=0.02"});
  ASSERT_EQ(sil.vtr_exit, 0) << test::read_file(dir + "/vtr.err");
  ASSERT_EQ(sil.onboard_exit, 0) << test::read_file(dir + "/onboard.err");
  const auto bridge = summary_of(dir + "/run")["metrics"]["bridge"];
  const double frames = bridge["frames_sent"].get<double>();
  EXPECT_EQ(frames, 101);  // 4 s at 25 Hz
  // Every packet is lost with p = 0.1: a binomial count over 11 packets per frame (4 sigma).
  const double packets = 11 * frames;
  const double lost = bridge["camera_packets_lost"].get<double>();
  EXPECT_NEAR(lost, 0.1 * packets, 4 * std::sqrt(packets * 0.1 * 0.9));
  EXPECT_EQ(bridge["camera_packets_sent"].get<double>(), packets - lost);
  // A frame is complete with p = 0.9^11 = 0.314; the others are skipped by the host: dropped
  // incomplete (some packets came) or never seen (none came).
  const double complete = bridge["host_frames_completed"].get<double>();
  const double p = std::pow(0.9, 11);
  EXPECT_NEAR(complete, p * frames, 4 * std::sqrt(frames * p * (1 - p)));
  EXPECT_EQ(bridge["answers"].get<double>(), frames);
  EXPECT_EQ(bridge["frames_skipped_by_host"].get<double>() + complete, frames);
  EXPECT_LE(bridge["host_frames_dropped"].get<double>(),
            bridge["frames_skipped_by_host"].get<double>());
  EXPECT_GT(bridge["host_frames_dropped"].get<double>(), 0);
}

// Starts a 60 s lockstep pair, lets it fly a while, sends `signal` to vtr-onboard and returns both
// exit codes (vtr-onboard's, vtr's).
std::pair<int, int> signal_onboard_mid_run(const std::string& dir, int signal,
                                           const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"duration_s=60"};
  all.insert(all.end(), sets.begin(), sets.end());
  const pid_t vtr = spawn(kVtr, sil_args(dir + "/run", all), dir + "/vtr");
  EXPECT_GT(vtr, 0);
  EXPECT_TRUE(wait_for_file(dir + "/run/onboard.json"));
  const pid_t onboard = spawn(kOnboard, {"--config", dir + "/run/onboard.json"}, dir + "/onboard");
  EXPECT_GT(onboard, 0);
  // Its log names the camera once it has configured it; then 0.3 s of flight.
  for (int i = 0; i < 2000 &&
                  test::read_file(dir + "/onboard.err").find("clock lockstep") == std::string::npos;
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(onboard, signal);
  const int onboard_exit = wait_exit_code(onboard);
  return {onboard_exit, wait_exit_code(vtr)};
}

TEST(SilBridge, AKilledOnboardProcessEndsTheRunWithAnError) {
  const std::string dir = test::make_temp_dir("sil-killed");
  const auto [onboard_exit, vtr_exit] = signal_onboard_mid_run(
      dir, SIGKILL, {"pipelines.ground_test.flight_code.command_timeout_s=1"});
  EXPECT_EQ(onboard_exit, 128 + SIGKILL);
  EXPECT_EQ(vtr_exit, 1);
  const auto summary = summary_of(dir + "/run");
  EXPECT_EQ(summary["outcome"], "error");
  const std::string message = summary["message"];
  EXPECT_NE(message.find("vtr-onboard"), std::string::npos) << message;
  EXPECT_NE(message.find("no answer to frame"), std::string::npos) << message;
  // What was recorded is on disk and complete.
  EXPECT_TRUE(fs::exists(dir + "/run/truth.csv"));
  EXPECT_TRUE(fs::exists(dir + "/run/bridge.csv"));
  EXPECT_FALSE(fs::exists(dir + "/run/truth.csv.partial"));
}

TEST(SilBridge, AnOnboardProcessThatStopsTheCameraEndsTheRunWithAnError) {
  // SIGTERM: vtr-onboard terminates run-at-rate (Table 3) and exits; the run must not go on
  // without its flight code.
  const std::string dir = test::make_temp_dir("sil-terminated");
  const auto [onboard_exit, vtr_exit] = signal_onboard_mid_run(dir, SIGTERM, {});
  EXPECT_EQ(onboard_exit, 130);
  EXPECT_EQ(vtr_exit, 1);
  const auto summary = summary_of(dir + "/run");
  EXPECT_EQ(summary["outcome"], "error");
  const std::string message = summary["message"];
  EXPECT_NE(message.find("vtr-onboard terminated the camera's run-at-rate"), std::string::npos)
      << message;
}

TEST(SilBridge, NoOnboardProcessTimesOutWithAClearMessage) {
  const std::string dir = test::make_temp_dir("sil-absent");
  const pid_t vtr = spawn(
      kVtr, sil_args(dir + "/run", {"pipelines.ground_test.flight_code.connect_timeout_s=0.3"}),
      dir + "/vtr");
  ASSERT_GT(vtr, 0);
  EXPECT_EQ(wait_exit_code(vtr), 1);
  const auto summary = summary_of(dir + "/run");
  EXPECT_EQ(summary["outcome"], "error");
  const std::string message = summary["message"];
  EXPECT_NE(message.find("vtr-onboard did not connect within 0.3 s"), std::string::npos) << message;
  EXPECT_NE(message.find("onboard.json"), std::string::npos) << message;
}

TEST(SilBridge, FreeRunningMeasuresEveryFramesLatency) {
  const std::string dir = test::make_temp_dir("sil-free");
  const SilRun sil =
      run_sil_pair(dir, {"duration_s=2", "pipelines.ground_test.flight_code.mode=free_running",
                         "pipelines.ground_test.flight_code.real_time_factor=2"});
  ASSERT_EQ(sil.vtr_exit, 0) << test::read_file(dir + "/vtr.err");
  ASSERT_EQ(sil.onboard_exit, 0) << test::read_file(dir + "/onboard.err");
  const auto summary = summary_of(dir + "/run");
  const auto& bridge = summary["metrics"]["bridge"];
  EXPECT_EQ(bridge["mode"], "free_running");
  EXPECT_EQ(bridge["frames_sent"], 51);
  const int answers = bridge["answers"];
  EXPECT_EQ(answers + bridge["frames_unanswered"].get<int>(), 51);
  EXPECT_GT(answers, 0);
  // Each answered frame has its row with a latency.
  const std::string rows = test::read_file(dir + "/run/bridge.csv");
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), answers + 1);
  EXPECT_GT(bridge["latency_ms_mean"].get<double>(), 0.0);
  EXPECT_GE(bridge["latency_ms_max"].get<double>(), bridge["latency_ms_p95"].get<double>());
  EXPECT_GE(bridge["latency_jitter_ms"].get<double>(), 0.0);
}

}  // namespace sil_bridge_test
}  // namespace vtr
