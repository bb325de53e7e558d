// The `vtr` command line as a user meets it: exit codes, messages, files on disk.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/test_support.h"

namespace vtr {
namespace cli_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

TEST(Cli, VersionAndHelpOnEverySubcommand) {
  std::string out;
  EXPECT_EQ(test::run_shell(kVtr + " --version", &out), 0);
  EXPECT_EQ(out, "vtr 0.1.0\n");
  for (const char* sub : {"run", "validate", "scenarios"}) {
    EXPECT_EQ(test::run_shell(kVtr + " " + sub + " --help", &out), 0) << sub;
    EXPECT_NE(out.find("Usage"), std::string::npos) << sub;
  }
  EXPECT_EQ(test::run_shell(kVtr + " frobnicate 2>/dev/null"), 2);
  EXPECT_EQ(test::run_shell(kVtr + " run --bogus 2>/dev/null"), 2);
}

TEST(Cli, ScenariosListsShippedOnesWithDescriptions) {
  std::string out;
  ASSERT_EQ(test::run_shell(kVtr + " scenarios", &out), 0);
  EXPECT_NE(out.find("falling_bodies"), std::string::npos);
  EXPECT_NE(out.find("[default]"), std::string::npos);
  const std::size_t line = out.find("conference_room ");
  ASSERT_NE(line, std::string::npos) << out;
  EXPECT_LT(out.find("The 90 x 44 ft indoor range", line), out.find('\n', line)) << out;
}

TEST(Cli, RunPrintsTheRunDirectoryAndWritesIt) {
  const std::string dir = test::make_temp_dir("cli-run") + "/run";
  std::string out;
  ASSERT_EQ(test::run_shell(kVtr + " run --out " + dir + " --set duration_s=1 2>/dev/null", &out),
            0);
  EXPECT_EQ(out, dir + "\n");
  for (const char* f : {"summary.json", "scenario.resolved.yaml", "truth.csv", "events.jsonl"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "ok");
  EXPECT_EQ(summary["steps"], 500);
  // A finished run is not overwritten by accident...
  const std::string before = test::read_file(dir + "/truth.csv");
  EXPECT_EQ(test::run_shell(kVtr + " run --out " + dir + " 2>/dev/null"), 2);
  EXPECT_EQ(test::read_file(dir + "/truth.csv"), before);
  // ...and the resolved scenario reproduces the run exactly.
  const std::string again = test::make_temp_dir("cli-rerun") + "/run";
  ASSERT_EQ(test::run_shell(kVtr + " run " + dir + "/scenario.resolved.yaml --out " + again +
                            " 2>/dev/null"),
            0);
  EXPECT_TRUE(test::read_file(again + "/truth.csv") == before);
}

// Files below a directory, as paths relative to it, sorted.
std::vector<std::string> files_below(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) out.push_back(fs::relative(entry.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Cli, OverwriteLeavesNothingOfTheEarlierRun) {
  // A 2 s flash-LiDAR run records frames 0..50; its 0.4 s rerun with --overwrite records 0..10
  // and must leave exactly the files a fresh 0.4 s run leaves (no frame 11..50 of the first).
  const std::string base = test::make_temp_dir("cli-overwrite");
  const std::string dir = base + "/run", fresh = base + "/fresh";
  ASSERT_EQ(test::run_shell(kVtr + " run flash_lidar_demo --out " + dir + " >/dev/null 2>&1"), 0);
  ASSERT_TRUE(fs::exists(dir + "/frames/lidar/000050_range.png"));
  // A file vtr did not write is never removed: the directory is refused until it is moved.
  std::ofstream(dir + "/notes.txt") << "the user's own file\n";
  std::string err;
  EXPECT_EQ(test::run_shell(kVtr + " run flash_lidar_demo --set duration_s=0.4 --overwrite --out " +
                                dir + " 2>&1 >/dev/null",
                            &err),
            2);
  EXPECT_NE(err.find(dir + ": --out: holds 'notes.txt', which is not a file of a vtr run"),
            std::string::npos)
      << err;
  EXPECT_EQ(test::read_file(dir + "/notes.txt"), "the user's own file\n");
  EXPECT_TRUE(fs::exists(dir + "/frames/lidar/000050_range.png"));  // the old run, untouched
  fs::remove(dir + "/notes.txt");
  ASSERT_EQ(test::run_shell(kVtr + " run flash_lidar_demo --set duration_s=0.4 --overwrite --out " +
                            dir + " >/dev/null 2>&1"),
            0);
  ASSERT_EQ(test::run_shell(kVtr + " run flash_lidar_demo --set duration_s=0.4 --out " + fresh +
                            " >/dev/null 2>&1"),
            0);
  EXPECT_EQ(files_below(dir), files_below(fresh));
  EXPECT_EQ(test::read_file(dir + "/frames/lidar/index.csv"),
            test::read_file(fresh + "/frames/lidar/index.csv"));
}

TEST(Cli, BadInputExitsTwoWithLocationAndWritesNothing) {
  const std::string dir = test::make_temp_dir("cli-bad");
  std::ofstream(dir + "/bad.yaml") << "name: bad\nphysics:\n  dt_s: -1\n";
  std::string err;
  EXPECT_EQ(test::run_shell(kVtr + " run " + dir + "/bad.yaml --out " + dir + "/out 2>&1", &err),
            2);
  EXPECT_NE(err.find(dir + "/bad.yaml:3:9: physics.dt_s: must be within [1e-6, 1] seconds"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  EXPECT_EQ(test::run_shell(kVtr + " validate " + dir + "/bad.yaml 2>&1", &err), 2);
  EXPECT_EQ(test::run_shell(kVtr + " validate " + dir + "/missing.yaml 2>&1", &err), 2);
  EXPECT_NE(err.find("missing.yaml: scenario file not found"), std::string::npos) << err;
  EXPECT_EQ(test::run_shell(kVtr + " run --set physics.dt_s=abc --out " + dir + "/out2 2>&1", &err),
            2);
  EXPECT_NE(err.find("(--set physics.dt_s=abc): physics.dt_s: expected a number"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/out2"));
  std::string ok;
  EXPECT_EQ(test::run_shell(kVtr + " validate falling_bodies", &ok), 0);
  EXPECT_NE(ok.find("ok (7 entities"), std::string::npos) << ok;
}

TEST(Cli, ValuesThatCannotBeRightExitTwoAndWriteNothing) {
  // Issue 15 items 3-4: each used to run ("ok, 0 steps", seed 2^64 - 1) or fail with a library's
  // text and exit 1.
  const std::string dir = test::make_temp_dir("cli-bad-values");
  std::ofstream(dir + "/a_file") << "x\n";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--seed -1", "--seed: expected a whole number from 0 to 18446744073709551615"},
      {"--seed 18446744073709551616", "--seed: expected a whole number from 0 to"},
      {"--seed 1e3", "--seed: expected a whole number"},
      {"--set duration_s=1e19", "duration_s: must be at most 1e12 physics steps (dt_s = 0.002 s)"},
      {"--set duration_s=1e-9", "duration_s: must be at least one physics step (dt_s = 0.002 s)"},
      {"--set physics.dt_s=1e-300", "physics.dt_s: must be within [1e-6, 1] seconds"},
      {"--out " + dir + "/a_file", dir + "/a_file: --out: is a file, not a directory"},
      {"--out " + dir + "/a_file/run", "--out: lies under the file " + dir + "/a_file"},
  };
  for (const Case& c : cases) {
    std::string err;
    const std::string out = c.args.rfind("--out", 0) == 0 ? "" : " --out " + dir + "/run";
    EXPECT_EQ(test::run_shell(kVtr + " run falling_bodies " + c.args + out + " 2>&1", &err), 2)
        << c.args;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.args << ": " << err;
    EXPECT_FALSE(fs::exists(dir + "/run")) << c.args;
  }
  EXPECT_EQ(test::read_file(dir + "/a_file"), "x\n");
  // The largest seed is a seed.
  EXPECT_EQ(test::run_shell(kVtr +
                            " run falling_bodies --seed 18446744073709551615 --set "
                            "duration_s=0.002 --out " +
                            dir + "/run >/dev/null 2>&1"),
            0);
}

TEST(Cli, ValidateShowsWhatTheMeshLoaderReadPastAndCountsInTheSingular) {
  // A tetrahedron with an extra POINTS primitive (tests/data/meshes): valid, with one warning.
  const std::string dir = test::make_temp_dir("cli-validate-warn");
  std::ofstream(dir + "/s.yaml") << "name: w\nduration_s: 0.002\nentities:\n"
                                 << "  - name: thing\n    shape: {mesh: {file: "
                                 << VTR_TEST_DATA_DIR << "/meshes/tetrahedron_with_points.gltf}}\n";
  std::string out;
  ASSERT_EQ(test::run_shell(kVtr + " validate " + dir + "/s.yaml 2>&1", &out), 0) << out;
  EXPECT_NE(out.find("vtr: warning: mesh_load: entity 'thing' ("), std::string::npos) << out;
  EXPECT_NE(out.find("a primitive of mode 0 (not TRIANGLES, 4) was skipped"), std::string::npos)
      << out;
  EXPECT_NE(out.find(": ok (1 entity, 0 sensors, 0 pipelines, 1 step, 1 warning)"),
            std::string::npos)
      << out;
  // The run counts it in summary.json.
  ASSERT_EQ(test::run_shell(kVtr + " run " + dir + "/s.yaml --out " + dir + "/run 2>/dev/null"), 0);
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/run/summary.json"));
  EXPECT_EQ(summary["warnings"], nlohmann::json({{"mesh_load", 1}}));
}

TEST(Cli, SigintEndsTheRunAsInterruptedWithCompleteFiles) {
  const std::string dir = test::make_temp_dir("cli-int") + "/run";
  // 10^5 s of simulated time (5e7 steps) takes far longer than the 3 s before SIGINT arrives
  // (3 s, so that even a loaded sanitizer build has installed its handler by then).
  const int status = test::run_shell("timeout --preserve-status -s INT 3 " + kVtr +
                                     " run conference_room --set duration_s=100000 --out " + dir +
                                     " >/dev/null 2>&1");
  EXPECT_EQ(status, 130);
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["outcome"], "interrupted");
  EXPECT_LT(summary["steps"].get<std::int64_t>(), 50000000);
  EXPECT_FALSE(fs::exists(dir + "/truth.csv.partial"));
  // truth.csv holds whole rows up to the stop: every row has the header's column count.
  std::ifstream csv(dir + "/truth.csv");
  std::string header, row;
  std::getline(csv, header);
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  while (std::getline(csv, row)) {
    ASSERT_EQ(std::count(row.begin(), row.end(), ','), columns);
    ++rows;
  }
  EXPECT_GT(rows, 0);
}

// Starts `vtr ARGS...` with stdout and stderr to /dev/null; returns its pid.
pid_t spawn_vtr(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text = {kVtr};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kVtr.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// True once `pid` has a handler installed for `signal` (bit signal-1 of /proc/PID/status
// SigCgt): from then on the signal is vtr's to honour, whatever the machine's speed.
bool wait_for_handler(pid_t pid, int signal) {
  for (int i = 0; i < 20000; ++i) {  // at most 20 s
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("SigCgt:", 0) != 0) continue;
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      if (mask & (1ull << (signal - 1))) return true;
    }
    ::usleep(1000);
  }
  return false;
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Cli, SigtermWhileLoadingExitsWith130AndWritesNothing) {
  // 10000 entities take a second to load (release) and far longer under the sanitizers, and
  // SIGTERM is sent as soon as the handler is in: it arrives while the file is being loaded.
  const std::string dir = test::make_temp_dir("cli-term-load");
  {
    std::ofstream yaml(dir + "/big.yaml");
    yaml << "name: big\nduration_s: 0.01\nworld: {bounds_m: {min: [-1000, -1000, -5], max: "
            "[1000, 1000, 50]}}\nentities:\n";
    for (int i = 0; i < 10000; ++i)
      yaml << "  - {name: b" << i << ", shape: {box: {size_m: [0.5, 0.5, 0.5]}}, pose: {xyz_m: ["
           << i % 100 << ", " << i / 100 << ", 1]}}\n";
  }
  for (const char* command : {"run", "validate"}) {
    std::vector<std::string> args = {command, dir + "/big.yaml"};
    if (std::string(command) == "run") args.insert(args.end(), {"--out", dir + "/run"});
    const pid_t pid = spawn_vtr(args);
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for_handler(pid, SIGTERM));
    ::kill(pid, SIGTERM);
    EXPECT_EQ(wait_exit_code(pid), 130) << command;
    EXPECT_FALSE(fs::exists(dir + "/run")) << command;
  }
}

TEST(Cli, SighupEndsARunLikeSigterm) {
  const std::string dir = test::make_temp_dir("cli-hup");
  // A ground test, stopped long before the robot reaches the drogue: its verdict must say
  // "interrupted", not "timeout" (issue 15 item 12).
  const pid_t pid = spawn_vtr({"run", "ground_test_fov30", "--out", dir + "/run"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_handler(pid, SIGHUP));
  // Let it reach the physics loop: the run directory's events file appears when it starts.
  for (int i = 0; i < 20000 && !fs::exists(dir + "/run/events.jsonl.partial"); ++i) ::usleep(1000);
  ::kill(pid, SIGHUP);
  EXPECT_EQ(wait_exit_code(pid), 130);
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/run/summary.json"));
  EXPECT_EQ(summary["outcome"], "interrupted");
  EXPECT_EQ(summary["metrics"]["outcome"], "interrupted");
  EXPECT_TRUE(fs::exists(dir + "/run/truth.csv"));
}

// `nohup vtr run ...`: SIGHUP arrives ignored and must stay ignored; the run completes.
TEST(Cli, AnIgnoredSighupStaysIgnored) {
  const std::string dir = test::make_temp_dir("cli-nohup");
  ::signal(SIGHUP, SIG_IGN);  // inherited by the child, as nohup does (restored below)
  const pid_t pid =
      spawn_vtr({"run", "falling_bodies", "--set", "duration_s=1", "--out", dir + "/run"});
  ::signal(SIGHUP, SIG_DFL);
  ASSERT_GT(pid, 0);
  // vtr decides about SIGHUP before it installs SIGTERM's handler: then send the hang-up.
  ASSERT_TRUE(wait_for_handler(pid, SIGTERM));
  ::kill(pid, SIGHUP);
  EXPECT_EQ(wait_exit_code(pid), 0);
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/run/summary.json"));
  EXPECT_EQ(summary["outcome"], "ok");
}

TEST(Cli, AReaderThatGoesAwayDoesNotKillTheRun) {
  // `true` exits at once, so vtr's one line on stdout meets a closed pipe (SIGPIPE, or EPIPE
  // when it is ignored): the run still ends normally with every file complete.
  const std::string dir = test::make_temp_dir("cli-pipe");
  std::string out;
  ASSERT_EQ(test::run_shell("bash -c '" + kVtr + " run falling_bodies --set duration_s=0.1 --out " +
                                dir + "/run 2>/dev/null | true; echo ${PIPESTATUS[0]}'",
                            &out),
            0);
  EXPECT_EQ(out, "0\n");
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/run/summary.json"));
  EXPECT_EQ(summary["outcome"], "ok");
  EXPECT_TRUE(fs::exists(dir + "/run/truth.csv"));
  EXPECT_FALSE(fs::exists(dir + "/run/truth.csv.partial"));
}

TEST(Cli, RuntimeFailureExitsOneAndKeepsTheRecord) {
  const std::string dir = test::make_temp_dir("cli-fail");
  std::ofstream(dir + "/fall.yaml")
      << "name: fall\nduration_s: 10\nworld: {bounds_m: {min: [-5, -5, -5], max: [5, 5, 5]}}\n"
         "entities:\n  - name: rock\n    shape: {sphere: {radius_m: 0.1}}\n    mass_kg: 1\n";
  std::string err;
  EXPECT_EQ(test::run_shell(
                kVtr + " run " + dir + "/fall.yaml --out " + dir + "/out 2>&1 >/dev/null", &err),
            1);
  EXPECT_NE(err.find("left the world bounds"), std::string::npos) << err;
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/out/summary.json"));
  EXPECT_EQ(summary["outcome"], "error");
  // z = -g t^2 / 2 reaches -5 m after about 1.01 s: the record covers that second at 50 Hz.
  std::ifstream csv(dir + "/out/truth.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_NEAR(rows - 1, 51, 1);
}

}  // namespace cli_test
}  // namespace vtr
