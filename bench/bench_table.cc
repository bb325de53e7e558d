// bench_table: the one table of bench/run. Reads Google Benchmark JSON files (medians of the
// repetitions where there are several), lines vtr up against the MuJoCo peer and the bare OSMesa
// floor case by case, breaks a LiDAR frame into its stages and checks the performance targets.
//   bench_table [--markdown] RESULTS.json...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

// One benchmark's median: wall time per iteration and its counters.
struct Result {
  double time_us = 0;
  std::map<std::string, double> counters;
  std::string lp_threads;  ///< LP_NUM_THREADS of the run that gave this (the best) median
};

struct Results {
  std::map<std::string, Result> by_name;
  std::vector<std::string> order;  // first appearance
  json context;
};

double to_us(double value, const std::string& unit) {
  if (unit == "ns") return value / 1e3;
  if (unit == "ms") return value * 1e3;
  if (unit == "s") return value * 1e6;
  return value;
}

// "x/real_time", "x/manual_time", "x/iterations:1", "x/repeats:1" -> "x".
std::string base_name(std::string name) {
  for (const char* suffix : {"/real_time", "/manual_time", "/iterations:1", "/repeats:1"}) {
    const std::string s = suffix;
    const auto at = name.find(s);
    if (at != std::string::npos) name.erase(at, s.size());
  }
  return name;
}

void read_results(const std::string& path, Results& results) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  // Google Benchmark writes NaN and inf bare (a _cv aggregate of a counter that is always 0),
  // which JSON does not allow: read them as null.
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::regex kNonFinite(R"(:\s*-?(nan|NaN|inf|Inf)\b)");
  text = std::regex_replace(text, kNonFinite, ": null");
  const json doc = json::parse(text);
  if (results.context.is_null()) results.context = doc.at("context");
  for (const auto& [key, value] : doc.at("context").items()) results.context[key] = value;
  const std::string lp_threads = doc.at("context").value("LP_NUM_THREADS", std::string("?"));
  std::map<std::string, Result> in_file;
  static const std::set<std::string> kStandard = {"family_index", "per_family_instance_index",
                                                  "repetitions",  "repetition_index",
                                                  "threads",      "iterations",
                                                  "real_time",    "cpu_time"};
  for (const json& b : doc.at("benchmarks")) {
    const bool median = b.value("aggregate_name", "") == "median";
    const bool iteration = b.value("run_type", "") == "iteration";
    if (!median && !iteration) continue;
    if (b.contains("error_occurred") && b["error_occurred"].get<bool>()) continue;
    const std::string name = base_name(b.at("run_name").get<std::string>());
    if (iteration && in_file.count(name)) continue;  // a median, or an earlier repetition
    Result r;
    r.lp_threads = lp_threads;
    r.time_us = to_us(b.at("real_time").get<double>(), b.value("time_unit", "ns"));
    for (const auto& [key, value] : b.items()) {
      if (value.is_number() && !kStandard.count(key)) r.counters[key] = value.get<double>();
    }
    if (!in_file.count(name)) results.order.push_back(name);
    in_file[name] = r;
  }
  // The same benchmark under another LP_NUM_THREADS (bench/run runs the renderers under 0 and
  // under the core count): every renderer is shown at its best setting.
  for (auto& [name, r] : in_file) {
    const auto it = results.by_name.find(name);
    if (it == results.by_name.end() || r.time_us < it->second.time_us) results.by_name[name] = r;
  }
  std::vector<std::string> unique;
  for (const std::string& name : results.order) {
    if (std::find(unique.begin(), unique.end(), name) == unique.end()) unique.push_back(name);
  }
  results.order = unique;
}

const Result* find(const Results& results, const std::string& name) {
  const auto it = results.by_name.find(name);
  return it == results.by_name.end() ? nullptr : &it->second;
}

std::string fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string or_dash(const Result* r, double (*f)(const Result&), int digits) {
  return r ? fixed(f(*r), digits) : "-";
}

double fps(const Result& r) {
  return 1e6 / r.time_us;
}

// A table printed as aligned text or as Markdown.
class Table {
 public:
  Table(std::vector<std::string> header, bool markdown) : markdown_(markdown) {
    rows_.push_back(std::move(header));
  }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const {
    std::vector<std::size_t> width(rows_[0].size(), 0);
    for (const auto& row : rows_)
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      for (std::size_t c = 0; c < rows_[r].size(); ++c) {
        const std::string& cell = rows_[r][c];
        if (markdown_)
          out << "| " << cell << ' ';
        else
          out << (c ? "  " : "") << cell << std::string(width[c] - cell.size(), ' ');
      }
      out << (markdown_ ? "|\n" : "\n");
      if (r == 0) {
        for (std::size_t c = 0; c < width.size(); ++c)
          out << (markdown_ ? "|---" : std::string(c ? 2 : 0, ' ') + std::string(width[c], '-'));
        out << (markdown_ ? "|\n" : "\n");
      }
    }
    out << '\n';
  }

 private:
  bool markdown_;
  std::vector<std::vector<std::string>> rows_;
};

// Splits "vtr_lidar_frame/VIEW/SCENE" into VIEW and SCENE.
std::optional<std::pair<std::string, std::string>> view_and_scene(const std::string& name,
                                                                  const std::string& prefix) {
  if (name.rfind(prefix + "/", 0) != 0) return std::nullopt;
  const std::string rest = name.substr(prefix.size() + 1);
  const auto slash = rest.rfind('/');
  if (slash == std::string::npos) return std::nullopt;
  return std::make_pair(rest.substr(0, slash), rest.substr(slash + 1));
}

struct Target {
  std::string what, measured, goal;
  bool met;
};

// A counter of `r`, or NaN when absent.
double counter_of(const Result& r, const std::string& key) {
  const auto it = r.counters.find(key);
  return it == r.counters.end() ? std::nan("") : it->second;
}

std::string fixed_or_dash(double v, int digits) {
  return std::isnan(v) ? "-" : fixed(v, digits);
}

void print_report(const Results& results, bool markdown, std::ostream& out) {
  const auto heading = [&](const std::string& title) {
    out << (markdown ? "## " : "== ") << title << "\n\n";
  };
  heading("Sensor frames: vtr against MuJoCo and the bare OSMesa floor (medians)");
  Table frames({"view", "scene", "triangles", "vtr us", "vtr fps", "MuJoCo fps", "floor fps",
                "vtr/MuJoCo fps", "vtr/floor time", "objects drawn", "LP threads v/M/f"},
               markdown);
  std::vector<Target> targets;
  for (const std::string& name : results.order) {
    std::optional<std::pair<std::string, std::string>> vs = view_and_scene(name, "vtr_lidar_frame");
    if (!vs) vs = view_and_scene(name, "vtr_range_pass");
    if (!vs) continue;
    const auto& [view, scene] = *vs;
    const Result& vtr = results.by_name.at(name);
    const Result* mujoco = find(results, "mujoco_depth_colour/" + view + "/" + scene);
    const Result* floor = find(results, "floor_depth/" + view + "/" + scene);
    const auto counter = [&](const char* key) {
      const auto it = vtr.counters.find(key);
      return it == vtr.counters.end() ? 0.0 : it->second;
    };
    const double drawn = counter("objects_drawn");
    const double total = drawn + counter("objects_culled");
    frames.add({view, scene, fixed(counter("triangles"), 0), fixed(vtr.time_us, 0),
                fixed(fps(vtr), 0), or_dash(mujoco, fps, 0), or_dash(floor, fps, 0),
                mujoco ? fixed(mujoco->time_us / vtr.time_us, 2) : "-",
                floor ? fixed(vtr.time_us / floor->time_us, 2) : "-",
                fixed(drawn, 0) + "/" + fixed(total, 0),
                vtr.lp_threads + "/" + (mujoco ? mujoco->lp_threads : "-") + "/" +
                    (floor ? floor->lp_threads : "-")});
    const bool full_frame = view == "lidar_128x128_30deg" || view == "lidar_128x128_9deg";
    if (full_frame && mujoco) {
      const double ratio = mujoco->time_us / vtr.time_us;
      targets.push_back({"128x128 LiDAR frame vs MuJoCo, " + view + " " + scene,
                         fixed(ratio, 2) + "x", ">= 3x", ratio >= 3.0});
    }
    if (view == "lidar_128x128_30deg" && floor) {
      const double ratio = vtr.time_us / floor->time_us;
      targets.push_back({"128x128 LiDAR frame vs floor (all visible), " + scene,
                         fixed(ratio, 2) + "x the floor's time", "<= 1.3x", ratio <= 1.3});
    }
    if (view == "lidar_128x128_9deg" && floor) {
      const double ratio = vtr.time_us / floor->time_us;
      targets.push_back({"culling: 9 deg frame (drogue only) vs floor's full draw, " + scene,
                         fixed(ratio, 2) + "x the floor's time", "< 1x", ratio < 1.0});
    }
  }
  frames.print(out);

  heading("Where one LiDAR frame's time goes (us per frame)");
  Table stages({"view", "scene", "draw", "readback", "unpack", "ideal", "noise", "other", "frame"},
               markdown);
  for (const std::string& name : results.order) {
    const auto vs = view_and_scene(name, "vtr_lidar_frame");
    if (!vs) continue;
    const Result& r = results.by_name.at(name);
    std::vector<std::string> row = {vs->first, vs->second};
    for (const char* key :
         {"draw_us", "readback_us", "unpack_us", "ideal_us", "noise_us", "other_us"}) {
      const auto it = r.counters.find(key);
      row.push_back(it == r.counters.end() ? "-" : fixed(it->second, 0));
    }
    row.push_back(fixed(r.time_us, 0));
    stages.add(row);
  }
  stages.print(out);

  heading("EO stereo pairs: vtr against MuJoCo (medians)");
  out << "Both views of the eo_gt1290c pair (56 deg, 0.5 m baseline) per iteration. vtr: "
         "CameraSensor::capture (one layered draw of both views with kRenderColor shading, "
         "readback, photon-transfer noise and 8-bit sRGB per image; the preset's antialias_samples "
         "1). MuJoCo: per view mjv_updateScene + mjr_render + mjr_readPixels (RGB), headlight "
         "only, no noise; \"MuJoCo fps\" without MSAA (as vtr), \"MSAA4\" with its default "
         "offscreen buffer (offsamples 4). Covered: share of the left image's pixels on an "
         "object.\n\n";
  Table pairs(
      {"view", "scene", "triangles", "vtr us/pair", "vtr pair fps", "MuJoCo pair fps",
       "vtr/MuJoCo fps", "MuJoCo MSAA4 fps", "vtr/MSAA4 fps", "covered v/M", "LP threads v/M/M4"},
      markdown);
  Table pair_stages({"view", "scene", "draw", "readback", "unpack", "noise", "other", "pair"},
                    markdown);
  for (const std::string& name : results.order) {
    const auto vs = view_and_scene(name, "vtr_eo_pair");
    if (!vs) continue;
    const auto& [view, scene] = *vs;
    const Result& vtr = results.by_name.at(name);
    const Result* mujoco = find(results, "mujoco_eo_pair/" + view + "/" + scene);
    const Result* msaa = find(results, "mujoco_eo_pair_msaa4/" + view + "/" + scene);
    pairs.add({view, scene, fixed_or_dash(counter_of(vtr, "triangles"), 0), fixed(vtr.time_us, 0),
               fixed(fps(vtr), 1), or_dash(mujoco, fps, 1),
               mujoco ? fixed(mujoco->time_us / vtr.time_us, 2) : "-", or_dash(msaa, fps, 1),
               msaa ? fixed(msaa->time_us / vtr.time_us, 2) : "-",
               fixed_or_dash(counter_of(vtr, "covered_frac_left"), 3) + "/" +
                   (mujoco ? fixed_or_dash(counter_of(*mujoco, "covered_frac_left"), 3) : "-"),
               vtr.lp_threads + "/" + (mujoco ? mujoco->lp_threads : "-") + "/" +
                   (msaa ? msaa->lp_threads : "-")});
    std::vector<std::string> row = {view, scene};
    for (const char* key : {"draw_us", "readback_us", "unpack_us", "noise_us", "other_us"}) {
      row.push_back(fixed_or_dash(counter_of(vtr, key), 0));
    }
    row.push_back(fixed(vtr.time_us, 0));
    pair_stages.add(row);
    if (mujoco) {
      const double ratio = mujoco->time_us / vtr.time_us;
      targets.push_back(
          {"EO pair (shaded, with noise) vs MuJoCo's two views, " + view + " " + scene,
           fixed(ratio, 2) + "x", ">= 1.5x", ratio >= 1.5});
    }
  }
  pairs.print(out);
  heading("Where one EO pair's time goes (us per pair, both views)");
  pair_stages.print(out);

  if (const Result* run = find(results, "vtr_seed003_eo_run")) {
    heading("Seed 003 EO pipeline, whole run (stereo_pseudo_receiver_eo, frames not recorded)");
    const auto c = [&](const char* key) { return counter_of(*run, key); };
    out << "Wall time of the in-process run divided by its camera frames (5 Hz; physics and truth "
           "at 100 Hz in between). Render: the pair's layered draw, readback and unpack; "
           "pipeline: stereo_pose's rectify, block matching (cv::StereoBM, 256 disparities, "
           "block 15), cloud, crop and ICP (two passes); rest: the camera's noise stage, "
           "physics, truth, start-up.\n\n";
    Table whole({"frames", "ms/frame", "frame fps", "render", "(draw/readback/unpack)", "pipeline",
                 "rest", "LP threads"},
                markdown);
    whole.add({fixed_or_dash(c("frames"), 0), fixed_or_dash(c("frame_us") / 1e3, 1),
               fixed_or_dash(c("frame_fps"), 2), fixed_or_dash(c("render_us") / 1e3, 1) + " ms",
               fixed_or_dash(c("draw_us") / 1e3, 1) + "/" +
                   fixed_or_dash(c("readback_us") / 1e3, 1) + "/" +
                   fixed_or_dash(c("unpack_us") / 1e3, 1) + " ms",
               fixed_or_dash(c("pipeline_us") / 1e3, 1) + " ms",
               fixed_or_dash(c("rest_us") / 1e3, 1) + " ms", run->lp_threads});
    whole.print(out);
    if (const Result* st = find(results, "vtr_seed003_stages")) {
      const auto k = [&](const char* key) { return counter_of(*st, key); };
      const double icp =
          c("pipeline_us") - k("rectify_us") - k("block_matching_us") - k("cloud_us");
      out << "The pipeline's stages on the run's last frame (crop + ICP: the pipeline's mean "
             "per frame less the other three):\n\n";
      Table split({"rectify", "block matching", "cloud", "crop + ICP", "cloud points"}, markdown);
      split.add({fixed_or_dash(k("rectify_us") / 1e3, 1) + " ms",
                 fixed_or_dash(k("block_matching_us") / 1e3, 1) + " ms",
                 fixed_or_dash(k("cloud_us") / 1e3, 1) + " ms", fixed_or_dash(icp / 1e3, 1) + " ms",
                 fixed_or_dash(k("cloud_points"), 0)});
      split.print(out);
    }
  }

  heading("Noise stage, physics steps, whole runs, sweeps, memory (medians)");
  Table other({"benchmark", "time", "counters"}, markdown);
  for (const std::string& name : results.order) {
    if (view_and_scene(name, "vtr_lidar_frame") || view_and_scene(name, "vtr_range_pass") ||
        view_and_scene(name, "mujoco_depth_colour") || view_and_scene(name, "floor_depth") ||
        view_and_scene(name, "vtr_eo_pair") || view_and_scene(name, "mujoco_eo_pair") ||
        view_and_scene(name, "mujoco_eo_pair_msaa4") || name == "vtr_seed003_eo_run" ||
        name == "vtr_seed003_stages") {
      continue;
    }
    const Result& r = results.by_name.at(name);
    std::string counters;
    for (const auto& [key, value] : r.counters) {
      counters += (counters.empty() ? "" : ", ") + key + " " +
                  fixed(value, std::abs(value) >= 100 ? 0 : (std::abs(value) >= 1 ? 2 : 4));
    }
    const std::string time =
        r.time_us >= 1e4 ? fixed(r.time_us / 1e3, 1) + " ms" : fixed(r.time_us, 1) + " us";
    other.add({name, time, counters});
  }
  other.print(out);

  if (const Result* run = find(results, "vtr_run/ground_test_fov30/one_core")) {
    const double rtf = run->counters.count("rtf") ? run->counters.at("rtf") : 0;
    targets.push_back({"30 deg ground test on one core (whole process)",
                       fixed(rtf, 1) + "x real time", ">= 50", rtf >= 50});
  }
  if (const Result* pair = find(results, "vtr_run/ground_test_fov30/recording_pair")) {
    const auto counter = [&](const char* key) {
      const auto it = pair->counters.find(key);
      return it == pair->counters.end() ? 0.0 : it->second;
    };
    const double ratio = counter("rtf_in_run_ratio");
    targets.push_back({"default run (records every 50th frame) vs recording off, in-run RTF",
                       fixed(counter("rtf_in_run_recorded"), 1) + " vs " +
                           fixed(counter("rtf_in_run_unrecorded"), 1) + " = " +
                           fixed(100 * ratio, 1) + " %",
                       ">= 90 %", ratio >= 0.90});
  }
  const Result* one = find(results, "vtr_sweep/12_runs/jobs:1");
  const Result* two = find(results, "vtr_sweep/12_runs/jobs:2");
  if (one && two) {
    const double ratio = one->time_us / two->time_us;
    targets.push_back(
        {"sweep throughput, --jobs 2 vs --jobs 1", fixed(ratio, 2) + "x", ">= 1.8x", ratio >= 1.8});
  }
  const Result* small = find(results, "vtr_run/flash_lidar_demo/memory/frames:1000");
  const Result* large = find(results, "vtr_run/flash_lidar_demo/memory/frames:10000");
  if (small && large && small->counters.count("peak_rss_mib") &&
      large->counters.count("peak_rss_mib")) {
    const double a = small->counters.at("peak_rss_mib"), b = large->counters.at("peak_rss_mib");
    targets.push_back({"peak RSS, 10k vs 1k frames", fixed(a, 1) + " -> " + fixed(b, 1) + " MiB",
                       "<= 2 MiB growth", b - a <= 2.0});
  }
  heading("Targets (issues 7, 14 and 16)");
  Table goals({"target", "measured", "goal", "status"}, markdown);
  for (const Target& t : targets) goals.add({t.what, t.measured, t.goal, t.met ? "met" : "MISSED"});
  goals.print(out);
}

// The Markdown report's reading of the figures: where one LiDAR frame's time goes, what was
// fixed, and why the misses stand. Numbers come from the results; the reasoning is from the
// profiles recorded in README ("Performance").
void print_analysis(const Results& results, std::ostream& out) {
  const Result* frame = find(results, "vtr_lidar_frame/lidar_128x128_30deg/10k");
  const Result* narrow = find(results, "vtr_lidar_frame/lidar_128x128_9deg/10k");
  const Result* floor = find(results, "floor_depth/lidar_128x128_30deg/10k");
  const Result* mujoco = find(results, "mujoco_depth_colour/lidar_128x128_30deg/10k");
  if (!frame) return;
  const auto part = [&](const char* key) {
    const auto it = frame->counters.find(key);
    return it == frame->counters.end() ? 0.0 : it->second;
  };
  const auto share = [&](const char* key) {
    return fixed(100 * part(key) / frame->time_us, 0) + " %";
  };
  out << "## Where the time goes\n\n"
      << "One 128x128, 30 deg LiDAR frame of the 10k scene takes " << fixed(frame->time_us, 0)
      << " us: the GL draw " << fixed(part("draw_us"), 0) << " us (" << share("draw_us")
      << ": vertex processing, triangle set-up and rasterisation inside llvmpipe), the readback "
      << fixed(part("readback_us"), 0) << " us (" << share("readback_us") << "), unpacking into "
      << "the range image " << fixed(part("unpack_us"), 0) << " us (" << share("unpack_us")
      << "), the ideal stage (radiometry) " << fixed(part("ideal_us"), 0) << " us ("
      << share("ideal_us") << "), the detection/noise stage " << fixed(part("noise_us"), 0)
      << " us (" << share("noise_us") << ") and bookkeeping " << fixed(part("other_us"), 1)
      << " us.\n\n";
  if (narrow) {
    const auto it = narrow->counters.find("draw_us");
    out << "The 9 deg frame draws only the drogue (2.7k triangles) and its draw still takes "
        << fixed(it == narrow->counters.end() ? 0 : it->second, 0)
        << " us: that is llvmpipe's fixed cost per frame (clears, binning, the flush) on this "
           "machine. Above it the draw grows with the triangles in view.\n\n";
  }
  if (floor && mujoco) {
    out << "On this machine the bare floor (" << fixed(fps(*floor), 0) << " fps) is only "
        << fixed(mujoco->time_us / floor->time_us, 2) << "x MuJoCo (" << fixed(fps(*mujoco), 0)
        << " fps) on the same 10k scene, so a LiDAR frame 3x faster than MuJoCo would have to beat "
           "a depth-only draw of the same triangles by "
        << fixed(3 * floor->time_us / mujoco->time_us, 2)
        << "x. What closes the gap to the floor is fewer triangles reaching the rasteriser "
           "(frustum and back-face culling, both in), not cheaper pixels: replacing the fragment "
           "shader with a constant did not change the frame time, and switching colour writes off "
           "saved about 0.12 ms of the draw.\n\n";
  }
  if (const Result* pair = find(results, "vtr_eo_pair/eo_1280x960_56deg/10k")) {
    const auto c = [&](const char* key) { return counter_of(*pair, key); };
    const auto pct = [&](const char* key) { return fixed(100 * c(key) / pair->time_us, 0) + " %"; };
    const Result* peer = find(results, "mujoco_eo_pair/eo_1280x960_56deg/10k");
    out << "One 1280x960 EO pair of the 10k scene takes " << fixed(pair->time_us / 1e3, 1)
        << " ms: the layered draw " << fixed(c("draw_us") / 1e3, 1) << " ms (" << pct("draw_us")
        << "), the readback of the three RGBA32F attachments of both layers "
        << fixed(c("readback_us") / 1e3, 1) << " ms (" << pct("readback_us") << "), unpacking "
        << fixed(c("unpack_us") / 1e3, 1) << " ms (" << pct("unpack_us") << ") and the noise stage "
        << fixed(c("noise_us") / 1e3, 1) << " ms (" << pct("noise_us")
        << "): per sample (2 x 1280 x 960 x 3) a shot-noise normal, a read-noise normal and the "
           "quantisation, drawn in order from the camera's one noise stream, so it runs on one "
           "core.";
    if (peer) {
      out << " MuJoCo's whole pair (" << fixed(peer->time_us / 1e3, 1)
          << " ms: two renders and RGB8 readbacks, no noise) is "
          << fixed(peer->time_us / pair->time_us, 2) << "x vtr's rate";
      if (c("noise_us") > peer->time_us / 1.5) {
        out << "; the noise stage alone takes longer than the whole 1.5x budget ("
            << fixed(peer->time_us / 1.5 / 1e3, 1) << " ms), so the issue-16 goal cannot be met "
            << "without changing the noise draws (e.g. independent streams per image or per block "
               "of rows, run in parallel), which changes every recorded image";
      }
      out << ".";
    }
    out << "\n\n";
  }
  out << "Fixed in this round (README, \"Performance\"): the noise stage is 3x faster (PCG64 "
         "bits and Boost's ziggurat normal instead of mt19937_64 and Box-Muller; rounding without "
         "libm calls); closed meshes skip their back faces; llvmpipe rasterises on the calling "
         "thread unless LP_NUM_THREADS says otherwise (the hand-off to its threads cost about "
         "0.35 ms a frame); the radiometry forms its constants once per frame.\n\n";
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
  bool markdown = false;
  Results results;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--markdown")
        markdown = true;
      else
        read_results(arg, results);
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_table: " << e.what() << '\n';
    return 2;
  }
  if (results.order.empty()) {
    std::cerr << "usage: bench_table [--markdown] RESULTS.json...\n";
    return 2;
  }
  const json& c = results.context;
  std::ostringstream machine;
  machine << "CPU " << cpu_model() << ", " << c.value("num_cpus", 0) << " cores usable, "
          << c.value("mhz_per_cpu", 0) << " MHz; " << c.value("gl_renderer", std::string("?"))
          << "; LP_NUM_THREADS per renderer in the last column; "
          << c.value("date", std::string(""));
  if (markdown) {
    std::cout
        << "# vtr benchmarks\n\nGenerated by `bench/run --markdown`; do not edit by hand "
           "(the analysis below is part of the generator, bench/bench_table.cc).\n\n"
        << "**Machine:** " << machine.str() << "\n\n"
        << "**Commands:** `bench/run --markdown` runs `scripts/bootstrap.sh bench` (installs "
           "libmujoco-dev with the rest, builds `build/release`), then every program in "
           "`build/release/bench/` with `--benchmark_repetitions=5 "
           "--benchmark_report_aggregates_only=true --benchmark_out=...json`: "
           "`flash_lidar_bench`, `camera_bench`, `osmesa_floor_bench` and `mujoco_render_bench` "
           "once with "
           "`LP_NUM_THREADS=0` and once with `LP_NUM_THREADS=$(nproc)` (each renderer is "
           "shown at its better setting, column \"LP threads\"), `physics_step_bench` and "
           "`whole_run_bench` with `LP_NUM_THREADS=0`; then `bench_table --markdown` on the "
           "JSON files. All figures are medians of 5 repetitions (the 66-frame seed-003 run: one), "
           "wall-clock time. Google "
           "Benchmark's \"library was built as DEBUG\" warning is about Debian's "
           "libbenchmark, not vtr (built -O2).\n\n";
  } else {
    std::cout << "Machine: " << machine.str() << "\n\n";
  }
  print_report(results, markdown, std::cout);
  if (markdown) print_analysis(results, std::cout);
  return 0;
}
