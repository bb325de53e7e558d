#include "engine/dataset/dataset_writer.h"

#include <stdexcept>

#include "engine/dataset/bop_dataset_writer.h"
#include "engine/dataset/coco_dataset_writer.h"
#include "engine/dataset/native_dataset_writer.h"
#include "engine/dataset/yolo_dataset_writer.h"

namespace vtr {

std::vector<std::string> dataset_formats() {
  return {"native", "bop", "coco", "yolo"};
}

std::unique_ptr<DatasetWriter> make_dataset_writer(const std::string& format) {
  if (format == "native") return std::make_unique<NativeDatasetWriter>();
  if (format == "bop") return std::make_unique<BopDatasetWriter>();
  if (format == "coco") return std::make_unique<CocoDatasetWriter>();
  if (format == "yolo") return std::make_unique<YoloDatasetWriter>();
  throw std::invalid_argument("unknown dataset format '" + format + "'");
}

}  // namespace vtr
