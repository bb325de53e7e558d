// The boom LiDAR registration figures from hand-written estimates.csv and
// registration_clouds.csv tables: which tables are recognised, the figures written, the counts
// of registered frames per method in the caption, and the no-registration case.
#include "engine/report/registration_figures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_support.h"

namespace vtr {
namespace registration_figures_test {

namespace fs = std::filesystem;

CsvTable estimates() {
  CsvTable t;
  t.header = {"t_s",    "method",           "range_m",        "registered",
              "mse_m2", "position_error_m", "angle_error_deg"};
  t.rows = {{"0", "icp_point_to_point", "15.2", "1", "0.01", "0.1", "0.5"},
            {"0", "fgr", "15.2", "0", "0.3", "", ""},
            {"0.1", "icp_point_to_point", "21.0", "1", "0.02", "0.2", "0.7"},
            {"0.1", "fgr", "21.0", "0", "", "", ""},
            {"0.2", "icp_point_to_point", "26.5", "0", "0.04", "", ""},
            {"0.2", "fgr", "26.5", "0", "", "", ""}};
  return t;
}

TEST(RegistrationFigures, RecognisesOnlyRegistrationEstimates) {
  EXPECT_TRUE(is_registration_estimates(estimates()));
  CsvTable drogue;
  drogue.header = {"t_s", "valid", "true_range_m", "centre_error_px"};
  EXPECT_FALSE(is_registration_estimates(drogue));
}

TEST(RegistrationFigures, ErrorFiguresCountTheRegisteredFramesPerMethod) {
  const std::string dir = test::make_temp_dir("registration-figures");
  HtmlReport report("test");
  registration_error_figures(estimates(), dir, report);
  for (const char* figure :
       {"registration_position_error_vs_range", "registration_angle_error_vs_range",
        "registration_mse_vs_range", "registration_fraction_vs_range"})
    EXPECT_TRUE(fs::exists(dir + "/" + figure + ".png")) << figure;
  const std::string html = report.html();
  EXPECT_NE(html.find("icp_point_to_point 2 of 3; fgr 0 of 3"), std::string::npos);
}

TEST(RegistrationFigures, NoRegistrationAnywhereIsSaidNotDrawn) {
  CsvTable t = estimates();
  for (auto& row : t.rows) row[3] = "0";
  const std::string dir = test::make_temp_dir("registration-figures-none");
  HtmlReport report("test");
  registration_error_figures(t, dir, report);
  EXPECT_FALSE(fs::exists(dir + "/registration_position_error_vs_range.png"));
  EXPECT_NE(report.html().find("No method registered a frame"), std::string::npos);
}

TEST(RegistrationFigures, CloudViewsPerMethodWithTheReferenceWhenRegistered) {
  CsvTable clouds;
  clouds.header = {"method", "frame", "range_m", "cloud", "x_m", "y_m", "z_m"};
  clouds.rows = {
      {"icp_point_to_plane", "93", "29.9", "sensed", "-47", "0.5", "-14"},
      {"icp_point_to_plane", "93", "29.9", "sensed", "-46", "-0.5", "-13.8"},
      {"icp_point_to_plane", "93", "29.9", "registered_reference", "-47.1", "0.4", "-14.1"},
      {"fgr", "93", "29.9", "sensed", "-47", "0.5", "-14"}};
  const std::string dir = test::make_temp_dir("registration-clouds");
  HtmlReport report("test");
  registration_cloud_figures(clouds, dir, report);
  for (const char* figure :
       {"registration_cloud_top_icp_point_to_plane", "registration_cloud_side_icp_point_to_plane",
        "registration_cloud_top_fgr", "registration_cloud_side_fgr"})
    EXPECT_TRUE(fs::exists(dir + "/" + figure + ".png")) << figure;
  const std::string html = report.html();
  EXPECT_NE(html.find("frame 93 at 29.9 m over the reference model"), std::string::npos);
  EXPECT_NE(html.find("no registration in any frame"), std::string::npos);
}

}  // namespace registration_figures_test
}  // namespace vtr
