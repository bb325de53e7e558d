// `vtr sweep --slurm` on a real SLURM cluster: one node on loopback, whose munged, slurmctld and
// slurmd the test starts as its own processes in a temp directory and stops by PID in every case
// (TearDown), leaving nothing running. Skipped with the reason where the daemons cannot be
// started (not root, SLURM or munge not installed); scripts/bootstrap.sh installs them for `test`.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include "engine/csv_table.h"
#include "engine/sweep/sweep_record.h"
#include "tests/integration/local_slurm_cluster.h"
#include "tests/integration/sweep_fixture.h"
#include "tests/test_support.h"

namespace vtr {
namespace slurm_cluster_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;
// Shards of the test's array: a run of index i belongs to shard i % kShards + 1.
constexpr int kShards = 4;

// Starts the cluster for each test (skipped where it cannot: not root, programs missing) and
// stops it in TearDown, failing the test for anything left behind.
class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0)
      GTEST_SKIP() << "needs root: the test's slurmd runs the jobs as SlurmUser=root";
    const std::string missing = test::LocalSlurmCluster::missing_programs();
    if (!missing.empty())
      GTEST_SKIP() << "SLURM or munge not installed (missing " << missing
                   << "; scripts/bootstrap.sh test installs slurm-wlm and munge)";
    dir_ = test::make_temp_dir("slurm-cluster");
    cluster_ = std::make_unique<test::LocalSlurmCluster>(dir_ + "/cluster");
    const std::string error = cluster_->start();
    ASSERT_TRUE(error.empty()) << "the cluster did not start: " << error;
  }

  void TearDown() override {
    if (cluster_ == nullptr) return;
    for (const std::string& problem : cluster_->stop()) ADD_FAILURE() << problem;
    cluster_.reset();
    if (HasFailure())
      std::cerr << "slurm_cluster_test: left " << dir_ << " for inspection\n";
    else
      fs::remove_all(dir_);
  }

  std::string dir_;
  std::unique_ptr<test::LocalSlurmCluster> cluster_;
};

// The cluster itself, without vtr: a 3-task array runs every task once and leaves the queue.
TEST_F(SlurmCluster, RunsAnArrayJob) {
  std::string out;
  ASSERT_EQ(
      test::run_shell(cluster_->client("sbatch --parsable --array=1-3 -o " + dir_ +
                                       "/task-%a.log --wrap 'echo task $SLURM_ARRAY_TASK_ID'"),
                      &out),
      0)
      << out;
  const std::string job = out.substr(0, out.find_first_of(";\n"));
  ASSERT_TRUE(cluster_->wait_left_queue({job}, std::chrono::seconds(60))) << cluster_->logs();
  for (int task = 1; task <= 3; ++task)
    EXPECT_EQ(test::read_file(dir_ + "/task-" + std::to_string(task) + ".log"),
              "task " + std::to_string(task) + "\n");
}

// The runs of a sweep directory by index: their ids, from DIR/manifest.json.
std::map<std::size_t, std::string> manifest_runs(const std::string& sweep_dir) {
  std::map<std::size_t, std::string> runs;
  const nlohmann::json manifest =
      nlohmann::json::parse(test::read_file(sweep_dir + "/manifest.json"), nullptr, false);
  if (!manifest.is_object() || !manifest.contains("runs")) return runs;
  for (const auto& run : manifest.at("runs"))
    runs[run.at("index").get<std::size_t>()] = run.at("id").get<std::string>();
  return runs;
}

// The task ids of SLURM --array syntax: "1,3-4" -> {1, 3, 4}; {} when it is not that syntax.
std::set<int> array_tasks(const std::string& ranges) {
  std::set<int> tasks;
  std::stringstream in(ranges);
  for (std::string range; std::getline(in, range, ',');) {
    int first = 0, last = 0;
    char dash = 0, extra = 0;
    std::stringstream part(range);
    if (part >> first && !(part >> dash))
      last = first;
    else if (dash != '-' || !(part >> last) || part >> extra || last < first)
      return {};
    for (int task = first; task <= last; ++task) tasks.insert(task);
  }
  return tasks;
}

// What `vtr sweep --slurm` answered: exit status, stdout, and the jobs and shards it printed.
struct Submission {
  int status = -1;
  std::string out, err;
  std::string array_job, collect_job;  // job ids ("" when stdout has none)
  std::string shards;                  // the --array list it printed
  std::size_t runs_to_do = 0;
};

// Submits `sweep` into `sweep_dir` as a 4-task array with one CPU per task.
Submission submit(const test::LocalSlurmCluster& cluster, const std::string& sweep,
                  const std::string& sweep_dir) {
  Submission s;
  const std::string err = sweep_dir + ".err";
  s.status = test::run_shell(cluster.client(kVtr + " sweep " + sweep + " --out " + sweep_dir +
                                            " --slurm --array 4 --cpus-per-task 1 2>" + err),
                             &s.out);
  s.err = test::read_file(err);
  std::smatch m;
  if (std::regex_search(s.out, m,
                        std::regex("^array job ([0-9]+): shards ([0-9,-]+) of 4 \\(([0-9]+) "
                                   "runs to do\\)\n",
                                   std::regex::multiline))) {
    s.array_job = m[1];
    s.shards = m[2];
    s.runs_to_do = std::stoul(m[3]);
  }
  if (std::regex_search(s.out, m, std::regex("^collect job ([0-9]+):", std::regex::multiline)))
    s.collect_job = m[1];
  return s;
}

// What a submission of jobs A and C into `sweep_dir` prints on stdout.
std::string submission_text(const Submission& s, const std::string& sweep_dir) {
  return "array job " + s.array_job + ": shards " + s.shards + " of 4 (" +
         std::to_string(s.runs_to_do) + " runs to do)\ncollect job " + s.collect_job +
         ": vtr collect " + sweep_dir + ", once the array has ended\nwatch: squeue -j " +
         s.array_job + "," + s.collect_job + "\ncancel: scancel " + s.array_job + " " +
         s.collect_job + "\nresults: " + sweep_dir + "/results.csv\n";
}

// Inode and modification time (ns) of a file: a rewritten file changes both.
std::pair<ino_t, long long> file_stamp(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {0, -1};
  return {st.st_ino, st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
}

TEST_F(SlurmCluster, SweepEqualsTheLocalSweepAndAScancelledSweepResumes) {
  // The ground test, 2 FOVs x 6 seeds, runs of about a second each: long enough for the scancel
  // to land while the array runs.
  const std::string sweep = test::write_ground_test_sweep(dir_, 50.0, "[30, 45]", 6);
  ASSERT_EQ(test::run_shell("timeout -k 5 300 " + kVtr + " sweep " + sweep + " --out " + dir_ +
                            "/local --jobs 2 2>" + dir_ + "/local.err >/dev/null"),
            0)
      << test::read_file(dir_ + "/local.err");
  const CsvTable local = test::results_without_wall_clock(dir_ + "/local/results.csv");
  ASSERT_EQ(local.rows.size(), 12u);

  // 1. The whole sweep as a 4-task array and its collect job.
  const std::string one = dir_ + "/one";
  const Submission first = submit(*cluster_, sweep, one);
  ASSERT_EQ(first.status, 0) << first.out << first.err;
  ASSERT_NE(first.array_job, "") << first.out;
  ASSERT_NE(first.collect_job, "") << first.out;
  EXPECT_EQ(first.shards, "1-4");
  EXPECT_EQ(first.runs_to_do, 12u);
  EXPECT_EQ(first.out, submission_text(first, one));
  ASSERT_TRUE(
      cluster_->wait_left_queue({first.array_job, first.collect_job}, std::chrono::seconds(180)))
      << "the jobs did not end in 180 s\n"
      << cluster_->logs({one});
  // Every task and the collect job ended with exit code 0 (scontrol keeps them for MinJobAge).
  for (const std::string& job : {first.array_job, first.collect_job}) {
    std::string records;
    test::run_shell(cluster_->client("scontrol -o show job " + job + " 2>&1"), &records);
    const std::vector<std::string> lines = test::lines_of(records);
    EXPECT_EQ(lines.size(), job == first.array_job ? 4u : 1u) << records;
    for (const std::string& line : lines) {
      EXPECT_NE(line.find(" JobState=COMPLETED "), std::string::npos) << line;
      EXPECT_NE(line.find(" ExitCode=0:0 "), std::string::npos) << line;
    }
  }
  for (int task = 1; task <= kShards; ++task)
    EXPECT_TRUE(fs::exists(one + "/slurm/logs/array-" + first.array_job + "_" +
                           std::to_string(task) + ".log"))
        << task;
  EXPECT_NE(test::read_file(one + "/slurm/logs/collect-" + first.collect_job + ".log")
                .find("12 of 12 runs complete"),
            std::string::npos)
      << cluster_->logs({one});
  EXPECT_EQ(test::complete_run_count(one), 12u);
  {
    const CsvTable cluster = test::results_without_wall_clock(one + "/results.csv");
    EXPECT_EQ(cluster.header, local.header);
    EXPECT_EQ(cluster.rows, local.rows);
  }

  // 2. Cancelled midway, then submitted again.
  const std::string two = dir_ + "/two";
  const Submission second = submit(*cluster_, sweep, two);
  ASSERT_EQ(second.status, 0) << second.out << second.err;
  ASSERT_NE(second.array_job, "") << second.out;
  ASSERT_NE(second.collect_job, "") << second.out;
  EXPECT_EQ(second.out, submission_text(second, two));
  EXPECT_EQ(second.shards, "1-4");
  // Cancelled once every run of one shard is complete: the others are still running or pending
  // (two CPUs, four shards), so the resubmission must leave that shard out.
  const std::map<std::size_t, std::string> runs = manifest_runs(two);
  ASSERT_EQ(runs.size(), 12u) << test::read_file(two + "/manifest.json");
  const auto shard_done = [&](int shard) {
    for (const auto& [index, id] : runs)
      if (static_cast<int>(index % kShards) + 1 == shard && !run_is_complete(two + "/runs/" + id))
        return false;
    return true;
  };
  ASSERT_TRUE(test::poll_until(
      [&] {
        for (int shard = 1; shard <= kShards; ++shard)
          if (shard_done(shard)) return true;
        return false;
      },
      std::chrono::seconds(120), std::chrono::milliseconds(50)))
      << "no shard complete in 120 s\n"
      << cluster_->logs({two});
  std::string cancel_out;
  ASSERT_EQ(test::run_shell(cluster_->client("scancel " + second.array_job + " " +
                                             second.collect_job + " 2>&1"),
                            &cancel_out),
            0)
      << cancel_out;
  ASSERT_TRUE(
      cluster_->wait_left_queue({second.array_job, second.collect_job}, std::chrono::seconds(60)))
      << "the cancelled jobs did not leave the queue in 60 s\n"
      << cluster_->logs({two});
  std::map<std::string, std::pair<ino_t, long long>> done_before;
  std::set<int> shards_to_do;
  std::size_t incomplete = 0;
  for (const auto& [index, id] : runs) {
    const std::string run_dir = two + "/runs/" + id;
    if (run_is_complete(run_dir)) {
      done_before[id] = file_stamp(run_dir + "/summary.json");
    } else {
      ++incomplete;
      shards_to_do.insert(static_cast<int>(index % kShards) + 1);
    }
  }
  ASSERT_LT(done_before.size(), 12u) << "the scancel came after every run had ended: the runs are "
                                        "too short for this machine";
  ASSERT_LT(shards_to_do.size(), static_cast<std::size_t>(kShards));

  std::cout << "slurm_cluster_test: the scancel left " << done_before.size()
            << " of 12 runs complete; shards left: " << shards_to_do.size() << " of 4\n";

  const Submission third = submit(*cluster_, sweep, two);
  ASSERT_EQ(third.status, 0) << third.out << third.err;
  ASSERT_NE(third.array_job, "") << third.out;
  ASSERT_NE(third.collect_job, "") << third.out;
  EXPECT_EQ(array_tasks(third.shards), shards_to_do) << third.shards;
  EXPECT_EQ(third.runs_to_do, incomplete);
  EXPECT_EQ(third.out, submission_text(third, two));
  ASSERT_TRUE(
      cluster_->wait_left_queue({third.array_job, third.collect_job}, std::chrono::seconds(180)))
      << "the resubmitted jobs did not end in 180 s\n"
      << cluster_->logs({two});
  EXPECT_NE(test::read_file(two + "/slurm/logs/collect-" + third.collect_job + ".log")
                .find("12 of 12 runs complete"),
            std::string::npos)
      << cluster_->logs({two});
  // The array ran exactly those shards: one log each.
  std::set<int> logged;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(two + "/slurm/logs", ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "array-" + third.array_job + "_";
    if (name.rfind(prefix, 0) == 0) logged.insert(std::stoi(name.substr(prefix.size())));
  }
  EXPECT_EQ(logged, shards_to_do);
  const CsvTable resumed = test::results_without_wall_clock(two + "/results.csv");
  EXPECT_EQ(resumed.header, local.header);
  EXPECT_EQ(resumed.rows, local.rows);
  // The runs complete before the resubmission were not run again.
  for (const auto& [id, stamp] : done_before)
    EXPECT_EQ(file_stamp(two + "/runs/" + id + "/summary.json"), stamp) << id;

  // 3. Once more: nothing left to run, nothing submitted.
  const Submission fourth = submit(*cluster_, sweep, two);
  EXPECT_EQ(fourth.status, 0) << fourth.err;
  EXPECT_EQ(fourth.out,
            "nothing to submit: all 12 runs are complete\nresults: " + two + "/results.csv\n");
  std::string queue;
  EXPECT_EQ(test::run_shell(cluster_->client("squeue -h 2>&1"), &queue), 0);
  EXPECT_EQ(queue, "");
}

}  // namespace slurm_cluster_test
}  // namespace vtr
