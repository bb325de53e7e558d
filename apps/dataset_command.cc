#include "apps/dataset_command.h"

#include "engine/sensor_outputs.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "apps/scenario_source.h"
#include "engine/atomic_file.h"
#include "engine/dataset/dataset_card.h"
#include "engine/dataset/image_augmentation.h"
#include "engine/input_error.h"
#include "engine/runner.h"
#include "engine/stop_request.h"
#include "engine/sweep/progress_meter.h"
#include "engine/yaml_json.h"
#include "pipelines/dataset_capture.h"

namespace vtr {
namespace {

// The randomisation file: `axes` (scenario keys, per episode) and, optionally, `augment`
// (image-space augmentation, per sample) into *augment.
std::vector<RandomAxis> load_randomization(const std::string& path, AugmentationSpec* augment) {
  if (path.empty()) return {};
  auto document = std::make_shared<ConfigDocument>();
  document->file = path;
  const ConfigNode root(parse_yaml_text(read_input_file(path, "randomisation"), path), "",
                        document);
  root.expect_map();
  const ConfigNode augment_node = root.child_or_null("augment");
  if (!augment_node.is_null()) *augment = parse_augmentation(augment_node);
  std::vector<RandomAxis> axes;
  if (augment->empty() || root.has("axes")) {
    axes = parse_random_axes(root.child("axes"));
    root.check(!axes.empty(), "axes", "needs at least one axis");
  }
  root.reject_unknown_keys();
  return axes;
}

std::string episode_dir(const std::string& root, std::uint64_t episode) {
  char name[32];
  std::snprintf(name, sizeof name, "episodes/%04llu", static_cast<unsigned long long>(episode));
  return root + "/" + name;
}

// The overrides of one episode: no recording of its own (the samples hold the frames; a --set
// may still ask), the user's --set, the episode's seed and its draws (returned in *drawn).
ScenarioOverrides episode_overrides(const DatasetCommand& c, const std::string& sensor,
                                    const std::vector<RandomAxis>& axes, std::uint64_t base_seed,
                                    std::uint64_t episode,
                                    std::vector<std::pair<std::string, std::string>>* drawn) {
  ScenarioOverrides overrides;
  overrides.set = {"sensors." + sensor + ".record=false", "record.overlay=false"};
  overrides.set.insert(overrides.set.end(), c.set.begin(), c.set.end());
  overrides.seed = base_seed + episode;
  drawn->clear();
  for (const RandomAxis& axis : axes) {
    drawn->emplace_back(axis.path, sample_axis(axis, base_seed, episode, "dataset/random"));
    overrides.set.push_back(axis.path + "=" + drawn->back().second);
  }
  return overrides;
}

// Draws every planned episode's values and loads its scenario before anything is written, as
// `vtr sweep` does: a bad axis path or a draw outside a key's bounds is reported at the axis's
// line of the randomisation file.
void validate_episode_draws(const DatasetCommand& c, const std::string& sensor,
                            const std::vector<RandomAxis>& axes, std::uint64_t base_seed,
                            std::uint64_t episodes, const Extensions& extensions) {
  std::vector<std::pair<std::string, std::string>> drawn;
  for (std::uint64_t episode = 0; episode < episodes; ++episode) {
    throw_if_stop_requested("validating the episodes' draws");
    const ScenarioOverrides overrides =
        episode_overrides(c, sensor, axes, base_seed, episode, &drawn);
    try {
      load_named_scenario(c.scenario, overrides, extensions);
    } catch (const InputError& e) {
      for (const RandomAxis& axis : axes) {
        if (e.location().origin.find(axis.path + "=") == std::string::npos) continue;
        std::string values;
        for (const auto& [path, value] : drawn) values += " " + path + "=" + value;
        throw InputError(axis.location, "axes." + axis.path,
                         "episode " + std::to_string(episode) + " draws" + values +
                             ", which is not a valid scenario: " + e.what());
      }
      throw;
    }
  }
}

}  // namespace

int dataset_command(const DatasetCommand& c, const std::string& command_line,
                    const std::atomic<bool>& stop) {
  namespace fs = std::filesystem;
  if (c.frames == 0) throw_option_error("--frames", "must be at least 1");
  if (c.every == 0) throw_option_error("--every", "must be at least 1");
  if (c.split.size() != 3 || std::abs(c.split[0] + c.split[1] + c.split[2] - 1.0) > 1e-9 ||
      c.split[0] < 0 || c.split[1] < 0 || c.split[2] < 0)
    throw_option_error("--split", "expected three fractions train,val,test that sum to 1");
  std::error_code ec;
  if (fs::exists(c.out_dir, ec) && !fs::is_directory(c.out_dir, ec))
    throw_option_error("--out",
                       c.out_dir + " is not a directory; give a new directory for the dataset");
  if (fs::exists(c.out_dir, ec) && !fs::is_empty(c.out_dir, ec))
    throw_option_error("--out", c.out_dir + " is not empty; give a new directory for the dataset");
  AugmentationSpec augment;
  const std::vector<RandomAxis> axes = load_randomization(c.randomize_file, &augment);
  const Extensions extensions = builtin_extensions();
  ScenarioOverrides base_overrides;
  base_overrides.set = c.set;
  base_overrides.seed = c.seed;
  const Scenario base = load_named_scenario(c.scenario, base_overrides, extensions);
  std::string sensor = c.sensor;
  // A dataset needs flash-LiDAR or camera frames and their truth.
  const auto publishes = [](const SensorSpec& s, const char* kind) {
    return std::find(s.outputs.begin(), s.outputs.end(), kind) != s.outputs.end();
  };
  const auto capturable = [&publishes](const SensorSpec& s) {
    return (publishes(s, OutputKind<FlashLidarFrame>::name) &&
            publishes(s, OutputKind<FlashLidarTruth>::name)) ||
           (publishes(s, OutputKind<StereoCameraFrame>::name) &&
            publishes(s, OutputKind<CameraTruth>::name));
  };
  const SensorSpec* sensor_spec = nullptr;
  for (const SensorSpec& s : base.sensors)
    if (capturable(s) && (sensor.empty() || s.name == sensor)) {
      sensor_spec = &s;
      break;
    }
  if (sensor_spec == nullptr)
    throw_option_error("--sensor",
                       sensor.empty()
                           ? "the scenario has no flash_lidar sensor and no camera or rgbd sensor"
                           : "the scenario has no flash_lidar sensor named '" + sensor +
                                 "' and no camera or rgbd sensor of that name");
  sensor = sensor_spec->name;
  const std::unique_ptr<DatasetWriter> writer = [&]() -> std::unique_ptr<DatasetWriter> {
    try {
      std::unique_ptr<DatasetWriter> format_writer = make_dataset_writer(c.format);
      if (augment.empty()) return format_writer;
      return std::make_unique<AugmentingDatasetWriter>(std::move(format_writer), augment);
    } catch (const std::invalid_argument& e) {
      std::string known;
      for (const std::string& f : dataset_formats()) known += (known.empty() ? "" : ", ") + f;
      throw_option_error("--format", std::string(e.what()) + "; known: " + known);
    }
  }();
  nlohmann::json sensor_json = {{"sensor", sensor},
                                {"type", sensor_spec->type},
                                {"params", yaml_to_json(sensor_spec->params.yaml())}};
  mark_randomised_params(sensor_json["params"], "sensors." + sensor + ".", axes);
  if (!augment.empty() && sensor_spec->type != "camera" && sensor_spec->type != "rgbd")
    throw InputError(augment.location, "augment",
                     "image augmentation needs a camera or rgbd sensor; sensor '" + sensor +
                         "' is a " + sensor_spec->type);
  const std::string unsupported = writer->unsupported_sensor(sensor_json);
  if (!unsupported.empty()) throw_option_error("--format", unsupported);
  const std::uint64_t per_episode = c.per_episode ? *c.per_episode : (axes.empty() ? 0 : 1);
  if (!axes.empty()) {
    const std::uint64_t episodes = (c.frames + per_episode - 1) / per_episode;
    validate_episode_draws(c, sensor, axes, base.seed, episodes, extensions);
  }

  fs::create_directories(c.out_dir);
  DatasetInfo info;
  info.dir = c.out_dir;
  info.scenario = base.name;
  info.scenario_file = c.scenario.empty() ? "(default scenario)" : c.scenario;
  info.seed = base.seed;
  info.sensor = sensor_json;
  for (const RandomAxis& axis : axes) info.randomised_axes.push_back(axis.path);
  writer->begin(info);

  ProgressMeter meter(std::cerr, "frames", c.frames, isatty(STDERR_FILENO) != 0);
  std::uint64_t written = 0, episode = 0;
  std::vector<std::uint64_t> episode_of_sample;
  bool interrupted = false, failed = false;
  nlohmann::json objects = nlohmann::json::object();
  while (written < c.frames) {
    std::vector<std::pair<std::string, std::string>> drawn;
    const ScenarioOverrides overrides =
        episode_overrides(c, sensor, axes, base.seed, episode, &drawn);
    // A stop while this episode loads ends the dataset as one between physics steps does: what
    // earlier episodes wrote is completed (the writer's files, splits, the card), exit 130.
    std::optional<Scenario> loaded;
    try {
      loaded.emplace(load_named_scenario(c.scenario, overrides, extensions));
    } catch (const StopRequested&) {
      interrupted = true;
      break;
    }
    const Scenario& scenario = *loaded;
    DatasetCaptureConfig capture;
    capture.sensor = sensor;
    capture.every = c.every;
    capture.max_samples =
        per_episode == 0 ? c.frames - written : std::min(per_episode, c.frames - written);
    capture.first_index = written;
    capture.episode = episode;
    capture.seed = scenario.seed;
    capture.randomised = drawn;
    capture.writer = writer.get();
    std::uint64_t captured = 0;
    capture.on_sample = [&](const DatasetSample&) {
      ++captured;
      meter.update(written + captured);
    };
    RunOptions options;
    options.run_dir = episode_dir(c.out_dir, episode);
    options.stop = &stop;
    options.extra_pipelines = [&](World& world, const PipelineRuntime& runtime) {
      if (episode == 0) {
        for (std::size_t b = 0; b < world.body_count(); ++b) {
          const std::string& body = world.body_name(b);
          const std::string entity = body.substr(0, body.find('/'));
          std::string category;
          for (const EntitySpec& e : scenario.entities)
            if (e.name == entity) category = e.model.empty() ? "shape" : e.model;
          objects[std::to_string(b + 1)] = {
              {"body", body}, {"entity", entity}, {"category", category}};
        }
      }
      std::vector<std::unique_ptr<SimPipeline>> extra;
      extra.push_back(make_dataset_capture(capture, runtime, world));
      return extra;
    };
    const RunSummary summary = run_scenario(scenario, extensions, options);
    for (std::uint64_t i = 0; i < captured; ++i) episode_of_sample.push_back(episode);
    written += captured;
    ++episode;
    if (summary.outcome == "interrupted") {
      interrupted = true;
      break;
    }
    if (summary.outcome == "error" || captured == 0) {
      std::cerr << "vtr dataset: episode " << episode - 1 << " "
                << (captured == 0 ? "produced no frames" : "failed") << ": " << summary.message
                << "\n";
      failed = true;
      break;
    }
  }
  meter.finish();
  info.objects = objects;

  // Splits: by episode when there are enough of them, else by sample; contiguous blocks.
  const bool by_episode = episode >= 10;
  const std::vector<std::string> unit_split =
      contiguous_splits(by_episode ? episode : written, c.split);
  std::vector<std::string> split_of_sample;
  std::string splits = "sample,split\n";
  for (std::uint64_t i = 0; i < written; ++i) {
    split_of_sample.push_back(unit_split[by_episode ? episode_of_sample[i] : i]);
    splits += std::to_string(i) + "," + split_of_sample.back() + "\n";
  }
  writer->assign_splits(split_of_sample);
  writer->finish();
  write_file_atomic(c.out_dir + "/splits.csv", splits);
  write_file_atomic(c.out_dir + "/objects.json", objects.dump(1) + "\n");

  DatasetRecipe recipe;
  recipe.info = info;
  recipe.command = command_line;
  recipe.samples = written;
  recipe.episodes = episode;
  recipe.every = c.every;
  recipe.samples_per_episode = per_episode;
  recipe.randomised = axes;
  recipe.split_fractions = c.split;
  recipe.split_unit = by_episode ? "episode" : "sample";
  recipe.interrupted = interrupted;
  write_file_atomic(c.out_dir + "/README.md",
                    dataset_card_markdown(recipe, writer->card_section()));
  std::cerr << "vtr dataset: " << written << " samples from " << episode << " episode(s) in "
            << c.out_dir << "\n";
  std::cout << c.out_dir << std::endl;
  if (interrupted) return 130;
  return failed ? 1 : 0;
}

}  // namespace vtr
