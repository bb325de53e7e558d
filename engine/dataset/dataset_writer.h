// Dataset writers: one per file format, registered under their format name: `native` (any
// sensor), and for cameras (and the RGB-D colour imager) `bop` (the BOP 6D-pose layout), `coco`
// (instances JSON, RLE masks) and `yolo` (Ultralytics labels).
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/dataset/dataset_sample.h"

namespace vtr {

/// What a writer is told about the whole dataset before the first sample.
struct DatasetInfo {
  std::string dir;            ///< dataset root directory (exists)
  std::string scenario;       ///< scenario name
  std::string scenario_file;  ///< scenario file as given
  std::uint64_t seed = 0;     ///< root seed (episode e runs with seed + e)
  nlohmann::json sensor;      ///< resolved sensor parameters
  nlohmann::json objects;     ///< object id -> {body, entity, category} of the first episode
  std::vector<std::string> randomised_axes;  ///< paths randomised per episode (may be empty)
};

/// Stores samples in one file format under DatasetInfo::dir.
class DatasetWriter {
 public:
  virtual ~DatasetWriter() = default;
  /// Format name ("native").
  virtual std::string format() const = 0;
  /// Why this format cannot store the frames of `sensor` (DatasetInfo::sensor: {sensor, type,
  /// params}), or "" when it can. Asked before anything is written.
  virtual std::string unsupported_sensor(const nlohmann::json& sensor) const {
    (void)sensor;
    return {};
  }
  /// Called once before the first sample.
  virtual void begin(const DatasetInfo& info) = 0;
  /// Stores one sample; files appear complete or not at all.
  virtual void write(const DatasetSample& sample) = 0;
  /// The split ("train", "val", "test") of every written sample, by sample index; called once
  /// before finish() by writers' users that split the dataset (splits.csv). Default: ignored.
  virtual void assign_splits(const std::vector<std::string>& split_of_sample) {
    (void)split_of_sample;
  }
  /// Completes index files. Called once, also after an interruption.
  virtual void finish() = 0;
  /// Markdown lines for the dataset card describing this format's files and units.
  virtual std::string card_section() const = 0;
};

/// Makes the writer of a format; throws std::invalid_argument for an unknown format name.
std::unique_ptr<DatasetWriter> make_dataset_writer(const std::string& format);
/// The format names make_dataset_writer() knows.
std::vector<std::string> dataset_formats();

}  // namespace vtr
