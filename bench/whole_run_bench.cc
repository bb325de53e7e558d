// Whole runs of the `vtr` binary as users start it: the 30 deg ground test on one core (wall
// time and real-time factor), sweep throughput at --jobs 1 and 2, and the peak resident set of
// 1,000- and 10,000-frame runs. Each iteration is one child process, timed by the wall clock.
#include <benchmark/benchmark.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Outcome of one child process.
struct ChildRun {
  double wall_s = 0;        ///< fork to exit, seconds
  double peak_rss_mib = 0;  ///< ru_maxrss of the child, MiB
  int exit_code = -1;
};

// Runs VTR_BINARY with `args` (output to /dev/null); `one_core` pins it to the first CPU it may
// use.
ChildRun run_vtr(const std::vector<std::string>& args, bool one_core) {
  std::vector<std::string> all = {VTR_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  cpu_set_t first;
  CPU_ZERO(&first);
  cpu_set_t allowed;
  sched_getaffinity(0, sizeof allowed, &allowed);
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &allowed)) {
      CPU_SET(c, &first);
      break;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return {};  // exit_code -1: the benchmark reports the failure
  if (pid == 0) {
    if (one_core) sched_setaffinity(0, sizeof first, &first);
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  ChildRun result;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vtr-bench-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `vtr run ground_test_fov30` on one core: LiDAR at 25 Hz, frames not recorded.
void BM_GroundTestRun(benchmark::State& state) {
  const fs::path out = scratch_dir("ground_test");
  double sim_s = 0, in_run_rtf = 0;
  for (auto _ : state) {
    const ChildRun run =
        run_vtr({"run", "ground_test_fov30", "--out", out.string(), "--overwrite", "--set",
                 "sensors.lidar.record=false", "--set", "record.overlay=false"},
                true);
    if (run.exit_code != 0) {
      state.SkipWithError("vtr run failed");
      return;
    }
    const nlohmann::json summary = read_json(out / "summary.json");
    sim_s = summary.at("sim_time_s").get<double>();
    in_run_rtf = summary.at("real_time_factor").get<double>();
    state.SetIterationTime(run.wall_s);
    state.counters["rtf"] = sim_s / run.wall_s;
  }
  state.counters["sim_s"] = sim_s;
  state.counters["rtf_in_run"] = in_run_rtf;  // the runner's own figure: without process start
  fs::remove_all(out.parent_path());
}

// The default `vtr run` (the shipped ground test records every 50th frame with its overlay)
// against the same run with recording off, as a pair: each iteration runs both on one core into
// fresh directories. rtf_ratio = recorded RTF / unrecorded RTF of the whole processes,
// rtf_in_run_ratio the same from the runner's own clock (without process start); issue 14 asks
// for >= 0.90.
void BM_RecordingPair(benchmark::State& state) {
  const fs::path dir = scratch_dir("recording_pair");
  double recorded_s = 0, unrecorded_s = 0, sim_s = 0;
  double in_run_recorded_s = 0, in_run_unrecorded_s = 0;  // the runner's own clock
  int pairs = 0;
  for (auto _ : state) {
    fs::remove_all(dir / "recorded");
    fs::remove_all(dir / "unrecorded");
    const ChildRun recorded =
        run_vtr({"run", "ground_test_fov30", "--out", (dir / "recorded").string()}, true);
    const ChildRun unrecorded =
        run_vtr({"run", "ground_test_fov30", "--out", (dir / "unrecorded").string(), "--set",
                 "sensors.lidar.record=false", "--set", "record.overlay=false"},
                true);
    if (recorded.exit_code != 0 || unrecorded.exit_code != 0) {
      state.SkipWithError("vtr run failed");
      return;
    }
    const nlohmann::json with = read_json(dir / "recorded" / "summary.json");
    const nlohmann::json without = read_json(dir / "unrecorded" / "summary.json");
    sim_s = with.at("sim_time_s").get<double>();
    in_run_recorded_s += with.at("wall_time_s").get<double>();
    in_run_unrecorded_s += without.at("wall_time_s").get<double>();
    recorded_s += recorded.wall_s;
    unrecorded_s += unrecorded.wall_s;
    ++pairs;
    state.SetIterationTime(recorded.wall_s + unrecorded.wall_s);
  }
  if (pairs > 0) {
    state.counters["rtf_recorded"] = sim_s * pairs / recorded_s;
    state.counters["rtf_unrecorded"] = sim_s * pairs / unrecorded_s;
    state.counters["rtf_ratio"] = unrecorded_s / recorded_s;
    state.counters["rtf_in_run_recorded"] = sim_s * pairs / in_run_recorded_s;
    state.counters["rtf_in_run_unrecorded"] = sim_s * pairs / in_run_unrecorded_s;
    state.counters["rtf_in_run_ratio"] = in_run_unrecorded_s / in_run_recorded_s;
    state.counters["frames_recorded"] = static_cast<double>(std::distance(
        fs::directory_iterator(dir / "recorded" / "frames" / "lidar"), fs::directory_iterator{}));
  }
  fs::remove_all(dir.parent_path());
}

// Sweep throughput: 12 shortened ground-test runs (3 lenses x 4 noise levels) at --jobs N.
void BM_SweepThroughput(benchmark::State& state) {
  const auto jobs = state.range(0);
  const fs::path dir = scratch_dir("sweep");
  {
    std::ofstream sweep(dir / "throughput.yaml");
    sweep << "name: throughput\nscenario: " VTR_SOURCE_DIR "/scenarios/ground_test_fov30.yaml\n"
          << "set: {duration_s: 20, sensors.lidar.record: false, record.overlay: false}\n"
          << "grid:\n  sensors.lidar.fov_deg: [9, 30, 45]\n"
          << "  sensors.lidar.noise.range_sigma_m: [0, 0.01, 0.02, 0.04]\n";
  }
  constexpr int kRuns = 12;
  for (auto _ : state) {
    fs::remove_all(dir / "out");
    const ChildRun run = run_vtr({"sweep", (dir / "throughput.yaml").string(), "--out",
                                  (dir / "out").string(), "--jobs", std::to_string(jobs)},
                                 false);
    if (run.exit_code != 0) {
      state.SkipWithError("vtr sweep failed");
      return;
    }
    state.SetIterationTime(run.wall_s);
    state.counters["runs_per_min"] = kRuns * 60.0 / run.wall_s;
  }
  fs::remove_all(dir.parent_path());
}

// Peak resident set of a flash_lidar_demo run of N frames at 25 Hz (frames not recorded).
void BM_RunPeakMemory(benchmark::State& state) {
  const auto frames = state.range(0);
  const fs::path out = scratch_dir("memory");
  for (auto _ : state) {
    const ChildRun run = run_vtr(
        {"run", "flash_lidar_demo", "--out", out.string(), "--overwrite", "--set",
         "duration_s=" + std::to_string(frames / 25.0), "--set", "sensors.lidar.record=false"},
        false);
    if (run.exit_code != 0) {
      state.SkipWithError("vtr run failed");
      return;
    }
    state.SetIterationTime(run.wall_s);
    state.counters["peak_rss_mib"] = run.peak_rss_mib;
    state.counters["frames"] =
        read_json(out / "summary.json").at("frames").at("lidar").get<double>();
  }
  fs::remove_all(out.parent_path());
}

BENCHMARK(BM_GroundTestRun)
    ->Name("vtr_run/ground_test_fov30/one_core")
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RecordingPair)
    ->Name("vtr_run/ground_test_fov30/recording_pair")
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepThroughput)
    ->Name("vtr_sweep/12_runs")
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunPeakMemory)
    ->Name("vtr_run/flash_lidar_demo/memory")
    ->ArgName("frames")
    ->Arg(1000)
    ->Arg(10000)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
