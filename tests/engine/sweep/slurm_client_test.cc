// sbatch and squeue as vtr calls them, against stand-in programs that record their arguments.
#include "engine/sweep/slurm_client.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "tests/test_support.h"

namespace vtr {
namespace slurm_client_test {

// An executable shell script `name` in `dir` with `body`; returns its path.
std::string write_program(const std::string& dir, const std::string& name,
                          const std::string& body) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << "#!/bin/sh\n" << body;
  ::chmod(path.c_str(), 0755);
  return path;
}

// The message of the runtime_error that `f` throws; empty when it does not throw.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SlurmClient, ParsableAnswersGiveTheJobId) {
  EXPECT_EQ(parse_sbatch_job_id("4242\n"), "4242");
  EXPECT_EQ(parse_sbatch_job_id("17;cluster-a\n"), "17");
  EXPECT_EQ(error_of([] { parse_sbatch_job_id("Submitted batch job 5\n"); }),
            "sbatch answered 'Submitted batch job 5' instead of a job id");
  EXPECT_NE(error_of([] { parse_sbatch_job_id(""); }), "");
  EXPECT_NE(error_of([] { parse_sbatch_job_id("12a"); }), "");
  EXPECT_NE(error_of([] { parse_sbatch_job_id("123456789012345678901"); }), "");
}

TEST(SlurmClient, SubmitPassesTheOptionsBeforeTheScriptAndReturnsTheId) {
  const std::string dir = test::make_temp_dir("slurm-client-submit");
  const std::string sbatch = write_program(
      dir, "sbatch", "for a in \"$@\"; do echo \"$a\"; done > '" + dir + "/args'\necho 31337\n");
  EXPECT_EQ(sbatch_submit(sbatch, {"--array=1-3,5", "--dependency=afterany:9"}, dir + "/s b"),
            "31337");
  EXPECT_EQ(test::read_file(dir + "/args"),
            "--parsable\n--array=1-3,5\n--dependency=afterany:9\n" + dir + "/s b\n");
}

TEST(SlurmClient, ARefusalCarriesSbatchsOwnMessage) {
  const std::string dir = test::make_temp_dir("slurm-client-refuse");
  const std::string sbatch = write_program(
      dir, "sbatch",
      "echo 'sbatch: error: some warning' >&2\n"
      "echo 'sbatch: error: Batch job submission failed: Invalid partition name specified' >&2\n"
      "exit 1\n");
  EXPECT_EQ(
      error_of([&] { sbatch_submit(sbatch, {}, "/x/array.sbatch"); }),
      "sbatch refused /x/array.sbatch: sbatch: error: some warning / sbatch: error: Batch job "
      "submission failed: Invalid partition name specified");
  const std::string silent = write_program(dir, "silent", "exit 3\n");
  EXPECT_EQ(error_of([&] { sbatch_submit(silent, {}, "/x/s"); }),
            "sbatch refused /x/s: exit code 3, no message");
}

TEST(SlurmClient, SbatchSeesNeitherSbatchWaitNorSbatchArrayInxButTheOtherVariables) {
  const std::string dir = test::make_temp_dir("slurm-client-env");
  const std::string sbatch = write_program(
      dir, "sbatch",
      "echo \"wait=$SBATCH_WAIT array=$SBATCH_ARRAY_INX account=$SBATCH_ACCOUNT\" > '" + dir +
          "/env'\necho 5\n");
  ::setenv("SBATCH_WAIT", "1", 1);
  ::setenv("SBATCH_ARRAY_INX", "1-9", 1);
  ::setenv("SBATCH_ACCOUNT", "proj", 1);
  EXPECT_EQ(sbatch_submit(sbatch, {}, "/x/s"), "5");
  for (const char* name : {"SBATCH_WAIT", "SBATCH_ARRAY_INX", "SBATCH_ACCOUNT"}) ::unsetenv(name);
  EXPECT_EQ(test::read_file(dir + "/env"), "wait= array= account=proj\n");
}

TEST(SlurmClient, AnAnswerWithoutAJobIdQuotesWhatSbatchSaid) {
  const std::string dir = test::make_temp_dir("slurm-client-noid");
  const std::string sbatch =
      write_program(dir, "sbatch", "echo 'sbatch: Job 3 to start at 2026-12-18T20:00:00' >&2\n");
  EXPECT_EQ(error_of([&] { sbatch_submit(sbatch, {}, "/x/s"); }),
            "sbatch answered '' instead of a job id (it said: sbatch: Job 3 to start at "
            "2026-12-18T20:00:00)");
}

TEST(SlurmClient, AQueueTooLongToReadWholeIsAnErrorNotAnEmptyQueue) {
  const std::string dir = test::make_temp_dir("slurm-client-long");
  // 1.2 MiB of other jobs before this sweep's: the check must not pass on a cut list.
  const std::string squeue =
      write_program(dir, "squeue",
                    "yes '1|RUNNING|/other/slurm/array.sbatch' | head -c 1258291\n"
                    "echo '7|PENDING|/s/slurm/array.sbatch'\n");
  EXPECT_EQ(error_of([&] { queued_jobs_of(squeue, {"/s/slurm/array.sbatch"}); }),
            "squeue --me listed more than 1 MiB of jobs; cannot check that no job of this sweep "
            "is queued");
}

TEST(SlurmClient, SqueueLinesSplitIntoIdStateAndScript) {
  const std::vector<QueuedJob> jobs = parse_squeue_jobs(
      "12_[3-4]|PENDING|/a/slurm/array.sbatch\n12_1|RUNNING|/a|b c\n\n"
      "13|PENDING|(null)\n");
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].id, "12_[3-4]");
  EXPECT_EQ(jobs[0].state, "PENDING");
  EXPECT_EQ(jobs[0].script, "/a/slurm/array.sbatch");
  EXPECT_EQ(jobs[1].script, "/a|b c");
  EXPECT_EQ(jobs[2].script, "(null)");
  EXPECT_NE(error_of([] { parse_squeue_jobs("12 PENDING\n"); }), "");
}

TEST(SlurmClient, QueuedJobsOfAreOnlyThoseOfTheGivenScripts) {
  const std::string dir = test::make_temp_dir("slurm-client-squeue");
  const std::string squeue = write_program(dir, "squeue",
                                           "echo \"$@\" > '" + dir +
                                               "/args'\n"
                                               "echo '7_[2-4]|PENDING|/s/one/slurm/array.sbatch'\n"
                                               "echo '7_1|RUNNING|/s/one/slurm/array.sbatch'\n"
                                               "echo '8|PENDING|/s/one/slurm/collect.sbatch'\n"
                                               "echo '9|RUNNING|/s/other/slurm/array.sbatch'\n");
  const std::vector<QueuedJob> mine =
      queued_jobs_of(squeue, {"/s/one/slurm/array.sbatch", "/s/one/slurm/collect.sbatch"});
  ASSERT_EQ(mine.size(), 3u);
  EXPECT_EQ(mine[0].id, "7_[2-4]");
  EXPECT_EQ(mine[1].state, "RUNNING");
  EXPECT_EQ(mine[2].id, "8");
  EXPECT_EQ(test::read_file(dir + "/args"), "--me --noheader --format=%i|%T|%o\n");
  const std::string broken = write_program(dir, "broken", "echo 'squeue: error: x' >&2; exit 1\n");
  EXPECT_EQ(error_of([&] { queued_jobs_of(broken, {}); }), "squeue failed: squeue: error: x");
}

}  // namespace slurm_client_test
}  // namespace vtr
