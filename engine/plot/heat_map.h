// Heat maps over two categorical axes (sweep cells) written as PNG or SVG through PLplot.
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// A grid of cells, each with a value in [value_min, value_max] and a text drawn inside it.
struct HeatMap {
  std::string title;
  std::string x_label;                         ///< axis name with unit
  std::string y_label;                         ///< axis name with unit
  std::vector<std::string> x_ticks;            ///< one label per column
  std::vector<std::string> y_ticks;            ///< one label per row (bottom row first)
  std::vector<std::vector<double>> values;     ///< values[row][column]; NaN = no data (grey)
  std::vector<std::vector<std::string>> text;  ///< optional, same shape as values
  double value_min = 0.0;                      ///< drawn red (green when low_is_good)
  double value_max = 1.0;                      ///< drawn green (red when low_is_good)
  bool low_is_good = false;                    ///< true for errors: small values drawn green
};

/// Writes the heat map to `path` (".png" or ".svg"), atomically. Throws std::runtime_error
/// for another extension or when the shapes disagree.
void write_heat_map(const HeatMap& map, const std::string& path, int width_px = 800,
                    int height_px = 560);

}  // namespace vtr
