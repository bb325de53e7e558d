#include "engine/dataset/dataset_card.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/number_format.h"

namespace vtr {

std::vector<std::string> contiguous_splits(std::uint64_t count,
                                           const std::vector<double>& fractions) {
  const auto train = static_cast<std::uint64_t>(std::llround(fractions.at(0) * count));
  const auto val =
      static_cast<std::uint64_t>(std::llround((fractions.at(0) + fractions.at(1)) * count));
  std::vector<std::string> out;
  for (std::uint64_t i = 0; i < count; ++i)
    out.push_back(i < train ? "train" : i < val ? "val" : "test");
  return out;
}

std::string distribution_text(const AxisDistribution& d) {
  std::string text;
  if (d.kind == AxisDistribution::Kind::kUniform)
    return "uniform [" + format_number(d.a) + ", " + format_number(d.b) + ")";
  if (d.kind == AxisDistribution::Kind::kNormal)
    return "normal, mean " + format_number(d.a) + ", sigma " + format_number(d.b);
  text = "choice of";
  for (const std::string& c : d.choices) text += " `" + c + "`";
  return text;
}

void mark_randomised_params(nlohmann::json& params, const std::string& prefix,
                            const std::vector<RandomAxis>& axes) {
  for (const RandomAxis& axis : axes) {
    if (axis.path.compare(0, prefix.size(), prefix) != 0) continue;
    nlohmann::json* at = &params;
    std::stringstream rest(axis.path.substr(prefix.size()));
    std::string part;
    bool found = true;
    while (found && std::getline(rest, part, '.')) {
      if (at->is_object() && at->contains(part)) {
        at = &(*at)[part];
      } else if (at->is_array() && !part.empty() &&
                 part.find_first_not_of("0123456789") == std::string::npos && part.size() < 10 &&
                 std::stoul(part) < at->size()) {
        at = &(*at)[std::stoul(part)];
      } else if (at->is_array()) {
        // A list item by its name, as --set paths select them (engine/overrides.h).
        const auto item = std::find_if(at->begin(), at->end(), [&part](const nlohmann::json& x) {
          return x.is_object() && x.contains("name") && x["name"] == part;
        });
        found = item != at->end();
        if (found) at = &*item;
      } else {
        found = false;
      }
    }
    if (found && at != &params)
      *at = "randomised per episode: " + distribution_text(axis.distribution);
  }
}

std::string dataset_card_markdown(const DatasetRecipe& r, const std::string& writer_section) {
  std::ostringstream md;
  const std::string type = r.info.sensor.value("type", std::string());
  const bool camera = type == "camera" || type == "rgbd";
  md << "# Dataset: " << r.info.scenario << "\n\n"
     << (type == "rgbd" ? "Synthetic RGB-D colour frames (the colour imager's images)"
         : camera       ? "Synthetic camera frames"
                        : "Synthetic flash-LiDAR frames")
     << " with ground truth, made by vtr.\n\n"
     << "| | |\n|---|---|\n"
     << "| scenario | `" << r.info.scenario << "` (" << r.info.scenario_file << ") |\n"
     << "| command | `" << r.command << "` |\n"
     << "| root seed | " << r.info.seed << " (episode e runs with seed " << r.info.seed
     << " + e) |\n"
     << "| samples | " << r.samples << (r.interrupted ? " (interrupted before the end)" : "")
     << " |\n"
     << "| episodes | " << r.episodes << " |\n"
     << "| frames kept | every " << r.every << " sensor frame(s), "
     << (r.samples_per_episode == 0 ? std::string("until each run ends")
                                    : std::to_string(r.samples_per_episode) + " per episode")
     << " |\n"
     << "| sensor | `" << r.info.sensor.value("sensor", std::string()) << "` ("
     << r.info.sensor.value("type", std::string()) << ") |\n\n";
  md << "## Units and frames\n\n";
  if (camera) {
    md << "- SI units: metres, seconds, radians in files, unless the format's section below "
          "says otherwise; EO images 8-bit sRGB, IR images 16-bit counts.\n"
       << "- World frame: right-handed, z up (REP-103). Camera optical frame (the left camera "
          "of a pair): x right, y down, z forward (OpenCV's, as BOP's).\n"
       << "- Images are row-major, row 0 at the top, column 0 at the left looking along the "
          "optical axis; OpenCV's pixel convention: the centre of pixel (row r, col c) is at "
          "u = c, v = r.\n"
       << "- `K` is row-major [fx 0 cx; 0 fy cy; 0 0 1] in pixels in that convention "
          "(u = fx x/z + cx); distortion is OpenCV's k1 k2 p1 p2 k3.\n"
       << "- A stereo pair's right image is the right camera's (native format: "
          "`_right.png`, its calibration in the labels' `stereo`, X_right = R X_left + T); "
          "every label is the left view's.\n";
  } else {
    md << "- SI units: metres, seconds, radians in files; intensity in 12-bit ADC counts.\n"
       << "- World frame: right-handed, z up (REP-103). Sensor optical frame: x right, y down, "
          "z forward.\n"
       << "- Images are row-major, row 0 at the top, column 0 at the left looking along the "
          "optical axis; pixel (row r, col c) covers u in [c, c+1), v in [r, r+1).\n"
       << "- `K` is row-major [fx 0 cx; 0 fy cy; 0 0 1] in pixels; distortion is radial: "
          "x_d = x_u (1 + k1 r^2 + k2 r^4).\n";
  }
  md << "- Poses are {xyz_m, q_wxyz}: `X_WS` the optical frame in the world, `X_SO` an object in "
        "the optical frame.\n\n";
  md << writer_section << "\n";
  md << "## Domain randomisation\n\n";
  if (r.randomised.empty()) {
    md << "None: every episode runs the scenario as written (only the seed changes).\n\n";
  } else {
    md << "Each episode draws these values (seeded by the root seed, the episode and the path; "
          "the values are in `samples.csv` and each `_labels.json`):\n\n| path | distribution |\n"
          "|---|---|\n";
    for (const RandomAxis& axis : r.randomised) {
      md << "| `" << axis.path << "` | " << distribution_text(axis.distribution) << " |\n";
    }
    md << "\n";
  }
  md << "## Splits\n\n`splits.csv` assigns each sample to train / val / test in contiguous blocks "
        "of "
     << r.split_unit << "s (" << format_number(r.split_fractions[0]) << " / "
     << format_number(r.split_fractions[1]) << " / " << format_number(r.split_fractions[2])
     << "), so frames that follow each other in one run stay on one side.\n\n";
  md << "## Sensor parameters\n\n```json\n" << r.info.sensor.dump(2) << "\n```\n\n";
  md << "## Objects (first episode)\n\n```json\n" << r.info.objects.dump(2) << "\n```\n";
  return md.str();
}

}  // namespace vtr
