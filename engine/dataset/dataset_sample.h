// One labelled sample of a synthetic dataset, independent of the file format it is written in.
// Sensor-specific samplers fill it; DatasetWriter implementations (native, later BOP, COCO) store
// it.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtr {

/// A row-major image channel of a sample (range, intensity, object id, ...).
struct DatasetChannel {
  std::string name;                ///< file suffix and key: "range", "intensity", "object_id"
  std::string unit;                ///< "m", "counts", "id"
  int rows = 0;                    ///< pixels
  int cols = 0;                    ///< pixels
  std::vector<float> f32;          ///< float32 data (NaN = no value), or empty
  std::vector<std::uint32_t> u32;  ///< uint32 data, or empty (exactly one of f32/u32 is filled)
};

/// Ground truth of one labelled object in a sample.
struct ObjectLabel {
  std::string name;                     ///< entity name ("drogue")
  std::string category;                 ///< model type ("mock_drogue")
  std::vector<std::uint32_t> ids;       ///< object_id values of its pixels (body index + 1)
  Eigen::Vector3d centre_S_m{0, 0, 0};  ///< reference point in the sensor optical frame, metres
  Eigen::Vector2d centre_px{0, 0};      ///< its projection, pixels (NaN if behind the sensor)
  Eigen::Isometry3d X_SO = Eigen::Isometry3d::Identity();  ///< object pose in the optical frame
  std::size_t pixel_count = 0;                  ///< pixels whose object_id is one of `ids`
  std::optional<std::array<int, 4>> bbox_xywh;  ///< tight box of those pixels (x, y, w, h), px
  double visible_fraction = 0.0;  ///< share of the object's outline in view and not hidden by
                                  ///< another object
  nlohmann::json extra = nlohmann::json::object();  ///< sampler-specific labels (ring radii)
};

/// One sample: a sensor frame, its pose and intrinsics, and the labels.
struct DatasetSample {
  std::uint64_t index = 0;             ///< sample number in the dataset, from 0
  std::uint64_t episode = 0;           ///< episode (run) that produced it
  std::uint64_t seed = 0;              ///< seed of that episode's run
  std::uint64_t frame = 0;             ///< sensor frame sequence number within the episode
  double stamp_s = 0.0;                ///< simulation time of the exposure, seconds
  std::string sensor;                  ///< sensor name
  std::string sensor_type;             ///< "flash_lidar"
  std::array<double, 9> K{};           ///< intrinsics, row-major 3x3, pixels
  std::array<double, 2> distortion{};  ///< radial k1, k2
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< optical frame in the world
  std::vector<DatasetChannel> channels;                    ///< images
  std::vector<Eigen::Vector3d> points_S_m;  ///< point cloud in the optical frame, metres
  std::vector<float> point_intensity;       ///< one value per point, counts
  std::vector<ObjectLabel> objects;         ///< labelled objects
  std::vector<std::pair<std::string, std::string>> randomised;  ///< domain-randomised params
  nlohmann::json object_names = nlohmann::json::object();       ///< object id -> body name, in view
};

}  // namespace vtr
