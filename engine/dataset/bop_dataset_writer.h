// The BOP format (bop_toolkit's layout for 6D object pose datasets) for camera samples:
// DIR/<split>/<scene_id>/ with rgb/ or gray/, depth/, mask/, mask_visib/, scene_camera.json,
// scene_gt.json and scene_gt_info.json, DIR/models/ with one PLY per object and
// models_info.json, and DIR/camera.json. Millimetres throughout, as BOP has them.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/dataset/dataset_writer.h"
#include "engine/mesh.h"

namespace vtr {

/// Depth PNG unit of the `bop` format, millimetres per count (BOP's `depth_scale`): 1 mm, so a
/// uint16 reaches 65.535 m (the AAR cameras see 3..50 m; BlenderProc's default too). Depth
/// beyond that is written as 0 (no value).
inline constexpr double kBopDepthScaleMm = 1.0;

/// Exact model diameters (every vertex pair) up to this many distinct vertices; larger models
/// get the largest distance found by repeated farthest-point sweeps (a lower bound).
inline constexpr std::size_t kBopExactDiameterVertices = 20000;

/// Writes camera samples in the BOP layout. Scenes are episodes (scene_id = episode), image ids
/// are dataset sample indices (im_id = sample), so `splits.csv` and `samples.csv` name them.
/// obj_id k (from 1) is the k-th distinct labelled object in order of first appearance (an
/// entity whose model changes between episodes gets a new obj_id); card_section() lists them.
/// Images wait under DIR/staging/ until finish() moves them into the split their sample was
/// assigned (assign_splits; default "train") and writes the scene files, so a dataset whose run
/// died holds complete images there but no half-written JSON.
class BopDatasetWriter final : public DatasetWriter {
 public:
  /// `depth_scale_mm`: millimetres per depth count (> 0).
  explicit BopDatasetWriter(double depth_scale_mm = kBopDepthScaleMm);
  std::string format() const override { return "bop"; }
  /// Refuses sensors other than `type: camera` and cameras with lens distortion, also when an
  /// episode may draw it (a distortion value that is not a number; BOP images are pinhole).
  std::string unsupported_sensor(const nlohmann::json& sensor) const override;
  void begin(const DatasetInfo& info) override;
  /// Throws std::invalid_argument for a sample without a "left" image and "depth" and
  /// "object_id" channels of its size.
  void write(const DatasetSample& sample) override;
  void assign_splits(const std::vector<std::string>& split_of_sample) override;
  void finish() override;
  std::string card_section() const override;

  /// The uint16 depth image of a z-depth channel (metres, NaN / <= 0 = nothing): round(z /
  /// depth_scale), 0 where nothing or out of range.
  static std::vector<std::uint16_t> depth_counts(const std::vector<float>& z_m,
                                                 double depth_scale_mm);
  /// ASCII PLY bytes of `mesh` (metres) in millimetres: vertex x y z nx ny nz (angle-weighted
  /// vertex normals) and triangle faces (vertex_indices), as bop_toolkit's inout.load_ply reads.
  static std::string model_ply(const TriangleMesh& mesh, const std::string& comment);
  /// models_info.json entry of `mesh` (metres): diameter, min_x/y/z, size_x/y/z in millimetres.
  static nlohmann::ordered_json model_info(const TriangleMesh& mesh);

 private:
  struct Object {
    int obj_id = 0;
    std::string name, category;
    std::shared_ptr<const TriangleMesh> model;
  };
  struct Image {
    std::uint64_t scene = 0, im_id = 0;
    std::vector<std::string> files;  // relative to the scene directory
    nlohmann::ordered_json camera, gt, gt_info;
  };
  int obj_id_of(const ObjectLabel& label);
  std::string staged(const Image& image, const std::string& file) const;

  double depth_scale_mm_;
  std::string dir_;
  std::vector<Object> objects_;
  std::vector<Image> images_;
  std::vector<std::string> splits_;
  nlohmann::ordered_json camera_json_;
  bool finished_ = false;
};

}  // namespace vtr
