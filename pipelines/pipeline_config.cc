#include "pipelines/pipeline_config.h"

#include <algorithm>
#include <cmath>

#include "engine/scenario_loader.h"
#include "engine/scenario_writer.h"

namespace vtr {
namespace {

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (CircleFitMethod m : all_circle_fit_methods()) names.push_back(circle_fit_method_name(m));
  return names;
}

CircleFitMethod method_from_name(const std::string& name) {
  for (CircleFitMethod m : all_circle_fit_methods())
    if (circle_fit_method_name(m) == name) return m;
  return CircleFitMethod::kTaubinNewton;
}

}  // namespace

// Reads `key` (default `value`) from `node`, checks it is > 0 and stores it in `out`.
void positive_param(const ConfigNode& node, const char* key, double& value, YAML::Node& out) {
  value = node.get<double>(key, value);
  node.check(value > 0.0, key, "must be > 0");
  out[key] = number_node(value);
}

YAML::Node resolve_drogue_perception(const ConfigNode& n, DrogueCentreParams& p) {
  n.expect_map();
  YAML::Node out(YAML::NodeType::Map);
  p.method = method_from_name(n.has("method") ? parse_choice(n.child("method"), method_names())
                                              : "taubin_newton");
  out["method"] = circle_fit_method_name(p.method);
  for (auto [key, value] : {std::pair{"intensity_floor_counts", &p.intensity_floor_counts},
                            {"intensity_at_1m_counts", &p.intensity_at_1m_counts},
                            {"intensity_cap_counts", &p.intensity_cap_counts}}) {
    *value = n.get<double>(key, *value);
    n.check(*value >= 0.0, key, "must be >= 0 counts");
    out[key] = number_node(*value);
  }
  const auto min_pixels = n.get<std::int64_t>("min_pixels", p.min_pixels);
  n.check(min_pixels >= 3 && min_pixels <= 1 << 24, "min_pixels",
          "must be >= 3 (a circle needs three points)");
  p.min_pixels = static_cast<int>(min_pixels);
  out["min_pixels"] = p.min_pixels;
  p.ransac_centre = n.get<bool>("ransac_centre", p.ransac_centre);
  out["ransac_centre"] = p.ransac_centre;
  positive_param(n, "ransac_centre_tolerance_px", p.ransac_centre_tolerance_px, out);
  p.ransac_range = n.get<bool>("ransac_range", p.ransac_range);
  out["ransac_range"] = p.ransac_range;
  positive_param(n, "ransac_range_tolerance_m", p.ransac_range_tolerance_m, out);
  const auto iterations = n.get<std::int64_t>("ransac_iterations", p.ransac_iterations);
  n.check(iterations >= 1 && iterations <= 1000000, "ransac_iterations", "must be in [1, 1000000]");
  p.ransac_iterations = static_cast<int>(iterations);
  out["ransac_iterations"] = p.ransac_iterations;
  n.reject_unknown_keys();
  return out;
}

DrogueCentreParams drogue_perception_from_yaml(const YAML::Node& per) {
  DrogueCentreParams p;
  p.method = method_from_name(per["method"].as<std::string>());
  p.intensity_floor_counts = per["intensity_floor_counts"].as<double>();
  p.intensity_at_1m_counts = per["intensity_at_1m_counts"].as<double>();
  p.intensity_cap_counts = per["intensity_cap_counts"].as<double>();
  p.min_pixels = per["min_pixels"].as<int>();
  p.ransac_centre = per["ransac_centre"].as<bool>();
  p.ransac_centre_tolerance_px = per["ransac_centre_tolerance_px"].as<double>();
  p.ransac_range = per["ransac_range"].as<bool>();
  p.ransac_range_tolerance_m = per["ransac_range_tolerance_m"].as<double>();
  p.ransac_iterations = per["ransac_iterations"].as<int>();
  return p;
}

// The entity `key` names, which must exist and be one of `models`.
std::string require_entity(const ConfigNode& item, const char* key,
                           const std::vector<std::string>& models, const Scenario& scenario) {
  const std::string name = item.require<std::string>(key);
  const EntitySpec* entity = scenario.find_entity(name);
  if (entity == nullptr) item.child(key).fail("no entity named '" + name + "' (define it above)");
  if (std::find(models.begin(), models.end(), entity->model) == models.end()) {
    std::string list;
    for (const auto& m : models) list += (list.empty() ? "" : " or ") + m;
    item.child(key).fail("entity '" + name + "' must be a model: " + list);
  }
  return name;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double p95_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace vtr
