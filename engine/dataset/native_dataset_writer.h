// The native dataset format: NumPy arrays, PCD point clouds and one JSON label file per sample,
// indexed by samples.csv (documented in the dataset card and README, "Datasets").
#pragma once

#include <memory>

#include "engine/atomic_file.h"
#include "engine/dataset/dataset_writer.h"

namespace vtr {

/// Writes samples/NNNNNN_<image>.png (cameras), samples/NNNNNN_<channel>.npy,
/// samples/NNNNNN.pcd (LiDAR), samples/NNNNNN_labels.json and samples.csv under the dataset
/// directory.
class NativeDatasetWriter final : public DatasetWriter {
 public:
  std::string format() const override { return "native"; }
  void begin(const DatasetInfo& info) override;
  void write(const DatasetSample& sample) override;
  void finish() override;
  std::string card_section() const override;

  /// The labels file of a sample as JSON (what NNNNNN_labels.json holds).
  static nlohmann::json labels_json(const DatasetSample& sample);

 private:
  static std::string camera_card_section();

  std::string dir_;
  bool camera_ = false;
  bool header_written_ = false;
  bool with_pcd_ = true;
  std::vector<std::string> randomised_axes_;
  std::vector<std::string> image_names_;
  std::vector<std::string> channel_names_;
  std::unique_ptr<StreamedFile> index_;
};

}  // namespace vtr
