// Bookkeeping shared by the drogue pipelines: per-frame estimate cells of estimates.csv and the
// detection and centre-error statistics of summary.json.
#pragma once

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "perception/drogue_centre.h"

namespace vtr {

/// A finite number as CSV text; an empty cell for NaN or infinity.
std::string csv_number(double value);

/// Detection and centre-error statistics over the frames the estimator ran on.
class EstimateLog {
 public:
  /// One perceived frame: whether it gave an estimate, and its errors (px may be NaN when the
  /// truth projects outside the image; metres).
  void add(bool valid, double centre_error_px, double centre_error_m);
  /// Adds detection_rate, center_error_px_mean, center_error_px_p95, center_error_m_mean and
  /// frames to `metrics`.
  void write_metrics(nlohmann::json& metrics) const;
  /// Writes "u_px,v_px,radius_px,range_m,x,y,z," for a valid estimate (x, y, z: `position_m`),
  /// or seven empty cells.
  static void write_estimate_cells(std::ostream& out, const DrogueCentreEstimate& estimate,
                                   const Eigen::Vector3d& position_m);

 private:
  std::int64_t frames_ = 0, detections_ = 0;
  std::vector<double> centre_error_px_, centre_error_m_;
};

}  // namespace vtr
