// Line plots written as PNG or SVG through PLplot (Debian libplplot, cairo driver). One plot at a
// time: PLplot keeps global state, so call from one thread.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vtr {

/// One curve.
struct PlotSeries {
  std::string label;                  ///< legend text
  std::vector<double> x, y;           ///< same length, plot units
  std::array<int, 3> rgb{0, 0, 255};  ///< colour, 0..255
  bool markers = false;               ///< draw a marker at every point instead of a line
};

/// A 2-D plot with axes, a title and a legend.
struct LinePlot {
  std::string title;
  std::string x_label;  ///< with unit, e.g. "range (m)"
  std::string y_label;
  std::vector<PlotSeries> series;
  bool equal_axes = false;     ///< one metre on x is as long as one on y (maps, trajectories)
  bool y_from_zero = true;     ///< the y range includes 0
  bool legend_bottom = false;  ///< legend in the lower right corner instead of the upper right
  bool log_x = false;          ///< logarithmic x axis (x values must be > 0; others are skipped)
};

/// Writes the plot to `path` (".png" or ".svg"), atomically. Throws std::runtime_error when
/// the extension is neither or there is nothing to plot.
void write_line_plot(const LinePlot& plot, const std::string& path, int width_px = 800,
                     int height_px = 500);

}  // namespace vtr
