// `vtr sweep --slurm` end to end against stand-in sbatch and squeue programs (no cluster): the
// scripts and submissions, resubmitting only the shards with runs to do, the tasks run by hand
// as SLURM would run them, refusals and bad options. tests/integration/slurm_cluster_test.cc
// does the same on a real one-node SLURM.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "engine/csv_table.h"
#include "engine/sweep/sweep_record.h"
#include "tests/integration/sweep_fixture.h"
#include "tests/test_support.h"

namespace vtr {
namespace sweep_slurm_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

// A 6-run sweep in `dir` (the ground test, 2 s runs: 2 FOVs x 3 seeds).
std::string write_small_sweep(const std::string& dir) {
  return test::write_ground_test_sweep(dir, 2.0);
}

// Stand-ins in DIR/bin, shell builtins only (PATH holds nothing else): sbatch appends its
// arguments as one line to DIR/sbatch.log and answers job ids 101, 102, ... (or, with
// DIR/sbatch.refuse holding N, refuses its N-th call like a real sbatch); squeue prints
// DIR/queue.
std::string write_fake_slurm(const std::string& dir) {
  fs::create_directories(dir + "/bin");
  const std::string sbatch = dir + "/bin/sbatch", squeue = dir + "/bin/squeue";
  std::ofstream(sbatch) << "#!/bin/sh\nn=0\n[ -f '" << dir << "/count' ] && read n < '" << dir
                        << "/count'\nn=$((n + 1))\necho $n > '" << dir << "/count'\n"
                        << "if [ -f '" << dir << "/sbatch.refuse' ]; then read r < '" << dir
                        << "/sbatch.refuse'; if [ \"$r\" = \"$n\" ]; then\n"
                        << "  echo 'sbatch: error: Batch job submission failed: Invalid account "
                           "or account/partition combination specified' >&2; exit 1; fi; fi\n"
                        << "echo \"$*\" >> '" << dir << "/sbatch.log'\necho $((100 + n))\n";
  std::ofstream(squeue) << "#!/bin/sh\n[ -f '" << dir << "/queue' ] || exit 0\n"
                        << "while read -r line; do echo \"$line\"; done < '" << dir << "/queue'\n";
  ::chmod(sbatch.c_str(), 0755);
  ::chmod(squeue.c_str(), 0755);
  return "env PATH='" + dir + "/bin' ";
}

// Runs task `task` of the array script as SLURM would: from another directory, with the task
// variables set. Returns the exit code.
int run_task(const std::string& script, int task) {
  return test::run_shell("cd / && SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                         " SLURM_CPUS_PER_TASK=1 bash '" + script + "' >/dev/null 2>&1");
}

TEST(SweepSlurm, SubmitsTheArrayThenTheCollectJobAfterItAndResubmitsOnlyWhatIsMissing) {
  const std::string dir = test::make_temp_dir("sweep-slurm-flow");
  const std::string sweep = write_small_sweep(dir);
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + sweep + " --out " + dir + "/local 2>/dev/null"), 0);
  const std::string fake = write_fake_slurm(dir);
  fs::create_directories(dir + "/sub");
  // Submitted from another directory with relative paths: the scripts hold absolute ones.
  const std::string submit = "cd '" + dir + "/sub' && " + fake + kVtr +
                             " sweep ../sweep.yaml --out ../cluster --slurm --array 4 "
                             "--sbatch-arg --account=proj 2>'" +
                             dir + "/err.txt'";
  std::string out;
  ASSERT_EQ(test::run_shell(submit, &out), 0) << test::read_file(dir + "/err.txt");
  const std::string cluster = dir + "/cluster", slurm = cluster + "/slurm";
  EXPECT_EQ(out,
            "array job 101: shards 1-4 of 4 (6 runs to do)\n"
            "collect job 102: vtr collect " +
                cluster +
                ", once the array has ended\n"
                "watch: squeue -j 101,102\ncancel: scancel 101 102\nresults: " +
                cluster + "/results.csv\n");
  // Every option vtr sets goes on the command line too, where it outranks SBATCH_* variables.
  const std::string array_options = "--parsable --job-name=vtr-sweep-small --output=" + slurm +
                                    "/logs/array-%A_%a.log --cpus-per-task=1 --account=proj";
  const std::string collect_options = "--parsable --job-name=vtr-collect-small --output=" + slurm +
                                      "/logs/collect-%j.log --cpus-per-task=1 "
                                      "--account=proj";
  EXPECT_EQ(test::read_file(dir + "/sbatch.log"),
            array_options + " --array=1-4 " + slurm + "/array.sbatch\n" + collect_options +
                " --dependency=afterany:101 " + slurm + "/collect.sbatch\n");
  const std::string array_script = test::read_file(slurm + "/array.sbatch");
  EXPECT_NE(array_script.find("#SBATCH --account=proj\n"), std::string::npos);
  EXPECT_NE(array_script.find("exec '" + kVtr + "' sweep '" + dir + "/sweep.yaml' --out '" +
                              cluster + "'"),
            std::string::npos)
      << array_script;
  EXPECT_TRUE(fs::is_directory(slurm + "/logs"));
  EXPECT_TRUE(fs::exists(cluster + "/manifest.json"));
  CsvTable submissions = read_csv_file(slurm + "/submissions.csv");
  ASSERT_EQ(submissions.rows.size(), 1u);
  EXPECT_EQ(submissions.text("array_job")[0], "101");
  EXPECT_EQ(submissions.text("collect_job")[0], "102");
  EXPECT_EQ(submissions.text("array")[0], "1-4");
  EXPECT_EQ(submissions.text("runs_to_do")[0], "6");

  // Tasks 1 and 3 run; 2 and 4 are cancelled before they start. Shard s holds the runs with
  // index % 4 == s - 1: {0, 4}, {1, 5}, {2}, {3}.
  ASSERT_EQ(run_task(slurm + "/array.sbatch", 1), 0);
  ASSERT_EQ(run_task(slurm + "/array.sbatch", 3), 0);
  ASSERT_EQ(test::run_shell(submit, &out), 0) << test::read_file(dir + "/err.txt");
  EXPECT_EQ(out.substr(0, out.find('\n')), "array job 103: shards 2,4 of 4 (3 runs to do)");
  EXPECT_NE(
      test::read_file(dir + "/sbatch.log")
          .find(array_options + " --array=2,4 " + slurm + "/array.sbatch\n" + collect_options +
                " --dependency=afterany:103 " + slurm + "/collect.sbatch\n"),
      std::string::npos);
  submissions = read_csv_file(slurm + "/submissions.csv");
  ASSERT_EQ(submissions.rows.size(), 2u);
  EXPECT_EQ(submissions.text("array")[1], "2,4");
  ASSERT_EQ(run_task(slurm + "/array.sbatch", 2), 0);
  ASSERT_EQ(run_task(slurm + "/array.sbatch", 4), 0);
  ASSERT_EQ(test::run_shell("cd / && bash '" + slurm + "/collect.sbatch' >/dev/null 2>&1"), 0);
  const CsvTable local = test::results_without_wall_clock(dir + "/local/results.csv");
  const CsvTable merged = test::results_without_wall_clock(cluster + "/results.csv");
  ASSERT_EQ(local.rows.size(), 6u);
  EXPECT_EQ(merged.header, local.header);
  EXPECT_EQ(merged.rows, local.rows);

  // Everything done: nothing is submitted, results.csv is rebuilt here.
  fs::remove(cluster + "/results.csv");
  ASSERT_EQ(test::run_shell(submit, &out), 0);
  EXPECT_EQ(out,
            "nothing to submit: all 6 runs are complete\nresults: " + cluster + "/results.csv\n");
  EXPECT_EQ(test::results_without_wall_clock(cluster + "/results.csv").rows, local.rows);
  EXPECT_EQ(read_csv_file(slurm + "/submissions.csv").rows.size(), 2u);
  // A dry run only looks: it does not rebuild results.csv.
  fs::remove(cluster + "/results.csv");
  ASSERT_EQ(test::run_shell(submit + " --dry-run", &out), 0);
  EXPECT_EQ(out.substr(0, out.find('\n')), "nothing to submit: all 6 runs are complete");
  EXPECT_FALSE(fs::exists(cluster + "/results.csv"));
}

TEST(SweepSlurm, RefusesWhileJobsOfTheSameSweepAreQueuedAndSubmitsNothing) {
  const std::string dir = test::make_temp_dir("sweep-slurm-queued");
  const std::string sweep = write_small_sweep(dir);
  const std::string fake = write_fake_slurm(dir);
  const std::string slurm = dir + "/cluster/slurm";
  std::ofstream(dir + "/queue") << "7|RUNNING|/elsewhere/slurm/array.sbatch\n"
                                << "101_[2-4]|PENDING|" << slurm << "/array.sbatch\n"
                                << "101_1|RUNNING|" << slurm << "/array.sbatch\n"
                                << "102|PENDING|" << slurm << "/collect.sbatch\n";
  std::string err;
  EXPECT_EQ(test::run_shell(fake + kVtr + " sweep " + sweep + " --out " + dir +
                                "/cluster --slurm --array 4 2>&1 >/dev/null",
                            &err),
            2);
  EXPECT_NE(err.find("--slurm: jobs of this sweep directory have not ended: 101_[2-4] (PENDING), "
                     "101_1 (RUNNING), 102 (PENDING); wait for them (squeue -j 101,102) or cancel "
                     "them (scancel 101 102), then submit again"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/sbatch.log"));
  // Only the lock of the submission is there: no script, manifest or record.
  EXPECT_FALSE(fs::exists(slurm + "/array.sbatch"));
  EXPECT_FALSE(fs::exists(dir + "/cluster/manifest.json"));
  EXPECT_FALSE(fs::exists(slurm + "/submissions.csv"));
}

TEST(SweepSlurm, VtrAtSubmissionNamesTheBinaryOfTheTasksAndIsChecked) {
  const std::string dir = test::make_temp_dir("sweep-slurm-vtr");
  const std::string sweep = write_small_sweep(dir);
  const std::string fake = write_fake_slurm(dir);
  fs::create_symlink(kVtr, dir + "/bin/vtr-copy");
  std::string err;
  EXPECT_EQ(test::run_shell("VTR=" + dir + "/bin/vtr-copy " + fake + kVtr + " sweep " + sweep +
                                " --out " + dir + "/c --slurm 2>&1 >/dev/null",
                            &err),
            0)
      << err;
  EXPECT_NE(err.find("the tasks run " + dir + "/bin/vtr-copy (VTR)"), std::string::npos) << err;
  EXPECT_NE(test::read_file(dir + "/c/slurm/array.sbatch").find("exec '" + dir + "/bin/vtr-copy'"),
            std::string::npos);
  EXPECT_EQ(test::run_shell("VTR=/nowhere/vtr " + fake + kVtr + " sweep " + sweep + " --out " +
                                dir + "/d --slurm 2>&1 >/dev/null",
                            &err),
            2);
  EXPECT_NE(err.find("VTR: '/nowhere/vtr' (the environment's VTR, the binary the tasks would "
                     "run) is not an executable file"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/d"));
}

TEST(SweepSlurm, WithoutSbatchOnPathExitsTwoAndWritesNothingButADryRunWritesTheScripts) {
  const std::string dir = test::make_temp_dir("sweep-slurm-nosbatch");
  const std::string sweep = write_small_sweep(dir);
  fs::create_directories(dir + "/empty");
  const std::string no_slurm = "env PATH='" + dir + "/empty' ";
  std::string err;
  EXPECT_EQ(test::run_shell(no_slurm + kVtr + " sweep " + sweep + " --out " + dir +
                                "/c --slurm 2>&1 >/dev/null",
                            &err),
            2);
  EXPECT_NE(err.find("vtr: error: <command line>: --slurm: sbatch is not on PATH: this machine "
                     "is not a SLURM submit host"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/c"));
  std::string out;
  ASSERT_EQ(test::run_shell(no_slurm + kVtr + " sweep " + sweep + " --out " + dir +
                                "/c --slurm --array 4 --cpus-per-task 2 --dry-run 2>/dev/null",
                            &out),
            0);
  const std::string slurm = dir + "/c/slurm";
  EXPECT_EQ(out,
            "dry run, nothing submitted: shards 1-4 of 4 (6 runs to do)\n"
            "jobid=$(sbatch --parsable '--job-name=vtr-sweep-small' '--output=" +
                slurm + "/logs/array-%A_%a.log' '--cpus-per-task=2' '--array=1-4' '" + slurm +
                "/array.sbatch')\n"
                "sbatch --parsable --dependency=afterany:$jobid "
                "'--job-name=vtr-collect-small' '--output=" +
                slurm + "/logs/collect-%j.log' '--cpus-per-task=1' '" + slurm +
                "/collect.sbatch'\n");
  EXPECT_NE(test::read_file(slurm + "/array.sbatch").find("#SBATCH --cpus-per-task=2\n"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(slurm + "/collect.sbatch"));
  EXPECT_FALSE(fs::exists(slurm + "/submissions.csv"));
}

TEST(SweepSlurm, ASbatchRefusalExitsOneWithSbatchsMessage) {
  const std::string dir = test::make_temp_dir("sweep-slurm-refused");
  const std::string sweep = write_small_sweep(dir);
  const std::string fake = write_fake_slurm(dir);
  std::ofstream(dir + "/sbatch.refuse") << "1\n";
  std::string err;
  EXPECT_EQ(test::run_shell(fake + kVtr + " sweep " + sweep + " --out " + dir +
                                "/c --slurm --partition nope 2>&1 >/dev/null",
                            &err),
            1);
  EXPECT_NE(err.find("vtr: failure: sbatch refused " + dir +
                     "/c/slurm/array.sbatch: sbatch: error: Batch job submission failed: Invalid "
                     "account or account/partition combination specified"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir + "/c/slurm/submissions.csv"));
  // The array goes in, the collect job is refused: the message says what is queued and what to do.
  std::ofstream(dir + "/sbatch.refuse") << "3\n";
  EXPECT_EQ(
      test::run_shell(
          fake + kVtr + " sweep " + sweep + " --out " + dir + "/c --slurm 2>&1 >/dev/null", &err),
      1);
  EXPECT_NE(err.find("; the array job 102 is submitted: run `vtr collect " + dir +
                     "/c` once it has ended, or `scancel 102`"),
            std::string::npos)
      << err;
  const CsvTable submissions = read_csv_file(dir + "/c/slurm/submissions.csv");
  ASSERT_EQ(submissions.rows.size(), 1u);
  EXPECT_EQ(submissions.text("array_job")[0], "102");
  EXPECT_EQ(submissions.text("collect_job")[0], "");
  EXPECT_EQ(submissions.text("array")[0], "1-6");  // one task per run by default
}

TEST(SweepSlurm, SigtermWhileSbatchRunsEndsItAndExits130SayingWhatWentIn) {
  const std::string dir = test::make_temp_dir("sweep-slurm-sigterm");
  const std::string sweep = write_small_sweep(dir);
  const std::string fake = write_fake_slurm(dir);
  // The array goes in; the collect job's sbatch hangs, and vtr gets SIGTERM meanwhile (sbatch
  // does not: vtr must end it rather than wait). A hang that vtr waited out would leave
  // DIR/finished behind.
  const std::string slow = dir + "/bin/sbatch";
  fs::rename(slow, dir + "/bin/sbatch-fast");
  std::ofstream(slow) << "#!/bin/sh\nn=0\n[ -f '" << dir << "/calls' ] && read n < '" << dir
                      << "/calls'\nn=$((n + 1))\necho $n > '" << dir << "/calls'\n"
                      << "if [ $n = 2 ]; then : > '" << dir << "/started'; /bin/sleep 2; : > '"
                      << dir << "/finished'; fi\nexec '" << dir << "/bin/sbatch-fast' \"$@\"\n";
  ::chmod(slow.c_str(), 0755);
  std::string out;
  ASSERT_EQ(
      test::run_shell("(" + fake + kVtr + " sweep " + sweep + " --out " + dir + "/c --slurm 2>'" +
                          dir + "/err.txt' & pid=$!; i=0; while [ ! -f '" + dir +
                          "/started' ] && [ $i -lt 1200 ]; do /bin/sleep 0.05; "
                          "i=$((i + 1)); done; kill -TERM $pid; wait $pid; "
                          "echo \"exit $?\")",
                      &out),
      0);
  EXPECT_EQ(out, "exit 130\n") << test::read_file(dir + "/err.txt");
  EXPECT_FALSE(fs::exists(dir + "/finished")) << "vtr waited for sbatch instead of ending it";
  EXPECT_NE(test::read_file(dir + "/err.txt")
                .find("vtr: interrupted by a signal before the collect job was submitted "
                      "(`squeue --me` tells if it went in); the array job 101 is submitted: run "
                      "`vtr collect " +
                      dir + "/c` once it has ended, or `scancel 101`"),
            std::string::npos)
      << test::read_file(dir + "/err.txt");
  const CsvTable submissions = read_csv_file(dir + "/c/slurm/submissions.csv");
  ASSERT_EQ(submissions.rows.size(), 1u);
  EXPECT_EQ(submissions.text("array_job")[0], "101");
  EXPECT_EQ(submissions.text("collect_job")[0], "");
  EXPECT_EQ(test::read_file(dir + "/sbatch.log").find("collect.sbatch"), std::string::npos);
}

TEST(SweepSlurm, BadOptionsExitTwoNamingTheOptionAndWriteNothing) {
  const std::string dir = test::make_temp_dir("sweep-slurm-bad");
  const std::string sweep = write_small_sweep(dir);
  const std::string fake = write_fake_slurm(dir);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--slurm --array 0", "--array: expected a whole number from 1 to 1000"},
      {"--slurm --array 1001", "--array: expected a whole number from 1 to 1000"},
      {"--slurm --cpus-per-task 0", "--cpus-per-task"},
      {"--slurm --time 2h", "--time: expected SLURM's MM, MM:SS, HH:MM:SS"},
      {"--slurm --partition 'a b'", "--partition: expected partition names"},
      {"--slurm --sbatch-arg --array=1-2", "--sbatch-arg: '--array=1-2' sets --array"},
      {"--slurm --sbatch-arg=-o/tmp/x", "--sbatch-arg: '-o/tmp/x' sets --output"},
      {"--slurm --sbatch-arg=--wait", "--sbatch-arg: '--wait' sets --wait"},
      {"--slurm --max-running 0", "--max-running: expected a whole number from 1 to 1000"},
      {"--slurm --cpus-per-task 257", "--cpus-per-task: expected a whole number from 1 to 256"},
      {"--array 4", "--array requires --slurm"},
      {"--dry-run", "--dry-run requires --slurm"},
      {"--slurm --shard 1/2", "--shard excludes --slurm"},
      {"--slurm --jobs 2", "excludes --slurm"},
  };
  for (const auto& [args, message] : cases) {
    std::string err;
    EXPECT_EQ(test::run_shell(fake + kVtr + " sweep " + sweep + " --out " + dir + "/c " + args +
                                  " 2>&1 >/dev/null",
                              &err),
              2)
        << args;
    EXPECT_NE(err.find(message), std::string::npos) << args << ": " << err;
    EXPECT_FALSE(fs::exists(dir + "/c")) << args;
  }
  EXPECT_FALSE(fs::exists(dir + "/sbatch.log"));
  // An --out that is, or lies below, a file.
  std::ofstream(dir + "/afile") << "x\n";
  for (const std::string& out : {dir + "/afile", dir + "/afile/sub"}) {
    std::string err;
    EXPECT_EQ(
        test::run_shell(
            fake + kVtr + " sweep " + sweep + " --out " + out + " --slurm 2>&1 >/dev/null", &err),
        2)
        << out;
    EXPECT_NE(err.find("--out: " + dir + "/afile is a file, not a directory"), std::string::npos)
        << err;
  }
}

}  // namespace sweep_slurm_test
}  // namespace vtr
