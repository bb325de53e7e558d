// The pipeline `vtr dataset` adds to each episode: it labels every K-th frame of a flash LiDAR
// or a camera and hands the sample to a DatasetWriter, and ends the episode when it has its
// frames.
#pragma once

#include <functional>
#include <memory>

#include "engine/dataset/dataset_writer.h"
#include "engine/sim_pipeline.h"

namespace vtr {

/// What one episode captures.
struct DatasetCaptureConfig {
  std::string sensor;             ///< flash-LiDAR or camera sensor name
  std::uint64_t every = 1;        ///< capture frames whose sequence % every == 0
  std::uint64_t max_samples = 1;  ///< samples of this episode (then the episode ends)
  std::uint64_t first_index = 0;  ///< dataset index of the episode's first sample
  std::uint64_t episode = 0;      ///< episode number
  std::uint64_t seed = 0;         ///< the episode's run seed
  std::vector<std::pair<std::string, std::string>> randomised;  ///< values drawn for it
  DatasetWriter* writer = nullptr;                              ///< where samples go (not owned)
  std::function<void(const DatasetSample&)> on_sample;          ///< optional, after each write
};

/// Makes the capture pipeline of a run whose entities are spawned in `world` (a camera's
/// labelled entities and their models are taken from it: pipelines/camera_dataset_sample.h).
/// Throws InputError (key --sensor) when the run has no flash LiDAR or camera of that name.
std::unique_ptr<SimPipeline> make_dataset_capture(const DatasetCaptureConfig& config,
                                                  const PipelineRuntime& runtime,
                                                  const World& world);

}  // namespace vtr
