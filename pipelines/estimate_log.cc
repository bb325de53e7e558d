#include "pipelines/estimate_log.h"

#include <cmath>

#include "engine/number_format.h"
#include "pipelines/pipeline_config.h"

namespace vtr {

std::string csv_number(double value) {
  return std::isfinite(value) ? format_number(value) : std::string();
}

void EstimateLog::add(bool valid, double centre_error_px, double centre_error_m) {
  ++frames_;
  if (!valid) return;
  ++detections_;
  if (std::isfinite(centre_error_px)) centre_error_px_.push_back(centre_error_px);
  centre_error_m_.push_back(centre_error_m);
}

void EstimateLog::write_metrics(nlohmann::json& m) const {
  m["detection_rate"] =
      frames_ > 0 ? static_cast<double>(detections_) / static_cast<double>(frames_) : 0.0;
  m["center_error_px_mean"] = mean_of(centre_error_px_);
  m["center_error_px_p95"] = p95_of(centre_error_px_);
  m["center_error_m_mean"] = mean_of(centre_error_m_);
  m["frames"] = frames_;
}

void EstimateLog::write_estimate_cells(std::ostream& out, const DrogueCentreEstimate& e,
                                       const Eigen::Vector3d& p) {
  if (!e.valid) {
    out << ",,,,,,,";
    return;
  }
  out << csv_number(e.centre_px.x()) << ',' << csv_number(e.centre_px.y()) << ','
      << csv_number(e.radius_px) << ',' << csv_number(e.mean_range_m) << ',' << csv_number(p.x())
      << ',' << csv_number(p.y()) << ',' << csv_number(p.z()) << ',';
}

}  // namespace vtr
