// One labelled sample of a synthetic dataset, independent of the file format it is written in.
// Sensor-specific samplers fill it (pipelines/lidar_dataset_sample.h, camera_dataset_sample.h);
// DatasetWriter implementations (native, bop) store it.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/mesh.h"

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

/// An 8-bit or 16-bit image of a sample (a camera's left view), row-major, row 0 at the top,
/// channels interleaved (RGB order). Exactly one of u8 / u16 holds the data, as bit_depth says.
struct DatasetImage {
  std::string name;                ///< file suffix and key: "left"
  std::string unit;                ///< "sRGB" (8-bit EO) or "counts" (16-bit IR)
  int rows = 0;                    ///< pixels
  int cols = 0;                    ///< pixels
  int channels = 1;                ///< 1 (grey / IR) or 3 (RGB)
  int bit_depth = 8;               ///< 8 (u8) or 16 (u16)
  std::vector<std::uint8_t> u8;    ///< 8-bit samples, rows * cols * channels
  std::vector<std::uint16_t> u16;  ///< 16-bit samples, rows * cols * channels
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

  // Camera samples only (empty for the flash LiDAR): the object's model and its silhouette,
  // i.e. where the model projects with the pinhole K whatever hides it (BOP's `mask`).
  /// The object's visual mesh in its frame O (X_SO's frame), metres; null when not known.
  std::shared_ptr<const TriangleMesh> model_O;
  /// Silhouette pixels in a canvas three times the image (the image in its middle, as
  /// bop_toolkit's calc_gt_info counts truncated objects), px; unset when not computed.
  std::optional<std::size_t> silhouette_pixel_count;
  /// Tight box of those canvas pixels in image coordinates (x, y, w, h; may reach outside the
  /// image), px; unset when there are none or they were not computed.
  std::optional<std::array<int, 4>> silhouette_bbox_xywh;
  /// Row-major rows * cols of the image: 1 where the silhouette covers the pixel, else 0; empty
  /// when not computed.
  std::vector<std::uint8_t> silhouette;
};

/// One sample: a sensor frame, its pose and intrinsics, and the labels.
struct DatasetSample {
  /// The channel of this name, or nullptr.
  const DatasetChannel* channel(const std::string& name) const {
    for (const DatasetChannel& c : channels)
      if (c.name == name) return &c;
    return nullptr;
  }

  std::uint64_t index = 0;             ///< sample number in the dataset, from 0
  std::uint64_t episode = 0;           ///< episode (run) that produced it
  std::uint64_t seed = 0;              ///< seed of that episode's run
  std::uint64_t frame = 0;             ///< sensor frame sequence number within the episode
  double stamp_s = 0.0;                ///< simulation time of the exposure, seconds
  std::string sensor;                  ///< sensor name
  std::string sensor_type;             ///< "flash_lidar" or "camera"
  std::array<double, 9> K{};           ///< intrinsics, row-major 3x3, pixels (camera: OpenCV's
                                       ///< convention, pixel centres at integer coordinates)
  std::array<double, 2> distortion{};  ///< radial k1, k2 (flash LiDAR)
  /// Camera: OpenCV k1, k2, p1, p2, k3 (then `distortion` is unused); unset for the LiDAR.
  std::optional<std::array<double, 5>> distortion_opencv;
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  ///< optical frame in the world
  std::vector<DatasetChannel> channels;                    ///< per-pixel arrays
  std::vector<DatasetImage> images;  ///< 8/16-bit images (camera: "left"); empty for the LiDAR
  bool has_point_cloud = true;       ///< false: no point cloud at all (camera), no .pcd written
  std::vector<Eigen::Vector3d> points_S_m;  ///< point cloud in the optical frame, metres
  std::vector<float> point_intensity;       ///< one value per point, counts
  std::vector<ObjectLabel> objects;         ///< labelled objects
  std::vector<std::pair<std::string, std::string>> randomised;  ///< domain-randomised params
  nlohmann::json object_names = nlohmann::json::object();       ///< object id -> body name, in view
  nlohmann::json extra = nlohmann::json::object();  ///< sampler-specific sample fields (camera:
                                                    ///< band, image size, K convention)
};

}  // namespace vtr
