// `vtr`: the command-line front end of the virtual test range.
#include <CLI/CLI.hpp>

#include <signal.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iostream>

#include "apps/calibration_images_command.h"
#include "apps/cli_commands.h"
#include "apps/dataset_command.h"
#include "apps/describe_command.h"
#include "apps/report_command.h"
#include "apps/sweep_commands.h"
#include "engine/did_you_mean.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/recorder.h"
#include "engine/stop_request.h"

namespace {

extern "C" void request_stop(int) {
  vtr::stop_request().store(true);
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT, SIGTERM and SIGHUP (a closed terminal) all end the work cleanly: read between physics
  // steps, and at interruption points while loading and validating (exit 130, nothing written).
  // Under `nohup` SIGHUP arrives ignored, and it stays so: the user asked the run to outlive its
  // terminal. (Decided before SIGTERM's handler goes in: tests wait for that one.)
  struct sigaction inherited_hup {};
  if (::sigaction(SIGHUP, nullptr, &inherited_hup) != 0 || inherited_hup.sa_handler != SIG_IGN)
    std::signal(SIGHUP, request_stop);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  // A reader that goes away (`vtr run ... | head -c1`) must not kill the run: writes to stdout
  // then fail with EPIPE, and every file of the run is still completed.
  std::signal(SIGPIPE, SIG_IGN);
  // A seed is a whole number 0 .. 2^64 - 1 as written: CLI11 alone would take "-1" (and any
  // number past 2^64 - 1) as 2^64 - 1.
  const CLI::Validator seed_text(
      [](std::string& text) -> std::string {
        const std::string why = "expected a whole number from 0 to 18446744073709551615";
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return why;
        errno = 0;
        std::strtoull(text.c_str(), nullptr, 10);
        return errno == ERANGE ? why : std::string();
      },
      "SEED");
  // A count is a whole number in [low, high] as written: CLI11 alone wraps "-1" to 2^64 - 1
  // (`dataset --frames -1` then wrote without end).
  const auto whole_number = [](std::uint64_t low, std::uint64_t high) {
    return CLI::Validator(
        [low, high](std::string& text) -> std::string {
          const std::string why =
              "expected a whole number from " + std::to_string(low) + " to " + std::to_string(high);
          if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return why;
          errno = 0;
          const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
          return errno == ERANGE || value < low || value > high ? why : std::string();
        },
        "N");
  };
  // A finite number in [low, high]: CLI::Range lets NaN through (every comparison is false).
  const auto finite_range = [](double low, double high) {
    return CLI::Validator(
        [low, high](std::string& text) -> std::string {
          const std::string why = "expected a number from " + vtr::format_number(low) + " to " +
                                  vtr::format_number(high);
          char* end = nullptr;
          const double value = std::strtod(text.c_str(), &end);
          if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) ||
              value < low || value > high)
            return why;
          return std::string();
        },
        "X");
  };
  CLI::App app{"vtr - physics-based virtual test range for autonomous aerial refueling"};
  app.set_version_flag("--version", std::string("vtr ") + vtr::vtr_version());
  app.require_subcommand(1);

  vtr::RunCommand run;
  CLI::App* run_app = app.add_subcommand("run", "Run a scenario headless and record it");
  run_app->add_option(
      "scenario", run.scenario,
      "Scenario YAML file or shipped scenario name (default: the built-in default)");
  run_app->add_option("--out", run.out_dir, "Run directory (default: runs/NAME-UTCTIME)");
  run_app->add_option("--seed", run.seed, "Root random seed (overrides the scenario's seed)")
      ->check(seed_text);
  run_app->add_option("--set", run.set,
                      "Override a value: --set sensors.lidar.fov_deg=9 (repeatable)");
  run_app->add_flag("--overwrite", run.overwrite, "Replace a finished run in --out");

  std::string validate_file;
  std::vector<std::string> validate_set;
  CLI::App* validate_app = app.add_subcommand("validate", "Parse and validate a scenario only");
  validate_app->add_option("scenario", validate_file, "Scenario YAML file or shipped name")
      ->required();
  validate_app->add_option("--set", validate_set,
                           "Override a value before validating (repeatable)");

  CLI::App* scenarios_app = app.add_subcommand("scenarios", "List the shipped scenarios");

  vtr::DescribeCommand describe;
  CLI::App* describe_app = app.add_subcommand(
      "describe", "Every key of a model, sensor or pipeline type: unit, default, bounds, doc");
  describe_app->add_option("type", describe.type,
                           "Model, sensor or pipeline type (default: list every type)");
  describe_app->add_flag("--markdown", describe.markdown,
                         "Print the whole reference as Markdown (docs/reference.md)");

  vtr::PixelsOnTargetCommand pixels;
  CLI::App* pixels_app = app.add_subcommand(
      "pixels-on-target", "Seed 000 Fig. 2: pixels on a 27 in target vs range (CSV + PNG + SVG)");
  pixels_app->add_option("--out", pixels.out_dir, "Output directory")->capture_default_str();
  pixels_app->add_option("--fov", pixels.fovs_deg, "Lens field of view, degrees (repeatable)")
      ->capture_default_str()
      ->check(finite_range(0.5, 170.0));

  vtr::SweepCommand sweep;
  CLI::App* sweep_app =
      app.add_subcommand("sweep", "Run every point of a parameter sweep (resumes by default)");
  sweep_app->add_option("sweep_file", sweep.sweep_file, "Sweep YAML file")->required();
  sweep_app->add_option("--out", sweep.out_dir, "Sweep directory (default: sweeps/NAME)");
  CLI::Option* jobs_option =
      sweep_app->add_option("--jobs,-j", sweep.jobs, "Runs in parallel (processes)")
          ->capture_default_str()
          ->check(whole_number(1, 256));
  CLI::Option* shard_option =
      sweep_app->add_option("--shard", sweep.shard, "Run only shard I of N, e.g. --shard 2/8");
  CLI::Option* slurm_flag = sweep_app->add_flag(
      "--slurm", sweep.slurm,
      "Submit to SLURM: a job array (task I runs shard I/N) and a collect job after it; "
      "submitting again resumes (only the shards with runs to do)");
  slurm_flag->excludes(shard_option)->excludes(jobs_option);
  sweep_app
      ->add_option("--array", sweep.slurm_options.array_tasks,
                   "With --slurm: tasks of the job array (default one per run, at most 1000)")
      ->check(whole_number(1, vtr::kMaxSlurmArrayTasks))
      ->needs(slurm_flag);
  sweep_app
      ->add_option("--cpus-per-task", sweep.slurm_options.cpus_per_task,
                   "With --slurm: CPUs per task = runs a task runs at a time")
      ->capture_default_str()
      ->check(whole_number(1, vtr::kMaxSlurmCpusPerTask))
      ->needs(slurm_flag);
  sweep_app
      ->add_option("--max-running", sweep.slurm_options.max_running,
                   "With --slurm: most tasks running at once (--array=...%M; default no limit)")
      ->check(whole_number(1, vtr::kMaxSlurmArrayTasks))
      ->needs(slurm_flag);
  sweep_app
      ->add_option("--partition", sweep.slurm_options.partition,
                   "With --slurm: partition (default: the cluster's)")
      ->needs(slurm_flag);
  sweep_app
      ->add_option("--time", sweep.slurm_options.time_limit,
                   "With --slurm: time limit per task, HH:MM:SS or D-HH:MM:SS")
      ->needs(slurm_flag);
  sweep_app
      ->add_option("--sbatch-arg", sweep.slurm_options.sbatch_args,
                   "With --slurm: one more sbatch option for both jobs, e.g. --sbatch-arg "
                   "--account=proj (repeatable)")
      ->allow_extra_args(false)  // one word per --sbatch-arg: the sweep file stays the file
      ->needs(slurm_flag);
  sweep_app->add_flag("--dry-run", sweep.dry_run, "With --slurm: write the scripts, submit nothing")
      ->needs(slurm_flag);

  std::string collect_dir;
  std::vector<std::string> collect_from;
  CLI::App* collect_app = app.add_subcommand(
      "collect", "Merge shard directories into a sweep directory and rebuild results.csv");
  collect_app->add_option("sweep_dir", collect_dir, "Sweep directory")->required();
  collect_app->add_option("shard_dirs", collect_from,
                          "Other directories holding shards of the same sweep");

  vtr::ReportCommand report;
  CLI::App* report_app = app.add_subcommand(
      "report", "Write an offline HTML report with figures for a run or a sweep directory");
  report_app->add_option("dir", report.dir, "Run or sweep directory")->required();
  report_app->add_option("--axes", report.axes, "Sweep heat-map axes X,Y (default: first two)");
  report_app->add_option("--success", report.success,
                         "COLUMN=VALUE marking a successful run (default: outcome=captured)");
  report_app->add_option("--metric", report.metric,
                         "Error metric against each parameter (default: center_error_px_mean)");

  vtr::DatasetCommand dataset;
  CLI::App* dataset_app = app.add_subcommand("dataset",
                                             "Write labelled synthetic sensor frames (native: npy, "
                                             "PCD or PNG, labels; or BOP; card, splits)");
  dataset_app->add_option("scenario", dataset.scenario, "Scenario YAML file or shipped name")
      ->required();
  dataset_app->add_option("--out", dataset.out_dir, "Dataset directory (new or empty)")->required();
  dataset_app->add_option("--frames", dataset.frames, "Samples to write")
      ->capture_default_str()
      ->check(whole_number(1, vtr::kMaxDatasetFrames));
  dataset_app->add_option("--every", dataset.every, "Keep every K-th sensor frame")
      ->capture_default_str()
      ->check(whole_number(1, vtr::kMaxDatasetFrames));
  dataset_app->add_option("--seed", dataset.seed, "Root seed (episode e runs with seed + e)")
      ->check(seed_text);
  dataset_app->add_option("--set", dataset.set, "Override a value (repeatable)");
  dataset_app->add_option("--randomize", dataset.randomize_file,
                          "YAML file with `axes:` (sweep syntax) drawn anew for every episode");
  dataset_app
      ->add_option("--frames-per-episode", dataset.per_episode,
                   "Samples per episode (default: 1 with --randomize, else the whole run)")
      ->check(whole_number(1, vtr::kMaxDatasetFrames));
  dataset_app->add_option("--sensor", dataset.sensor,
                          "Flash-LiDAR or camera sensor (default: the first)");
  dataset_app->add_option("--format", dataset.format, "Writer format")->capture_default_str();
  dataset_app->add_option("--split", dataset.split, "Train,val,test fractions")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str()
      ->check(finite_range(0.0, 1.0));

  vtr::CalibrationImagesCommand calibration;
  CLI::App* calibration_app = app.add_subcommand(
      "calibration-images",
      "Render a checkerboard at seeded poses: image pairs, true corner pixels, calibration");
  calibration_app
      ->add_option("scenario", calibration.scenario,
                   "Scenario YAML file or shipped name (a camera and one checkerboard entity)")
      ->required();
  calibration_app->add_option("--sensor", calibration.sensor, "Camera to render with")->required();
  calibration_app->add_option("--out", calibration.out_dir, "Output directory (new or empty)")
      ->required();
  calibration_app->add_option("--views", calibration.views, "Board poses to render")
      ->capture_default_str()
      ->check(whole_number(1, vtr::kMaxCalibrationViews));
  calibration_app->add_option("--seed", calibration.seed, "Root seed (poses and image noise)")
      ->check(seed_text);
  calibration_app->add_option("--set", calibration.set, "Override a value (repeatable)");

  // `vtr frobnicate`: name the unknown command (CLI11 says only "A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      commands.push_back(sub->get_name());
    if (std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
      std::cerr << "vtr: error: unknown command '" << argv[1] << "'"
                << vtr::did_you_mean(argv[1], commands) << "; see `vtr --help`" << std::endl;
      return 2;
    }
  }
  // `--sbatch-arg --account=proj`: the value is itself an option, which CLI11 would read as one
  // of vtr's; glue each --sbatch-arg to the word after it (as --sbatch-arg=--account=proj).
  std::vector<std::string> words(argv, argv + argc);
  for (std::size_t i = 1; i + 1 < words.size(); ++i)
    if (words[i] == "--sbatch-arg") {
      words[i] += "=" + words[i + 1];
      words.erase(words.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
  std::vector<char*> word_pointers;
  for (std::string& word : words) word_pointers.push_back(word.data());
  try {
    app.parse(static_cast<int>(word_pointers.size()), word_pointers.data());
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run_app) return vtr::run_command(run, vtr::stop_request());
    if (*validate_app) return vtr::validate_command(validate_file, validate_set);
    if (*scenarios_app) return vtr::scenarios_command();
    if (*describe_app) return vtr::describe_command(describe);
    if (*sweep_app) return vtr::sweep_command(sweep, vtr::stop_request());
    if (*dataset_app) {
      std::string line = "vtr";
      for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
      return vtr::dataset_command(dataset, line, vtr::stop_request());
    }
    if (*report_app) return vtr::report_command(report);
    if (*calibration_app) return vtr::calibration_images_command(calibration, vtr::stop_request());
    if (*collect_app) return vtr::collect_command(collect_dir, collect_from);
    if (*pixels_app) return vtr::pixels_on_target_command(pixels);
  } catch (const vtr::StopRequested& e) {
    std::cerr << "vtr: " << e.what() << std::endl;
    return 130;
  } catch (const vtr::InputError& e) {
    std::cerr << "vtr: error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vtr: failure: " << e.what() << std::endl;
    return 1;
  }
  return 2;
}
