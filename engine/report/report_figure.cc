#include "engine/report/report_figure.h"

namespace vtr {

void add_line_figure(HtmlReport& report, const LinePlot& plot, const std::string& fig_dir,
                     const std::string& name, const std::string& caption) {
  write_line_plot(plot, fig_dir + "/" + name + ".svg");
  write_line_plot(plot, fig_dir + "/" + name + ".png");
  report.figure(fig_dir + "/" + name + ".png", caption, fig_dir + "/" + name + ".svg");
}

}  // namespace vtr
