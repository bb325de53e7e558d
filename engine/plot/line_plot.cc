#include "engine/plot/line_plot.h"

#include <plplot/plplot.h>

#include "engine/plot/plot_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace vtr {

void write_line_plot(const LinePlot& plot, const std::string& path, int width_px, int height_px) {
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  // On a log axis PLplot takes log10(x): transform once, drop what has no logarithm.
  const auto x_of = [&plot](double x) { return plot.log_x ? (x > 0 ? std::log10(x) : NAN) : x; };
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      const double x = x_of(s.x[i]);
      if (!std::isfinite(x) || !std::isfinite(s.y[i])) continue;
      x_min = std::min(x_min, x), x_max = std::max(x_max, x);
      y_min = std::min(y_min, s.y[i]), y_max = std::max(y_max, s.y[i]);
    }
  }
  if (!(x_min <= x_max)) throw std::runtime_error(path + ": nothing to plot");
  if (x_max == x_min) x_max = x_min + 1;
  const double x_pad = 0.03 * (x_max - x_min);
  x_min -= x_pad, x_max += x_pad;
  if (plot.y_from_zero) y_min = std::min(y_min, 0.0);
  if (!plot.y_from_zero && y_max > y_min) y_min -= 0.04 * (y_max - y_min);
  y_max = y_max > y_min ? y_min + 1.08 * (y_max - y_min) : y_min + 1;
  const std::string partial = begin_plot_output(path, width_px, height_px);
  plinit();
  plscol0(15, 0, 0, 0);
  plcol0(15);
  plenv(x_min, x_max, y_min, y_max, plot.equal_axes ? 1 : 0, plot.log_x ? 12 : 2);  // + grid
  pllab(plot.x_label.c_str(), plot.y_label.c_str(), plot.title.c_str());
  std::vector<PLINT> opts, colours, line_styles, marker_colours;
  std::vector<PLFLT> widths, marker_scales;
  std::vector<PLINT> marker_counts;
  std::vector<const char*> texts, symbols;
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const auto colour = static_cast<PLINT>(1 + k % 14);
    plscol0(colour, s.rgb[0], s.rgb[1], s.rgb[2]);
    plcol0(colour);
    std::vector<PLFLT> x, y;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(x_of(s.x[i])) || !std::isfinite(s.y[i])) continue;
      x.push_back(x_of(s.x[i]));
      y.push_back(s.y[i]);
    }
    const auto n = static_cast<PLINT>(std::min(x.size(), y.size()));
    if (s.markers) {
      plstring(n, x.data(), y.data(), "#(728)");  // the legend's symbol
    } else {
      plwidth(2.0);
      plline(n, x.data(), y.data());
    }
    opts.push_back(s.markers ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
    colours.push_back(colour);
    marker_colours.push_back(colour);
    line_styles.push_back(1);
    widths.push_back(2.0);
    marker_scales.push_back(1.0);
    marker_counts.push_back(1);
    texts.push_back(s.label.c_str());
    symbols.push_back("#(728)");
  }
  plcol0(15);
  PLFLT legend_w = 0, legend_h = 0;
  const auto count = static_cast<PLINT>(plot.series.size());
  pllegend(&legend_w, &legend_h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | (plot.legend_bottom ? PL_POSITION_BOTTOM : PL_POSITION_TOP) |
               PL_POSITION_INSIDE,
           0.02, 0.02, 0.1, 0, 15, 1, 0, 0, count, opts.data(), 1.0, 1.0, 2.0, 1.0, colours.data(),
           texts.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), line_styles.data(),
           widths.data(), marker_colours.data(), marker_scales.data(), marker_counts.data(),
           symbols.data());
  finish_plot_output(partial, path);
}

}  // namespace vtr
