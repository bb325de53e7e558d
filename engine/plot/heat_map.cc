#include "engine/plot/heat_map.h"

#include <plplot/plplot.h>

#include "engine/plot/plot_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace vtr {

void write_heat_map(const HeatMap& map, const std::string& path, int width_px, int height_px) {
  const std::size_t nx = map.x_ticks.size(), ny = map.y_ticks.size();
  bool shaped = nx > 0 && ny > 0 && map.values.size() == ny;
  for (const auto& row : map.values) shaped = shaped && row.size() == nx;
  if (!map.text.empty()) {
    shaped = shaped && map.text.size() == ny;
    for (const auto& row : map.text) shaped = shaped && row.size() == nx;
  }
  if (!shaped) throw std::runtime_error(path + ": heat map values do not match its axes");
  const std::string partial = begin_plot_output(path, width_px, height_px);
  // cmap1: red (value_min) -> yellow -> green (value_max), in RGB (reversed when low_is_good).
  PLFLT at[3] = {0.0, 0.5, 1.0}, r[3] = {0.84, 0.99, 0.10}, g[3] = {0.19, 0.85, 0.60},
        b[3] = {0.15, 0.35, 0.33};
  plscmap1n(256);
  plscmap1l(1, 3, at, r, g, b, nullptr);
  plinit();
  plscol0(15, 0, 0, 0);
  plscol0(14, 200, 200, 200);
  pladv(0);
  plvpor(0.29, 0.95, 0.14, 0.9);
  plwind(0.0, static_cast<PLFLT>(nx), 0.0, static_cast<PLFLT>(ny));
  const double span = map.value_max > map.value_min ? map.value_max - map.value_min : 1.0;
  for (std::size_t row = 0; row < ny; ++row) {
    for (std::size_t col = 0; col < nx; ++col) {
      const double v = map.values[row][col];
      PLFLT x[4] = {static_cast<PLFLT>(col), static_cast<PLFLT>(col + 1),
                    static_cast<PLFLT>(col + 1), static_cast<PLFLT>(col)};
      PLFLT y[4] = {static_cast<PLFLT>(row), static_cast<PLFLT>(row), static_cast<PLFLT>(row + 1),
                    static_cast<PLFLT>(row + 1)};
      if (std::isfinite(v)) {
        const double t = std::clamp((v - map.value_min) / span, 0.0, 1.0);
        plcol1(map.low_is_good ? 1.0 - t : t);
      } else
        plcol0(14);
      plfill(4, x, y);
      plcol0(15);
      plline(4, x, y);
      if (!map.text.empty() && !map.text[row][col].empty())
        plptex(col + 0.5, row + 0.5, 1.0, 0.0, 0.5, map.text[row][col].c_str());
    }
  }
  plcol0(15);
  plbox("bc", 0.0, 0, "bc", 0.0, 0);
  for (std::size_t col = 0; col < nx; ++col)
    plmtex("b", 1.5, (col + 0.5) / static_cast<double>(nx), 0.5, map.x_ticks[col].c_str());
  for (std::size_t row = 0; row < ny; ++row)
    plmtex("lv", 1.0, (row + 0.5) / static_cast<double>(ny), 1.0, map.y_ticks[row].c_str());
  plmtex("b", 3.2, 0.5, 0.5, map.x_label.c_str());
  // A long axis name (a dotted parameter path) is drawn smaller so that it fits the plot's height.
  const double y_scale = std::min(1.0, 42.0 / std::max<double>(1.0, map.y_label.size()));
  plschr(0.0, y_scale);
  plmtex("l", 14.0 / y_scale, 0.5, 0.5, map.y_label.c_str());
  plschr(0.0, 1.0);
  plmtex("t", 1.5, 0.5, 0.5, map.title.c_str());
  finish_plot_output(partial, path);
}

}  // namespace vtr
