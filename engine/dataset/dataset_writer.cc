#include "engine/dataset/dataset_writer.h"

#include <stdexcept>

#include "engine/dataset/native_dataset_writer.h"

namespace vtr {

std::vector<std::string> dataset_formats() {
  return {"native"};
}

std::unique_ptr<DatasetWriter> make_dataset_writer(const std::string& format) {
  if (format == "native") return std::make_unique<NativeDatasetWriter>();
  throw std::invalid_argument("unknown dataset format '" + format + "'");
}

}  // namespace vtr
