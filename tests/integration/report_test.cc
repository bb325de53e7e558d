// `vtr report`: figures as PNG + SVG, a self-contained report.html, checked in headless Chromium.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/test_support.h"

namespace vtr {
namespace report_test {

namespace fs = std::filesystem;
const std::string kVtr = VTR_BINARY;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Loads the page in headless Chromium (no network needed: everything is inline) and checks that
// it logged nothing to the console and that every <img> decoded. Returns "" or what went wrong.
std::string check_in_chromium(const std::string& html_path) {
  std::string browser;
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (test::run_shell(std::string("command -v ") + name + " >/dev/null 2>&1") == 0) {
      browser = name;
      break;
    }
  if (browser.empty()) return "no chromium found (scripts/bootstrap.sh test installs it)";
  const std::string dir = test::make_temp_dir("chromium");
  const std::string log = dir + "/console.txt";
  std::string dom;
  const int status = test::run_shell(
      "HOME=" + dir + " timeout 120 " + browser +
          " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + dir +
          "/profile --enable-logging=stderr --v=0 --virtual-time-budget=5000 --dump-dom file://" +
          fs::absolute(html_path).string() + " 2>" + log,
      &dom);
  if (status != 0) return "chromium exited with " + std::to_string(status);
  const std::string console = test::read_file(log);
  std::smatch m;
  const std::regex console_line(":CONSOLE[^\\n]*");
  if (std::regex_search(console, m, console_line)) return "console output: " + m.str();
  const std::regex body("data-images-total=\"(\\d+)\" data-images-shown=\"(\\d+)\"");
  if (!std::regex_search(dom, m, body)) return "the page's load check did not run";
  const std::string html = test::read_file(html_path);
  if (m[1].str() != m[2].str()) return m[2].str() + " of " + m[1].str() + " images shown";
  if (std::stoul(m[1].str()) != count_of(html, "<img ")) return "image count differs";
  return "";
}

TEST(Report, RunReportHasEveryFigureAndShowsOfflineInChromium) {
  const std::string dir = test::make_temp_dir("report-run");
  ASSERT_EQ(test::run_shell(kVtr + " run ground_test_fov30 --set duration_s=12 --out " + dir +
                            "/run >/dev/null 2>&1"),
            0);
  std::string out;
  ASSERT_EQ(test::run_shell(kVtr + " report " + dir + "/run 2>/dev/null", &out), 0) << out;
  EXPECT_EQ(out, dir + "/run/report.html\n");
  for (const char* figure : {"trajectories_top", "trajectories_side", "centre_error_vs_range",
                             "range_error_vs_range", "detections"}) {
    for (const char* ext : {".png", ".svg"}) {
      const std::string path = dir + "/run/report/" + figure + ext;
      EXPECT_GT(fs::exists(path) ? fs::file_size(path) : 0, 1000u) << path;
    }
  }
  const std::string html = test::read_file(dir + "/run/report.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(count_of(html, "src=\"data:image/png;base64,"), count_of(html, "<img "));
  // The SVG links work in a report.html sent on its own: each SVG is embedded, nothing links to a
  // file beside the report.
  std::size_t svg_files = 0;
  for (const auto& entry : fs::directory_iterator(dir + "/run/report"))
    svg_files += entry.path().extension() == ".svg" ? 1 : 0;
  EXPECT_GE(svg_files, 5u);
  EXPECT_EQ(count_of(html, ">SVG</a>"), svg_files);
  EXPECT_EQ(count_of(html, "href=\"data:image/svg+xml;base64,"), svg_files);
  EXPECT_EQ(count_of(html, "href=\""), count_of(html, "href=\"data:") + count_of(html, "href=\"#"));
  EXPECT_NE(html.find("download=\"trajectories_top.svg\""), std::string::npos);
  // 12 s at 25 Hz, every 50th frame recorded with its overlay: frames 0, 50, ..., 300.
  EXPECT_EQ(count_of(html, "_overlay.png</figcaption>"), 7u);
  EXPECT_NE(html.find("metrics.outcome"), std::string::npos);
  EXPECT_EQ(check_in_chromium(dir + "/run/report.html"), "");
}

TEST(Report, SweepReportHasHeatMapErrorPlotsAndSortableTable) {
  const std::string dir = test::make_temp_dir("report-sweep");
  const std::string scenario =
      fs::relative(VTR_SOURCE_DIR "/scenarios/ground_test_fov30.yaml", dir).string();
  std::ofstream(dir + "/sweep.yaml")
      << "name: tiny\nscenario: " << scenario
      << "\nset: {duration_s: 2, sensors.lidar.record: false}\ngrid:\n"
         "  sensors.lidar.fov_deg: [30, 45]\n  sensors.lidar.noise.range_sigma_m: [0, 0.2]\n"
         "seeds: 2\n";
  ASSERT_EQ(test::run_shell(kVtr + " sweep " + dir + "/sweep.yaml --jobs 2 --out " + dir +
                            "/s >/dev/null 2>&1"),
            0);
  std::string out;
  ASSERT_EQ(test::run_shell(kVtr + " report " + dir +
                                "/s --success status=ok --axes "
                                "sensors.lidar.noise.range_sigma_m,sensors.lidar.fov_deg 2>&1",
                            &out),
            0)
      << out;
  for (const char* figure :
       {"success_heat_map", "error_heat_map", "error_vs_axis_0", "error_vs_axis_1"})
    for (const char* ext : {".png", ".svg"})
      EXPECT_TRUE(fs::exists(dir + "/s/report/" + figure + ext)) << figure << ext;
  const std::string html = test::read_file(dir + "/s/report.html");
  // The error metric's own heat map (small errors green) beside the success map.
  EXPECT_NE(html.find("Mean center_error_px_mean over sensors.lidar.noise.range_sigma_m and "
                      "sensors.lidar.fov_deg"),
            std::string::npos);
  // Every cell of the 2 x 2 map holds two seeds, all with status ok.
  const std::regex full_cell("<tr><td>[^<]*</td><td>[^<]*</td><td>2</td><td>1</td>");
  EXPECT_EQ(std::distance(std::sregex_iterator(html.begin(), html.end(), full_cell),
                          std::sregex_iterator()),
            4);
  const std::string results = test::read_file(dir + "/s/results.csv");
  const std::size_t results_columns = 1 + count_of(results.substr(0, results.find('\n')), ",");
  EXPECT_EQ(count_of(html, "onclick=\"vtrSort(this)\""), 5u + results_columns)
      << "cells table (5 columns) + the results table";
  EXPECT_EQ(count_of(html, "<tr><td>"), 4u + 8u) << "4 cells + 8 runs";
  EXPECT_EQ(check_in_chromium(dir + "/s/report.html"), "");

  std::string err;
  EXPECT_EQ(
      test::run_shell(kVtr + " report " + dir + "/s --axes nope,sensors.lidar.fov_deg 2>&1", &err),
      2);
  EXPECT_NE(err.find("no sweep axis 'nope'"), std::string::npos) << err;
  EXPECT_EQ(test::run_shell(kVtr + " report " + dir + " 2>&1", &err), 2);
  EXPECT_NE(err.find("neither a run directory"), std::string::npos) << err;
}

}  // namespace report_test
}  // namespace vtr
