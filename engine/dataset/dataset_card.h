// The dataset card (README.md) and the train/val/test split of a generated dataset.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/dataset/dataset_writer.h"
#include "engine/sweep/parameter_axes.h"

namespace vtr {

/// How a dataset was made, for its card.
struct DatasetRecipe {
  DatasetInfo info;                       ///< scenario, seed, sensor parameters, objects
  std::string command;                    ///< the command line that made it
  std::uint64_t samples = 0;              ///< samples written
  std::uint64_t episodes = 0;             ///< episodes run
  std::uint64_t every = 1;                ///< every K-th sensor frame was kept
  std::uint64_t samples_per_episode = 0;  ///< 0 = until the episode's run ended
  std::vector<RandomAxis> randomised;     ///< per-episode domain randomisation
  std::vector<double> split_fractions;    ///< train, val, test
  std::string split_unit;                 ///< "episode" or "sample"
  bool interrupted = false;               ///< stopped before all samples were made
};

/// Markdown text of the card: scenario, seed, sensor parameters, units, frames, file layout
/// (`writer_section` from the writer), randomisation and splits.
std::string dataset_card_markdown(const DatasetRecipe& recipe, const std::string& writer_section);

/// "uniform [0.8, 1.3)", "normal, mean 0, sigma 0.1", "choice of `0` `0.1`": one axis's
/// distribution as the card writes it.
std::string distribution_text(const AxisDistribution& distribution);

/// Replaces, in `params` (a sensor's resolved parameters as JSON), the base value of every key
/// that an axis randomises (axis path = `prefix` + key path, e.g. "sensors.lidar." +
/// "noise.range_sigma_m") by "randomised per episode: " + its distribution, so that the card
/// does not list a value that no episode used. Path parts select object keys, list indices or
/// list items by `name`; paths that do not lead to a value are left alone.
void mark_randomised_params(nlohmann::json& params, const std::string& prefix,
                            const std::vector<RandomAxis>& axes);

/// Split of `count` units into contiguous train / val / test blocks by `fractions` (summing to
/// 1): unit i gets "train", "val" or "test".
std::vector<std::string> contiguous_splits(std::uint64_t count,
                                           const std::vector<double>& fractions);

}  // namespace vtr
