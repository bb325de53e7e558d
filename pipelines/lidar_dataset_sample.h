// A labelled dataset sample from a flash-LiDAR frame: the images, the point cloud and, for every
// drogue in the world, its centre, ring radii, visible fraction, box and pixel mask.
#pragma once

#include "engine/dataset/dataset_sample.h"
#include "engine/scenario.h"
#include "engine/world.h"
#include "interfaces/frames.h"
#include "interfaces/lidar_truth.h"

namespace vtr {

/// Builds the sample of `frame` (taken of `world` as it is now). Every entity of the scenario
/// that publishes a DrogueTarget port is labelled. Does not set index/episode/seed/randomised.
/// `truth` is the frame's ground truth (ideal range, object ids).
DatasetSample lidar_dataset_sample(const FlashLidarFrame& frame, const FlashLidarTruth& truth,
                                   const std::string& sensor, const World& world,
                                   const Scenario& scenario);

/// Points sampled along each ring's band (this many per ring) for the visible fraction.
constexpr int kVisibilitySamplesPerRing = 180;

}  // namespace vtr
