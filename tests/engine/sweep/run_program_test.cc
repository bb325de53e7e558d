// Running sbatch-like helper programs: exit codes, both streams, the time limit, the output cap.
#include "engine/sweep/run_program.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "tests/test_support.h"

namespace vtr {
namespace run_program_test {

const std::string kSh = "/bin/sh";

TEST(RunProgram, KeepsBothStreamsAndTheExitCode) {
  const ProgramOutput output =
      run_program({kSh, "-c", "printf 'out 1\\n'; printf 'err 2' >&2; exit 7"}, 10.0);
  EXPECT_EQ(output.exit_code, 7);
  EXPECT_EQ(output.out, "out 1\n");
  EXPECT_EQ(output.err, "err 2");
  EXPECT_FALSE(output.timed_out);
}

TEST(RunProgram, StdinIsEmptySoAProgramThatReadsItDoesNotWait) {
  const ProgramOutput output = run_program({kSh, "-c", "cat; echo done"}, 10.0);
  EXPECT_EQ(output.exit_code, 0);
  EXPECT_EQ(output.out, "done\n");
}

TEST(RunProgram, ASignalIsReportedAs128PlusItsNumber) {
  const ProgramOutput output = run_program({kSh, "-c", "kill -9 $$"}, 10.0);
  EXPECT_EQ(output.exit_code, 128 + 9);
}

TEST(RunProgram, APastTheLimitProgramIsKilledInTime) {
  // With its streams open (reading them waits), and with them closed (reaping it waits).
  for (const std::string command :
       {"echo started; exec sleep 30", "echo started; exec sleep 30 >/dev/null 2>&1"}) {
    const auto start = std::chrono::steady_clock::now();
    const ProgramOutput output = run_program({kSh, "-c", command}, 0.3);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(output.timed_out) << command;
    EXPECT_EQ(output.exit_code, 128 + 9) << command;
    EXPECT_EQ(output.out, "started\n") << command;
    EXPECT_LT(took, 10.0) << command;
    EXPECT_GE(took, 0.3) << command;
  }
}

TEST(RunProgram, AStopRequestEndsTheProgramWithSigtermAndDoesNotWaitForItsChildren) {
  const std::string dir = test::make_temp_dir("run-program-stop");
  std::atomic<bool> stop{false};
  std::thread signal([&stop] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  // The shell dies of SIGTERM; its background child keeps stdout open and writes `later` after
  // 2 s (the kill deadline after a stop): the file is not there yet when run_program returns.
  const ProgramOutput output = run_program(
      {kSh, "-c", "(sleep 2; : > '" + dir + "/later') & echo started; wait"}, 30.0, {}, &stop);
  const bool child_done = std::filesystem::exists(dir + "/later");
  signal.join();
  EXPECT_TRUE(output.stopped);
  EXPECT_FALSE(output.timed_out);
  EXPECT_EQ(output.exit_code, 128 + SIGTERM);
  EXPECT_EQ(output.out, "started\n");
  EXPECT_FALSE(child_done) << "run_program waited for the program's child";
}

TEST(RunProgram, UnsetVariablesAreNotInTheProgramsEnvironment) {
  ::setenv("VTR_RUN_PROGRAM_A", "a", 1);
  ::setenv("VTR_RUN_PROGRAM_B", "b", 1);
  const ProgramOutput output =
      run_program({kSh, "-c", "echo \"${VTR_RUN_PROGRAM_A:-unset} ${VTR_RUN_PROGRAM_B:-unset}\""},
                  10.0, {"VTR_RUN_PROGRAM_A"});
  ::unsetenv("VTR_RUN_PROGRAM_A");
  ::unsetenv("VTR_RUN_PROGRAM_B");
  EXPECT_EQ(output.out, "unset b\n");
}

TEST(RunProgram, OutputPastTheCapIsReadAndDropped) {
  const ProgramOutput output =
      run_program({kSh, "-c", "head -c 3145728 /dev/zero; echo tail >&2"}, 30.0);
  EXPECT_EQ(output.exit_code, 0);
  EXPECT_EQ(output.out.size(), kMaxProgramOutputBytes);
  EXPECT_EQ(output.err, "tail\n");
}

TEST(RunProgram, AProgramThatCannotStartThrows) {
  EXPECT_THROW(run_program({"/nonexistent/program"}, 1.0), std::runtime_error);
  EXPECT_THROW(run_program({}, 1.0), std::runtime_error);
}

TEST(RunProgram, FindOnPathLooksInEachDirectoryOfPath) {
  const std::string dir = test::make_temp_dir("find-on-path");
  const std::string tool = dir + "/b/mytool";
  std::filesystem::create_directories(dir + "/a");
  std::filesystem::create_directories(dir + "/b");
  std::ofstream(dir + "/a/mytool") << "not executable\n";
  std::ofstream(tool) << "#!/bin/sh\n";
  ::chmod(tool.c_str(), 0755);
  const char* old = std::getenv("PATH");
  const std::string saved = old != nullptr ? old : "";
  ::setenv("PATH", (dir + "/a:" + dir + "/b").c_str(), 1);
  EXPECT_EQ(find_on_path("mytool"), tool);
  EXPECT_EQ(find_on_path("no-such-tool-xyz"), "");
  EXPECT_EQ(find_on_path(""), "");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(find_on_path(tool), tool);
  EXPECT_EQ(find_on_path(dir + "/a/mytool"), "");
  EXPECT_FALSE(find_on_path("sh").empty());
}

}  // namespace run_program_test
}  // namespace vtr
