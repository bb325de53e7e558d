#include "engine/plot/plot_output.h"

#include <plplot/plplot.h>

#include <filesystem>
#include <stdexcept>

namespace vtr {

std::string begin_plot_output(const std::string& path, int width_px, int height_px) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".png" && ext != ".svg") throw std::runtime_error(path + ": plots are .png or .svg");
  const std::string partial = path + ".partial";
  plsdev(ext == ".png" ? "pngcairo" : "svgcairo");
  plsfnam(partial.c_str());
  const std::string geometry = std::to_string(width_px) + "x" + std::to_string(height_px);
  plsetopt("geometry", geometry.c_str());
  plscolbg(255, 255, 255);
  return partial;
}

void finish_plot_output(const std::string& partial, const std::string& path) {
  plend();
  std::filesystem::rename(partial, path);
}

}  // namespace vtr
