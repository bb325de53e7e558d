// Typed sensor outputs: each sensor publishes the latest value of each output kind it produces
// (a flash-LiDAR frame and its truth today; camera images, depth and IR next). Pipelines, the
// dataset capture and the recorder read them through SensorOutputs::latest<T>() with no cast to
// a concrete sensor and no type-name checks. Every output type names its kind once, in
// OutputKind<T>; scenarios and validation use those names (SensorSpec::outputs).
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <typeindex>
#include <vector>

#include "interfaces/camera_frame.h"
#include "interfaces/camera_truth.h"
#include "interfaces/frames.h"
#include "interfaces/lidar_truth.h"
#include "interfaces/rgbd_frame.h"

namespace vtr {

/// The kind name of output type T (specialised once per type).
template <class T>
struct OutputKind;

/// A flash-LiDAR frame as the flight code gets it.
template <>
struct OutputKind<FlashLidarFrame> {
  static constexpr const char* name = "lidar_frame";
};

/// The ground truth of that frame (simulator only).
template <>
struct OutputKind<FlashLidarTruth> {
  static constexpr const char* name = "lidar_truth";
};

/// A mono or stereo camera frame as the flight code gets it.
template <>
struct OutputKind<StereoCameraFrame> {
  static constexpr const char* name = "camera_frame";
};

/// The ground truth of that frame (simulator only).
template <>
struct OutputKind<CameraTruth> {
  static constexpr const char* name = "camera_truth";
};

/// An RGB-D frame (colour, 16-bit depth, calibration) as the flight code gets it.
template <>
struct OutputKind<RgbdFrame> {
  static constexpr const char* name = "rgbd_frame";
};

/// The outputs of one sensor: kind -> the sensor's buffer holding the latest value. The buffers
/// belong to the sensor and stay valid for the sensor's lifetime; their contents change at
/// every capture.
class SensorOutputs {
 public:
  /// Publishes `latest` (owned by the sensor) as the output of kind OutputKind<T>.
  template <class T>
  void publish(const T* latest) {
    entries_[std::type_index(typeid(T))] = {OutputKind<T>::name, latest};
  }
  /// The latest value of kind T, or nullptr when this sensor has no such output.
  template <class T>
  const T* latest() const {
    const auto it = entries_.find(std::type_index(typeid(T)));
    return it == entries_.end() ? nullptr : static_cast<const T*>(it->second.value);
  }
  /// The kind names published, sorted.
  std::vector<std::string> kinds() const {
    std::vector<std::string> out;
    for (const auto& [type, entry] : entries_) out.push_back(entry.kind);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  struct Entry {
    const char* kind = "";
    const void* value = nullptr;
  };
  std::map<std::type_index, Entry> entries_;
};

}  // namespace vtr
