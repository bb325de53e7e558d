// Seed 000 Fig. 2: rendered pixels on a 27 in disc against the analytic count pi (D f / 2 r)^2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pipelines/pixels_on_target.h"
#include "tests/test_support.h"

namespace vtr {
namespace {

TEST(PixelsOnTarget, AnalyticCountMatchesHandComputation) {
  // 30 deg: f = 64 / tan(15 deg) = 238.85 px; at 15 ft the 27 in disc has r = 17.91 px.
  const double f = 64.0 / std::tan(15.0 * M_PI / 180.0);
  const double r_px = 0.3429 * f / 4.572;
  EXPECT_NEAR(analytic_pixels_on_target(0.6858, 4.572, 30, 128), M_PI * r_px * r_px, 1e-9);
  EXPECT_NEAR(analytic_pixels_on_target(0.6858, 4.572, 30, 128), 1008.16, 0.01);
}

TEST(PixelsOnTarget, RenderedCountFollowsTheAnalyticCurve) {
  std::vector<double> ranges;
  for (int half_feet = 30; half_feet <= 100; half_feet += 5) ranges.push_back(half_feet * 0.1524);
  const auto rows = pixels_on_target({30, 45}, ranges);
  ASSERT_EQ(rows.size(), 2 * ranges.size());
  double rendered = 0, analytic = 0;
  for (const PixelsOnTarget& row : rows) {
    // A pixel counts when its centre ray hits the disc, so only pixels the rim crosses can
    // disagree: the error stays within half the rim's length in pixels, pi r.
    const double r_px = std::sqrt(row.analytic_pixels / M_PI);
    EXPECT_LE(std::abs(row.rendered_pixels - row.analytic_pixels), M_PI * r_px)
        << row.fov_deg << " deg at " << row.range_m << " m";
    rendered += row.rendered_pixels;
    analytic += row.analytic_pixels;
  }
  EXPECT_NEAR(rendered / analytic, 1.0, 0.02);  // over the whole curve the area is right
  // The narrower lens puts (tan 22.5 / tan 15)^2 = 2.3x more pixels on target (Fig. 2).
  EXPECT_NEAR(rows[0].analytic_pixels / rows[ranges.size()].analytic_pixels,
              std::pow(std::tan(22.5 * M_PI / 180) / std::tan(15 * M_PI / 180), 2), 1e-9);
}

TEST(PixelsOnTarget, CommandWritesCsvAndPictures) {
  const std::string dir = test::make_temp_dir("fig2");
  ASSERT_EQ(test::run_shell(std::string(VTR_BINARY) + " pixels-on-target --out " + dir), 0);
  const std::string csv = test::read_file(dir + "/pixels_on_target.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "range_m,range_ft,fov_deg,rendered_pixels,analytic_pixels");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 71);  // 15..50 ft by 0.5 ft, 2 lenses
  EXPECT_EQ(test::read_file(dir + "/pixels_on_target.png").substr(1, 3), "PNG");
  EXPECT_NE(test::read_file(dir + "/pixels_on_target.svg").find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace vtr
