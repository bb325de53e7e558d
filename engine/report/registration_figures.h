// The run report's figures of a boom_lidar_registration run (seed 002): pose error and MSE
// against range per method, the fraction of frames registered per range bin, and the registered
// reference over the sensed cloud in a top and a side view.
#pragma once

#include <string>

#include "engine/csv_table.h"
#include "engine/report/html_report.h"

namespace vtr {

/// True when `est` is a boom_lidar_registration estimates.csv (a row per frame and method).
bool is_registration_estimates(const CsvTable& est);

/// Adds the error-against-range figures of `est` (see is_registration_estimates) to `report`,
/// writing them under fig_dir.
void registration_error_figures(const CsvTable& est, const std::string& fig_dir,
                                HtmlReport& report);

/// Adds the top (x-y) and side (x-z) views of registration_clouds.csv (tanker frame, metres).
void registration_cloud_figures(const CsvTable& clouds, const std::string& fig_dir,
                                HtmlReport& report);

}  // namespace vtr
