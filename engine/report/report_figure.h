// A line plot drawn for a report: PNG + SVG under DIR/report/, the PNG embedded in report.html.
#pragma once

#include <string>

#include "engine/plot/line_plot.h"
#include "engine/report/html_report.h"

namespace vtr {

/// Writes FIG_DIR/NAME.png and FIG_DIR/NAME.svg and adds the PNG to `report` with `caption` and a
/// link to "report/NAME.svg" (FIG_DIR is the report/ folder beside report.html).
void add_line_figure(HtmlReport& report, const LinePlot& plot, const std::string& fig_dir,
                     const std::string& name, const std::string& caption);

}  // namespace vtr
