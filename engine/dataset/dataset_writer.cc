#include "engine/dataset/dataset_writer.h"

#include <stdexcept>

#include "engine/dataset/bop_dataset_writer.h"
#include "engine/dataset/native_dataset_writer.h"

namespace vtr {

std::vector<std::string> dataset_formats() {
  return {"native", "bop"};
}

std::unique_ptr<DatasetWriter> make_dataset_writer(const std::string& format) {
  if (format == "native") return std::make_unique<NativeDatasetWriter>();
  if (format == "bop") return std::make_unique<BopDatasetWriter>();
  throw std::invalid_argument("unknown dataset format '" + format + "'");
}

}  // namespace vtr
