// Where a PLplot figure goes: a .png or .svg file through the cairo driver, written atomically.
#pragma once

#include <string>

namespace vtr {

/// Starts a PLplot figure to `path` + ".partial" (white background); call plinit() next, once
/// any colour maps are set. Throws std::runtime_error unless `path` ends in .png or .svg.
/// Returns the partial path to hand to finish_plot_output().
std::string begin_plot_output(const std::string& path, int width_px, int height_px);

/// Ends the figure (plend) and renames the partial file to `path`.
void finish_plot_output(const std::string& partial, const std::string& path);

}  // namespace vtr
