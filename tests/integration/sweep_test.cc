// `vtr sweep` / `vtr collect` end to end: results, --jobs, shards, resume after SIGKILL, errors.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <csignal>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include "engine/csv_table.h"
#include "engine/sweep/sweep_record.h"
#include "tests/integration/sweep_fixture.h"
#include "tests/test_support.h"

extern char** environ;

namespace vtr {
namespace sweep_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

// A sweep file in `dir` over the ground test, `duration_s` long runs: FOV x 3 seeds.
std::string write_sweep(const std::string& dir, double duration_s,
                        const std::string& fovs = "[30, 45]", int seeds = 3) {
  return test::write_ground_test_sweep(dir, duration_s, fovs, seeds);
}

CsvTable deterministic_part(const std::string& path) {
  return test::results_without_wall_clock(path);
}

std::size_t complete_runs(const std::string& sweep_dir) {
  return test::complete_run_count(sweep_dir);
}

TEST(Sweep, WritesOneRowPerRunWithParamsAndMetricsAndIsIndependentOfJobs) {
  const std::string dir = test::make_temp_dir("sweep-jobs");
  const std::string sweep = write_sweep(dir, 2.0);
  std::string out, err;
  ASSERT_EQ(
      test::run_shell(
          kVtr + " sweep " + sweep + " --out " + dir + "/j1 --jobs 1 2>" + dir + "/err1.txt", &out),
      0)
      << test::read_file(dir + "/err1.txt");
  EXPECT_EQ(out, dir + "/j1/results.csv\n");
  ASSERT_EQ(
      test::run_shell(kVtr + " sweep " + sweep + " --out " + dir + "/j2 --jobs 2 2>/dev/null"), 0);
  const CsvTable one = deterministic_part(dir + "/j1/results.csv");
  const CsvTable two = deterministic_part(dir + "/j2/results.csv");
  ASSERT_EQ(one.rows.size(), 6u);
  EXPECT_EQ(one.header, two.header);
  EXPECT_EQ(one.rows, two.rows);
  for (const char* column : {"run_id", "index", "seed", "sensors.lidar.fov_deg", "status",
                             "outcome", "frames", "center_error_px_mean", "sim_time_s"})
    EXPECT_TRUE(one.has(column)) << column;
  EXPECT_EQ(one.text("sensors.lidar.fov_deg"),
            (std::vector<std::string>{"30", "30", "30", "45", "45", "45"}));
  EXPECT_EQ(one.text("seed"), (std::vector<std::string>{"1", "2", "3", "1", "2", "3"}));
  // Each run directory is a normal run directory named by its id, with the overrides applied.
  const std::string first = dir + "/j1/runs/" + one.rows[3][0];
  EXPECT_TRUE(fs::exists(first + "/truth.csv"));
  EXPECT_NE(test::read_file(first + "/scenario.resolved.yaml").find("fov_deg: [45"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/j1/manifest.json"));
  EXPECT_NE(test::read_file(dir + "/j1/sweep.resolved.yaml").find("sensors.lidar.fov_deg"),
            std::string::npos);
  // Not a TTY: plain progress lines.
  EXPECT_NE(test::read_file(dir + "/err1.txt").find("progress: 6/6 runs"), std::string::npos);

  // Again: everything is already done, nothing reruns.
  std::string again;
  ASSERT_EQ(
      test::run_shell(kVtr + " sweep " + sweep + " --out " + dir + "/j1 2>&1 >/dev/null", &again),
      0);
  EXPECT_NE(again.find("0 ran, 6 already done"), std::string::npos) << again;
}

TEST(Sweep, ShardsCollectedGiveTheUnshardedResult) {
  const std::string dir = test::make_temp_dir("sweep-shards");
  const std::string sweep = write_sweep(dir, 2.0);
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --out " + dir + "/all 2>/dev/null"), 0);
  for (int shard = 1; shard <= 3; ++shard) {
    std::string out;
    ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --shard " + std::to_string(shard) +
                                  "/3 --out " + dir + "/s" + std::to_string(shard) + " 2>/dev/null",
                              &out),
              0);
    EXPECT_EQ(out, dir + "/s" + std::to_string(shard) + "/results.shard-" + std::to_string(shard) +
                       "-of-3.csv\n");
    EXPECT_EQ(read_csv_file(dir + "/s" + std::to_string(shard) + "/results.shard-" +
                            std::to_string(shard) + "-of-3.csv")
                  .rows.size(),
              2u);
  }
  std::string out;
  ASSERT_EQ(test::run_shell(
                kVtr + " collect " + dir + "/s1 " + dir + "/s2 " + dir + "/s3 2>/dev/null", &out),
            0);
  EXPECT_EQ(out, dir + "/s1/results.csv\n");
  const CsvTable merged = deterministic_part(dir + "/s1/results.csv");
  const CsvTable whole = deterministic_part(dir + "/all/results.csv");
  EXPECT_EQ(merged.header, whole.header);
  EXPECT_EQ(merged.rows, whole.rows);
}

TEST(Sweep, SlurmArrayScriptRunsItsShardIntoTheSharedDirectory) {
  const std::string dir = test::make_temp_dir("sweep-slurm");
  const std::string sweep = write_sweep(dir, 2.0);
  // The binary three ways, each task from another directory than the repository: VTR; `vtr` on
  // PATH; build/release/apps/vtr under the submission directory.
  fs::create_directories(dir + "/bin");
  fs::create_symlink(kVtr, dir + "/bin/vtr");
  fs::create_directories(dir + "/repo/build/release/apps");
  fs::create_symlink(kVtr, dir + "/repo/build/release/apps/vtr");
  const std::string no_vtr = "env -u VTR PATH=/usr/bin:/bin ";
  const std::string finds[] = {"VTR=" + kVtr + " ",
                               "env -u VTR PATH=" + dir + "/bin:/usr/bin:/bin ",
                               no_vtr + "SLURM_SUBMIT_DIR=" + dir + "/repo "};
  // What SLURM sets for the tasks of `sbatch --array=1-3`.
  for (int task = 1; task <= 3; ++task) {
    ASSERT_EQ(test::run_shell("cd / && " + finds[task - 1] +
                              "SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                              " SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 "
                              "SLURM_CPUS_PER_TASK=1 bash " VTR_SOURCE_DIR
                              "/scripts/slurm/vtr_sweep_array.sbatch " +
                              sweep + " " + dir + "/shared >/dev/null 2>&1"),
              0)
        << task;
    EXPECT_TRUE(fs::exists(dir + "/shared/results.shard-" + std::to_string(task) + "-of-3.csv"));
  }
  ASSERT_EQ(test::run_shell(kVtr + " collect " + dir + "/shared >/dev/null 2>&1"), 0);
  EXPECT_EQ(read_csv_file(dir + "/shared/results.csv").rows.size(), 6u);
  // With the shard count given, a resubmission of only task 2 of 3 (`sbatch --array=2`) runs
  // shard 2/3: its two runs, cleared here, come back; the others stay as they are.
  const CsvTable before = deterministic_part(dir + "/shared/results.csv");
  fs::remove(dir + "/shared/results.shard-2-of-3.csv");
  for (const std::size_t index : {1u, 4u})
    fs::remove_all(dir + "/shared/runs/" + before.rows[index][0]);
  ASSERT_EQ(test::run_shell("cd / && VTR=" + kVtr +
                            " SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=2 "
                            "SLURM_ARRAY_TASK_MAX=2 SLURM_ARRAY_TASK_COUNT=1 SLURM_CPUS_PER_TASK=1 "
                            "bash " VTR_SOURCE_DIR "/scripts/slurm/vtr_sweep_array.sbatch " +
                            sweep + " " + dir + "/shared 3 >/dev/null 2>&1"),
            0);
  EXPECT_TRUE(fs::exists(dir + "/shared/results.shard-2-of-3.csv"));
  EXPECT_EQ(complete_runs(dir + "/shared"), 6u);
  // No binary anywhere: exit 2 and what to do, not bash's "No such file" (exit 127).
  std::string err;
  EXPECT_EQ(test::run_shell("cd / && " + no_vtr +
                                "SLURM_SUBMIT_DIR=/ SLURM_ARRAY_TASK_ID=1 "
                                "SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 bash " VTR_SOURCE_DIR
                                "/scripts/slurm/vtr_sweep_array.sbatch " +
                                sweep + " " + dir + "/shared 2>&1",
                            &err),
            2);
  EXPECT_NE(err.find("no vtr binary: set VTR=/absolute/path/to/vtr when submitting"),
            std::string::npos)
      << err;
}

TEST(Sweep, CollectRefusesAManifestWhoseRunsAreNotItsOwnAndTouchesNothing) {
  // A real two-run sweep, its manifest then edited by hand three ways. collect must exit 2 with
  // the manifest's key, and delete or write nothing, least of all outside the sweep.
  const std::string dir = test::make_temp_dir("sweep-hostile");
  const std::string sweep = write_sweep(dir, 1.0, "[30, 45]");
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --out " + dir + "/s >/dev/null 2>&1"), 0);
  const std::string original = test::read_file(dir + "/s/manifest.json");
  const auto manifest = nlohmann::json::parse(original);
  const std::string first_id = manifest["runs"][0]["id"];
  fs::create_directories(dir + "/victim");
  std::ofstream(dir + "/victim/keep.txt") << "mine\n";
  const std::string results = test::read_file(dir + "/s/results.csv");
  struct Case {
    const char* what;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"id that climbs out", [](nlohmann::json& m) { m["runs"][0]["id"] = "../../victim"; },
       "manifest.json: runs[0].id: expected 16 hex digits"},
      {"index past the end", [](nlohmann::json& m) { m["runs"][1]["index"] = 7; },
       "manifest.json: runs[1].index: expected 1 (runs are listed in order)"},
      {"index of the wrong type", [](nlohmann::json& m) { m["runs"][0]["index"] = "zero"; },
       "manifest.json: runs[0].index: missing or of the wrong type"},
      {"name that climbs out", [](nlohmann::json& m) { m["name"] = ".."; },
       "manifest.json: name: expected a sweep name"},
  };
  for (const Case& c : cases) {
    nlohmann::json edited = manifest;
    c.edit(edited);
    std::ofstream(dir + "/s/manifest.json") << edited.dump();
    std::string err;
    EXPECT_EQ(test::run_shell(kVtr + " collect " + dir + "/s 2>&1 >/dev/null", &err), 2) << c.what;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.what << ": " << err;
    EXPECT_EQ(test::read_file(dir + "/victim/keep.txt"), "mine\n") << c.what;
    EXPECT_TRUE(fs::exists(dir + "/s/runs/" + first_id + "/summary.json")) << c.what;
    EXPECT_EQ(test::read_file(dir + "/s/results.csv"), results) << c.what;
  }
  std::ofstream(dir + "/s/manifest.json") << original;
  EXPECT_EQ(test::run_shell(kVtr + " collect " + dir + "/s >/dev/null 2>&1"), 0);
}

TEST(Sweep, ResumeAfterSigkillLosesNothingRepeatsNothingAndCountsNoPartialRun) {
  const std::string dir = test::make_temp_dir("sweep-kill");
  // 12 runs of 5 s of simulation each (a few tenths of a second of wall time).
  const std::string sweep = write_sweep(dir, 5.0, "[30, 45, 9, 20]", 3);
  const std::string sweep_dir = dir + "/out";
  std::string pid_text;
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --jobs 2 --out " + sweep_dir +
                                " >/dev/null 2>&1 & echo $!",
                            &pid_text),
            0);
  const int pid = std::stoi(pid_text);
  // Kill it once a few runs are done and others are under way.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (complete_runs(sweep_dir) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(test::run_shell("kill -KILL " + std::to_string(pid)), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // children die with the sweep

  // What survived: complete runs (remember their summary's inode and bytes) and at most a few
  // incomplete ones.
  std::map<std::string, std::pair<ino_t, std::string>> finished;
  std::size_t incomplete = 0;
  for (const auto& entry : fs::directory_iterator(sweep_dir + "/runs")) {
    const std::string run = entry.path().string();
    if (run_is_complete(run)) {
      struct stat info {};
      ASSERT_EQ(stat((run + "/summary.json").c_str(), &info), 0);
      finished[run] = {info.st_ino, test::read_file(run + "/summary.json")};
    } else {
      ++incomplete;
    }
  }
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 12u) << "the sweep finished before it was killed";
  // collect counts only the complete runs.
  ASSERT_EQ(test::run_shell(kVtr + " collect " + sweep_dir + " >/dev/null 2>&1"), 1);
  EXPECT_EQ(read_csv_file(sweep_dir + "/results.csv").rows.size(), finished.size());

  std::string log;
  ASSERT_EQ(
      test::run_shell(
          kVtr + " sweep " + sweep + " --jobs 2 --out " + sweep_dir + " 2>&1 >/dev/null", &log),
      0);
  EXPECT_NE(log.find(std::to_string(12 - finished.size()) + " ran, " +
                     std::to_string(finished.size()) + " already done"),
            std::string::npos)
      << log << " (incomplete before resume: " << incomplete << ")";
  for (const auto& [run, before] : finished) {
    struct stat info {};
    ASSERT_EQ(stat((run + "/summary.json").c_str(), &info), 0);
    EXPECT_EQ(info.st_ino, before.first) << run << " was run again";
    EXPECT_EQ(test::read_file(run + "/summary.json"), before.second);
  }
  const CsvTable results = read_csv_file(sweep_dir + "/results.csv");
  EXPECT_EQ(results.rows.size(), 12u);
  // The resumed sweep equals one that was never interrupted.
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --jobs 2 --out " + dir +
                            "/clean >/dev/null 2>&1"),
            0);
  EXPECT_EQ(deterministic_part(sweep_dir + "/results.csv").rows,
            deterministic_part(dir + "/clean/results.csv").rows);
}

TEST(Sweep, SigtermStopsTheSweepWithExit130AndTheRestResumes) {
  const std::string dir = test::make_temp_dir("sweep-term");
  const std::string sweep = write_sweep(dir, 5.0, "[30, 45, 9, 20]", 2);
  const std::string sweep_dir = dir + "/out";
  std::vector<std::string> args = {kVtr, "sweep", sweep, "--out", sweep_dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &quiet, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&quiet);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (complete_runs(sweep_dir) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::size_t done = complete_runs(sweep_dir);
  ASSERT_LT(done, 8u);
  // results.csv was written on the way out, with the complete runs only.
  EXPECT_EQ(read_csv_file(sweep_dir + "/results.csv").rows.size(), done);
  std::string log;
  ASSERT_EQ(
      test::run_shell(kVtr + " sweep " + sweep + " --out " + sweep_dir + " 2>&1 >/dev/null", &log),
      0);
  EXPECT_NE(log.find(std::to_string(8 - done) + " ran, " + std::to_string(done) + " already done"),
            std::string::npos)
      << log;
}

TEST(Sweep, BadSweepFilesAndBadAxesExitTwoWithFileAndLine) {
  const std::string dir = test::make_temp_dir("sweep-bad");
  std::ofstream(dir + "/bad.yaml") << "name: bad\nscenario: ../nowhere.yaml\n";
  std::string err;
  EXPECT_EQ(test::run_shell(kVtr + " sweep " + dir + "/bad.yaml 2>&1 >/dev/null", &err), 2);
  EXPECT_NE(err.find(dir + "/bad.yaml:2:11: scenario: scenario file not found"), std::string::npos)
      << err;
  // A path the scenario does not have: named at the axis's line of the sweep file.
  write_sweep(dir, 2.0, "[30, 45]", 1);
  std::ofstream(dir + "/sweep.yaml", std::ios::app)
      << "random:\n  samples: 2\n  axes:\n"
         "    sensors.lidar.fov_dgr: {uniform: [10, 40]}\n";
  EXPECT_EQ(test::run_shell(
                kVtr + " sweep " + dir + "/sweep.yaml --out " + dir + "/o 2>&1 >/dev/null", &err),
            2);
  EXPECT_NE(err.find(dir + "/sweep.yaml:10:28: random.axes.sensors.lidar.fov_dgr: run 0"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("unknown key 'fov_dgr' (did you mean 'fov_deg'?)"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir + "/o/runs"));
  EXPECT_EQ(
      test::run_shell(kVtr + " sweep " + dir + "/sweep.yaml --shard 4/3 2>&1 >/dev/null", &err), 2);
  EXPECT_NE(err.find("--shard: needs 1 <= I <= N"), std::string::npos) << err;
  // A directory that holds another sweep is refused.
  fs::create_directories(dir + "/other");
  std::ofstream(dir + "/other/manifest.json")
      << R"({"format": "vtr-sweep-manifest-1", "name": "other", "sweep_file": "x", "scenario": "x",
             "scenario_path": "x", "set": [], "axes": [], "run_count": 0, "runs": []})";
  std::ofstream(dir + "/ok.yaml")
      << "name: small\nscenario: "
      << fs::relative(VTR_SOURCE_DIR "/scenarios/ground_test_fov30.yaml", dir).string() << "\n";
  EXPECT_EQ(test::run_shell(
                kVtr + " sweep " + dir + "/ok.yaml --out " + dir + "/other 2>&1 >/dev/null", &err),
            2);
  EXPECT_NE(err.find("holds the sweep 'other', not 'small'"), std::string::npos) << err;
}

}  // namespace sweep_test
}  // namespace vtr
