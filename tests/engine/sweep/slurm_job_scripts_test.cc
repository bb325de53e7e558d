// The SLURM scripts of `vtr sweep --slurm`: option checks, --array ranges, shards, quoting, and
// the scripts run by bash with what SLURM sets for a task.
#include "engine/sweep/slurm_job_scripts.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "engine/input_error.h"
#include "engine/sweep/sweep_plan.h"
#include "tests/test_support.h"

namespace vtr {
namespace slurm_job_scripts_test {

namespace fs = std::filesystem;

// The InputError of validate_slurm_options, as "KEY: MESSAGE"; empty when it passes.
std::string option_error(const SlurmJobOptions& options) {
  try {
    validate_slurm_options(options);
  } catch (const InputError& e) {
    return e.key_path() + ": " + e.message();
  }
  return "";
}

SlurmJobOptions with_args(std::vector<std::string> args) {
  SlurmJobOptions options;
  options.sbatch_args = std::move(args);
  return options;
}

TEST(SlurmJobScripts, AcceptsEverySlurmTimeFormatAndRefusesOthers) {
  for (const char* good :
       {"30", "30:00", "02:00:00", "1-12", "1-12:30", "1-12:30:00", "UNLIMITED", "INFINITE"}) {
    SlurmJobOptions options;
    options.time_limit = good;
    EXPECT_EQ(option_error(options), "") << good;
  }
  for (const char* bad :
       {"2h", "1:2:3:4", "-1", "1-", "02:00:00\n#SBATCH --wrap=x", " 30", "99999999999999999999"}) {
    SlurmJobOptions options;
    options.time_limit = bad;
    EXPECT_EQ(option_error(options).rfind("--time: expected SLURM's MM, MM:SS, HH:MM:SS", 0), 0u)
        << bad << " -> " << option_error(options);
  }
}

TEST(SlurmJobScripts, RefusesCountsOutOfRangeAndPartitionsThatAreNotNames) {
  SlurmJobOptions options;
  options.array_tasks = 1001;
  EXPECT_EQ(option_error(options), "--array: expected a task count from 1 to 1000; got 1001");
  options = {};
  options.cpus_per_task = 0;
  EXPECT_EQ(option_error(options), "--cpus-per-task: expected a CPU count from 1 to 256; got 0");
  options.cpus_per_task = 257;  // a task runs `vtr sweep --jobs C`, at most 256
  EXPECT_EQ(option_error(options), "--cpus-per-task: expected a CPU count from 1 to 256; got 257");
  options = {};
  options.max_running = 1001;
  EXPECT_EQ(option_error(options), "--max-running: expected a task count from 1 to 1000; got 1001");
  options = {};
  options.partition = "short,long.gpu-a_1";
  EXPECT_EQ(option_error(options), "");
  for (const char* bad : {"a b", "a;b", "debug\n#SBATCH --wrap=x", ",debug", "--x", ".a", "a,-b"}) {
    options.partition = bad;
    EXPECT_EQ(option_error(options).rfind("--partition: expected partition names", 0), 0u) << bad;
  }
}

TEST(SlurmJobScripts, RefusesSbatchArgsThatVtrSetsOrALineCannotCarry) {
  EXPECT_EQ(option_error(with_args({"--account=proj", "--qos=high", "-A", "--comment=a b"})), "");
  EXPECT_EQ(option_error(with_args({"--array=1-3"})),
            "--sbatch-arg: '--array=1-3' sets --array, which vtr sets itself; use --array N "
            "(tasks) and --max-running M of vtr sweep");
  // sbatch takes unambiguous prefixes of long options, and the short letters.
  EXPECT_NE(option_error(with_args({"--arr=1-3"})).find("sets --array"), std::string::npos);
  EXPECT_NE(option_error(with_args({"--depend=afterok:1"})).find("sets --dependency"),
            std::string::npos);
  EXPECT_NE(option_error(with_args({"-o/tmp/x"})).find("sets --output"), std::string::npos);
  EXPECT_NE(option_error(with_args({"-c4"})).find("use --cpus-per-task of vtr sweep"),
            std::string::npos);
  EXPECT_NE(option_error(with_args({"--time=1:00"})).find("use --time of vtr sweep"),
            std::string::npos);
  EXPECT_NE(option_error(with_args({"--wrap=echo"})).find("sets --wrap"), std::string::npos);
  EXPECT_EQ(option_error(with_args({"account=proj"})),
            "--sbatch-arg: 'account=proj' is not an sbatch option (it must start with '-'; write "
            "an option and its value as one word: -Aproj or --account=proj)");
  // Any prefix, however short, and short letters bundled behind flags that take no value.
  EXPECT_NE(option_error(with_args({"--j=foo"})).find("sets --job-name"), std::string::npos);
  EXPECT_NE(option_error(with_args({"-vc2"})).find("sets --cpus-per-task"), std::string::npos);
  EXPECT_NE(option_error(with_args({"-HvJx"})).find("sets --job-name"), std::string::npos);
  EXPECT_EQ(option_error(with_args({"-Apartition-c"})), "");  // -A's value, not letters
  EXPECT_EQ(option_error(with_args({"-H", "--hold", "--time-min=10"})), "");
  // Options that would keep sbatch from answering with a job id.
  EXPECT_NE(option_error(with_args({"--wait"})).find("sets --wait"), std::string::npos);
  EXPECT_NE(option_error(with_args({"-W"})).find("sets --wait"), std::string::npos);
  EXPECT_NE(option_error(with_args({"--test-only"})).find("use --dry-run"), std::string::npos);
  EXPECT_NE(option_error(with_args({"--help"})).find("sets --help"), std::string::npos);
  EXPECT_NE(option_error(with_args({"--=x"})).find("names no option"), std::string::npos);
  EXPECT_EQ(option_error(with_args({"--wait"})),
            "--sbatch-arg: '--wait' sets --wait, which would keep sbatch from answering with a "
            "job id; use squeue to watch the jobs: vtr needs the job id at once");
  EXPECT_NE(option_error(with_args({"-Mother"})).find("would send the jobs to another cluster"),
            std::string::npos);
  EXPECT_EQ(option_error(with_args({"-kc2"})), "");  // -k takes the rest: --no-kill=c2
  EXPECT_NE(option_error(with_args({"--comment=a\n#SBATCH --wrap=x"})).find("a newline"),
            std::string::npos);
  EXPECT_NE(option_error(with_args({"--comment=\"x\""})).find("a quote"), std::string::npos);
  EXPECT_NE(option_error(with_args({"--comment=it's"})).find("a quote"), std::string::npos);
  EXPECT_NE(option_error(with_args({"-A proj"})).find("has a space outside --key=value"),
            std::string::npos);
  EXPECT_NE(option_error(with_args({"--qos high"})).find("has a space outside --key=value"),
            std::string::npos);
}

TEST(SlurmJobScripts, PathsWithQuotesOrNewlinesAreRefusedNamingTheKey) {
  EXPECT_NO_THROW(validate_slurm_path("/shared/sweeps/a b%c'd", "--out"));
  for (const char* bad : {"/a\"b", "/a\\b", "/a\nb"}) {
    try {
      validate_slurm_path(bad, "--out");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key_path(), "--out");
    }
  }
}

TEST(SlurmJobScripts, TheDirectivesAreTheScriptsSbatchLinesOneWordEach) {
  SlurmSweepPaths paths;
  paths.vtr_binary = "/opt/vtr";
  paths.sweep_file = "/s/sweep.yaml";
  paths.sweep_dir = "/s/out 5%";
  paths.sweep_name = "small";
  SlurmJobOptions options;
  options.cpus_per_task = 2;
  options.time_limit = "10:00";
  options.sbatch_args = {"--comment=a b"};
  EXPECT_EQ(slurm_array_directives(paths, options),
            (std::vector<std::string>{"--job-name=vtr-sweep-small",
                                      "--output=/s/out 5%%/slurm/logs/array-%A_%a.log",
                                      "--cpus-per-task=2", "--time=10:00", "--comment=a b"}));
  EXPECT_EQ(slurm_collect_directives(paths, options),
            (std::vector<std::string>{"--job-name=vtr-collect-small",
                                      "--output=/s/out 5%%/slurm/logs/collect-%j.log",
                                      "--cpus-per-task=1", "--time=10:00", "--comment=a b"}));
  const std::string script = slurm_array_script(paths, options, 3);
  EXPECT_NE(script.find("#SBATCH --job-name=vtr-sweep-small\n"
                        "#SBATCH --output=\"/s/out 5%%/slurm/logs/array-%A_%a.log\"\n"
                        "#SBATCH --cpus-per-task=2\n#SBATCH --time=10:00\n"
                        "#SBATCH --comment=\"a b\"\nset -euo pipefail\n"),
            std::string::npos)
      << script;
}

TEST(SlurmJobScripts, ArrayRangesAreSlurmsSyntax) {
  EXPECT_EQ(slurm_array_ranges({1, 2, 3, 5, 7, 8}), "1-3,5,7-8");
  EXPECT_EQ(slurm_array_ranges({4}), "4");
  EXPECT_EQ(slurm_array_ranges({1, 3}), "1,3");
  EXPECT_EQ(slurm_array_ranges({}), "");
  std::vector<int> all;
  for (int i = 1; i <= 1000; ++i) all.push_back(i);
  EXPECT_EQ(slurm_array_ranges(all), "1-1000");
  EXPECT_EQ(slurm_array_value({2, 3, 4, 7}, 0), "2-4,7");
  EXPECT_EQ(slurm_array_value({2, 3, 4, 7}, 2), "2-4,7%2");
}

TEST(SlurmJobScripts, ShardsHoldingAreTheShardsInShardPutsTheRunsIn) {
  // Against in_shard by brute force, for every task count up to 13 and a scattered run list.
  const std::vector<std::size_t> runs = {0, 4, 5, 11, 12, 26, 39};
  for (int tasks = 1; tasks <= 13; ++tasks) {
    std::vector<int> expected;
    for (int shard = 1; shard <= tasks; ++shard)
      for (const std::size_t run : runs)
        if (in_shard(run, shard, tasks)) {
          expected.push_back(shard);
          break;
        }
    EXPECT_EQ(shards_holding(runs, tasks), expected) << tasks << " tasks";
  }
  EXPECT_TRUE(shards_holding({}, 4).empty());
}

TEST(SlurmJobScripts, TasksAreOnePerRunUnlessAskedAndNeverMoreThanTheRuns) {
  SlurmJobOptions options;
  EXPECT_EQ(slurm_array_tasks(options, 12), 12);
  EXPECT_EQ(slurm_array_tasks(options, 5000), 1000);
  options.array_tasks = 4;
  EXPECT_EQ(slurm_array_tasks(options, 12), 4);
  EXPECT_EQ(slurm_array_tasks(options, 3), 3);
  EXPECT_EQ(slurm_array_tasks(options, 0), 1);
}

TEST(SlurmJobScripts, ShellQuotedIsOneWordForBash) {
  const std::string dir = test::make_temp_dir("slurm-quote");
  for (const std::string text : {"plain", "a b", "it's", "$HOME `x` \"q\" \\ *", "'", ""}) {
    std::string out;
    ASSERT_EQ(test::run_shell("printf '%s|' " + shell_quoted(text), &out), 0);
    EXPECT_EQ(out, text + "|") << text;
  }
}

// A stand-in vtr that writes its working directory and arguments, one per line.
std::string write_fake_vtr(const std::string& dir) {
  const std::string path = dir + "/fake vtr";
  std::ofstream(path) << "#!/bin/sh\npwd > \"$FAKE_VTR_LOG\"\nfor a in \"$@\"; do echo \"$a\" >> "
                         "\"$FAKE_VTR_LOG\"; done\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

// Paths under `dir` for the sweep "small", with the stand-in vtr.
SlurmSweepPaths paths_in(const std::string& dir, const std::string& sweep_file,
                         const std::string& sweep_dir) {
  SlurmSweepPaths paths;
  paths.vtr_binary = write_fake_vtr(dir);
  paths.sweep_file = dir + sweep_file;
  paths.sweep_dir = dir + sweep_dir;
  paths.sweep_name = "small";
  return paths;
}

TEST(SlurmJobScripts, TheArrayScriptRunsItsShardFromAnyDirectoryWithAbsolutePaths) {
  const std::string dir = test::make_temp_dir("slurm-array-script");
  const SlurmSweepPaths paths = paths_in(dir, "/my sweep's.yaml", "/out 50%");
  SlurmJobOptions options;
  options.cpus_per_task = 3;
  options.partition = "short";
  options.time_limit = "01:30:00";
  options.sbatch_args = {"--account=proj", "--comment=two words"};
  const std::string script = slurm_array_script(paths, options, 4);
  EXPECT_NE(script.find("#SBATCH --job-name=vtr-sweep-small\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=\"" + dir + "/out 50%%/slurm/logs/array-%A_%a.log\"\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=3\n#SBATCH --partition=short\n"
                        "#SBATCH --time=01:30:00\n#SBATCH --account=proj\n"
                        "#SBATCH --comment=\"two words\"\n"),
            std::string::npos)
      << script;
  // sbatch reads #SBATCH lines only before the first command.
  EXPECT_LT(script.rfind("#SBATCH"), script.find("set -euo pipefail"));
  std::ofstream(dir + "/array.sbatch") << script;
  fs::create_directories(dir + "/elsewhere");
  // What SLURM sets for task 3 of `sbatch --array=1-4 --cpus-per-task=3`, run from another
  // directory with a relative PATH entry that must not matter.
  const std::string env =
      "FAKE_VTR_LOG='" + dir + "/log' SLURM_ARRAY_TASK_ID=3 " + "SLURM_CPUS_PER_TASK=3 ";
  ASSERT_EQ(test::run_shell("cd '" + dir + "/elsewhere' && " + env + "bash ../array.sbatch"), 0);
  EXPECT_EQ(test::read_file(dir + "/log"), dir + "/elsewhere\nsweep\n" + paths.sweep_file +
                                               "\n--out\n" + paths.sweep_dir +
                                               "\n--jobs\n3\n--shard\n3/4\n");
  // The binary is the one named at submission: a VTR in the job's environment changes nothing.
  const std::string other = dir + "/other";
  std::ofstream(other) << "#!/bin/sh\necho other > \"$FAKE_VTR_LOG\"\n";
  ::chmod(other.c_str(), 0755);
  ASSERT_EQ(
      test::run_shell("cd / && VTR='" + other + "' " + env + "bash '" + dir + "/array.sbatch'"), 0);
  EXPECT_NE(test::read_file(dir + "/log").find("--shard\n3/4\n"), std::string::npos);
  // Outside an array it refuses, naming the submission.
  std::string out;
  EXPECT_NE(
      test::run_shell("env -u SLURM_ARRAY_TASK_ID bash '" + dir + "/array.sbatch' 2>&1", &out), 0);
  EXPECT_NE(out.find("submit with sbatch --array=1-4"), std::string::npos) << out;
}

TEST(SlurmJobScripts, TheCollectScriptCollectsTheSweepDirectory) {
  const std::string dir = test::make_temp_dir("slurm-collect-script");
  const SlurmSweepPaths paths = paths_in(dir, "/sweep.yaml", "/out");
  SlurmJobOptions options;
  options.partition = "short";
  options.sbatch_args = {"--account=proj"};
  const std::string script = slurm_collect_script(paths, options);
  EXPECT_NE(script.find("#SBATCH --job-name=vtr-collect-small\n#SBATCH --output=" + dir +
                        "/out/slurm/logs/collect-%j.log\n#SBATCH --cpus-per-task=1\n"
                        "#SBATCH --partition=short\n#SBATCH --account=proj\n"),
            std::string::npos)
      << script;
  std::ofstream(dir + "/collect.sbatch") << script;
  ASSERT_EQ(
      test::run_shell("cd / && FAKE_VTR_LOG='" + dir + "/log' bash '" + dir + "/collect.sbatch'"),
      0);
  EXPECT_EQ(test::read_file(dir + "/log"), "/\ncollect\n" + paths.sweep_dir + "\n");
}

}  // namespace slurm_job_scripts_test
}  // namespace vtr
