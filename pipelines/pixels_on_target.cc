#include "pipelines/pixels_on_target.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "engine/atomic_file.h"
#include "engine/mesh_primitives.h"
#include "engine/number_format.h"
#include "engine/plot/line_plot.h"
#include "engine/render/gl_range_renderer.h"
#include "interfaces/pinhole.h"
#include "interfaces/units.h"

namespace vtr {
namespace {}  // namespace

double analytic_pixels_on_target(double diameter_m, double range_m, double fov_deg, int pixels) {
  const double f = focal_length_px(pixels, fov_deg * kPi / 180.0);
  const double radius_px = 0.5 * diameter_m * f / range_m;
  return kPi * radius_px * radius_px;
}

std::vector<PixelsOnTarget> pixels_on_target(const std::vector<double>& fovs_deg,
                                             const std::vector<double>& ranges_m, double diameter_m,
                                             int pixels) {
  auto renderer = make_gl_range_renderer();
  // A thin solid disc (a 1 cm cylinder, axis along its z) facing the sensor along world +x.
  const std::size_t disc = renderer->add_object(
      renderer->add_mesh(make_cylinder_mesh(0.5 * diameter_m, 0.01, 256)), 1, 0);
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z along world x
  std::vector<PixelsOnTarget> rows;
  IdealRangeImage image;
  for (double fov : fovs_deg) {
    const std::size_t camera =
        renderer->add_camera(pinhole_from_fov(pixels, pixels, fov * kPi / 180.0));
    for (double r : ranges_m) {
      Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
      X_WD.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
      X_WD.translation() = Eigen::Vector3d(r + 0.005, 0, 0);  // front face at r
      renderer->set_object_pose(disc, X_WD);
      renderer->render(camera, X_WS, image);
      PixelsOnTarget row;
      row.range_m = r;
      row.fov_deg = fov;
      for (auto id : image.object_id) row.rendered_pixels += id == 1;
      row.analytic_pixels = analytic_pixels_on_target(diameter_m, r, fov, pixels);
      rows.push_back(row);
    }
  }
  return rows;
}

void write_pixels_on_target_figure(const std::vector<PixelsOnTarget>& rows,
                                   const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "range_m,range_ft,fov_deg,rendered_pixels,analytic_pixels\n";
  std::map<double, PlotSeries> rendered, analytic;
  for (const PixelsOnTarget& r : rows) {
    csv << format_number(r.range_m) << ',' << format_number(r.range_m / kFoot) << ','
        << format_number(r.fov_deg) << ',' << r.rendered_pixels << ','
        << format_number(r.analytic_pixels) << '\n';
    const bool wide = r.fov_deg > 37.5;  // Fig. 2: 45 deg blue, 30 deg red
    const std::array<int, 3> colour =
        wide ? std::array<int, 3>{30, 60, 220} : std::array<int, 3>{220, 30, 30};
    PlotSeries& a = analytic[r.fov_deg];
    a.label = format_number(r.fov_deg) + " deg, analytic";
    a.rgb = colour;
    a.x.push_back(r.range_m / kFoot);
    a.y.push_back(r.analytic_pixels);
    PlotSeries& s = rendered[r.fov_deg];
    s.label = format_number(r.fov_deg) + " deg, rendered";
    s.rgb = colour;
    s.markers = true;
    s.x.push_back(r.range_m / kFoot);
    s.y.push_back(r.rendered_pixels);
  }
  write_file_atomic(dir + "/pixels_on_target.csv", csv.str());
  LinePlot plot;
  plot.title = "Pixels on a 27 in (0.6858 m) target, 128 x 128 (seed 000 Fig. 2)";
  plot.x_label = "range (ft)";
  plot.y_label = "pixels on target";
  for (auto& [fov, s] : analytic) plot.series.push_back(s);
  for (auto& [fov, s] : rendered) plot.series.push_back(s);
  write_line_plot(plot, dir + "/pixels_on_target.png");
  write_line_plot(plot, dir + "/pixels_on_target.svg");
}

}  // namespace vtr
