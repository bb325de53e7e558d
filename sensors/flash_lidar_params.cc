#include "sensors/flash_lidar_params.h"

#include <cmath>

#include "engine/did_you_mean.h"
#include "engine/scenario_loader.h"
#include "engine/scenario_writer.h"

namespace vtr {
namespace {

double vertical_fov_for_square_pixels(double fov_h_deg, int width, int height) {
  const double half_h = fov_h_deg * M_PI / 360.0;
  return 2.0 * std::atan(std::tan(half_h) * height / width) * 180.0 / M_PI;
}

void check_fraction(const ConfigNode& node, const std::string& key, double value) {
  node.check(value >= 0.0 && value <= 1.0, key, "must be within [0, 1]");
}

void parse_laser(const ConfigNode& node, LidarLaserParams& l) {
  node.expect_map();
  l.pulse_energy = node.get<double>("pulse_energy", l.pulse_energy);
  l.gain = node.get<double>("gain", l.gain);
  l.nd_transmission = node.get<double>("nd_transmission", l.nd_transmission);
  l.radiometric_constant_counts_m2 =
      node.get<double>("radiometric_constant_counts_m2", l.radiometric_constant_counts_m2);
  l.detection_threshold_counts =
      node.get<double>("detection_threshold", l.detection_threshold_counts);
  l.saturation_level_counts = node.get<double>("saturation_level", l.saturation_level_counts);
  l.retro_gain = node.get<double>("retro_gain", l.retro_gain);
  l.retro_acceptance_deg = node.get<double>("retro_acceptance_deg", l.retro_acceptance_deg);
  for (const auto& [key, value] :
       {std::pair{"pulse_energy", l.pulse_energy},
        {"gain", l.gain},
        {"radiometric_constant_counts_m2", l.radiometric_constant_counts_m2},
        {"detection_threshold", l.detection_threshold_counts},
        {"retro_gain", l.retro_gain},
        {"retro_acceptance_deg", l.retro_acceptance_deg}}) {
    node.check(value > 0.0, key, "must be > 0");
  }
  node.check(l.nd_transmission > 0.0 && l.nd_transmission <= 1.0, "nd_transmission",
             "must be within (0, 1]");
  node.check(
      l.saturation_level_counts > l.detection_threshold_counts && l.saturation_level_counts <= 4095,
      "saturation_level", "must exceed detection_threshold and be at most 4095 (12-bit)");
  node.reject_unknown_keys();
}

void parse_noise(const ConfigNode& node, LidarNoiseParams& n) {
  node.expect_map();
  n.enabled = node.get<bool>("enabled", n.enabled);
  n.range_sigma_m = node.get<double>("range_sigma_m", n.range_sigma_m);
  n.range_sigma_per_m = node.get<double>("range_sigma_per_m", n.range_sigma_per_m);
  node.check(n.range_sigma_m >= 0.0, "range_sigma_m", "must be >= 0");
  node.check(n.range_sigma_per_m >= 0.0, "range_sigma_per_m", "must be >= 0");
  const ConfigNode walk = node.child_or_null("range_walk");
  walk.expect_map();
  n.range_walk_enabled = walk.get<bool>("enabled", n.range_walk_enabled);
  n.rise_time_s = walk.get<double>("rise_time_s", n.rise_time_s);
  walk.check(n.rise_time_s >= 0.0, "rise_time_s", "must be >= 0");
  walk.reject_unknown_keys();
  n.quantization_m = node.get<double>("quantization_m", n.quantization_m);
  node.check(n.quantization_m >= 0.0, "quantization_m", "must be >= 0 (0 = off)");
  n.dead_pixel_fraction = node.get<double>("dead_pixel_fraction", n.dead_pixel_fraction);
  check_fraction(node, "dead_pixel_fraction", n.dead_pixel_fraction);
  n.hot_pixel_fraction = node.get<double>("hot_pixel_fraction", n.hot_pixel_fraction);
  check_fraction(node, "hot_pixel_fraction", n.hot_pixel_fraction);
  n.gain_nonuniformity = node.get<double>("gain_nonuniformity", n.gain_nonuniformity);
  node.check(n.gain_nonuniformity >= 0.0 && n.gain_nonuniformity < 0.5, "gain_nonuniformity",
             "must be within [0, 0.5)");
  n.dropout_probability = node.get<double>("dropout_probability", n.dropout_probability);
  check_fraction(node, "dropout_probability", n.dropout_probability);
  node.reject_unknown_keys();
}

}  // namespace

std::vector<std::string> flash_lidar_preset_names() {
  return {"asc_128", "peregrine_32x128", "peregrine_32x128_measured"};
}

FlashLidarParams flash_lidar_preset(const std::string& name) {
  FlashLidarParams p;
  p.preset = name;
  if (name == "asc_128")
    return p;  // the struct defaults are seed 000's 128x128 camera, 30 deg lens
  p.width = 128;
  p.height = 32;
  p.fov_horizontal_deg = 15.0;
  p.fov_vertical_deg = vertical_fov_for_square_pixels(15.0, 128, 32);
  p.rate_hz = 25.0;
  if (name == "peregrine_32x128_measured") {
    p.noise.range_sigma_m = 0.2;  // seed 002: sigma 0.2 m observed at 30 m
    p.noise.range_sigma_per_m = 0.0;
  }
  return p;
}

FlashLidarParams parse_flash_lidar(const ConfigNode& item, const Scenario& scenario) {
  item.allow_keys({"name", "type"});
  std::string preset = "asc_128";
  if (item.has("preset")) preset = parse_choice(item.child("preset"), flash_lidar_preset_names());
  FlashLidarParams p = flash_lidar_preset(preset);

  const ConfigNode mount = item.child("mount");
  mount.expect_map();
  p.mount_entity = mount.require<std::string>("entity");
  const std::string entity = p.mount_entity.substr(0, p.mount_entity.find('/'));
  if (scenario.find_entity(entity) == nullptr) {
    std::vector<std::string> names;
    for (const auto& e : scenario.entities) names.push_back(e.name);
    mount.child("entity").fail("unknown entity '" + entity + "'" + did_you_mean(entity, names));
  }
  p.mount_xyz_m = mount.get<Eigen::Vector3d>("xyz_m", p.mount_xyz_m);
  p.mount_rpy_deg = mount.get<Eigen::Vector3d>("rpy_deg", p.mount_rpy_deg);
  mount.reject_unknown_keys();

  if (item.has("resolution")) {
    const ConfigNode res = item.child("resolution");
    const std::vector<double> wh = res.as_number_list();
    if (wh.size() != 2 || wh[0] != std::floor(wh[0]) || wh[1] != std::floor(wh[1]) || wh[0] < 1 ||
        wh[1] < 1 || wh[0] > 4096 || wh[1] > 4096) {
      res.fail("expected [width, height] in whole pixels, 1..4096");
    }
    p.width = static_cast<int>(wh[0]);
    p.height = static_cast<int>(wh[1]);
  }
  const bool fov_given = item.has("fov_deg");
  if (fov_given && item.child("fov_deg").yaml().IsSequence()) {
    const std::vector<double> hv = item.child("fov_deg").as_number_list();
    if (hv.size() != 2) item.child("fov_deg").fail("expected a number or [horizontal, vertical]");
    p.fov_horizontal_deg = hv[0];
    p.fov_vertical_deg = hv[1];
  } else {
    if (fov_given) p.fov_horizontal_deg = item.require<double>("fov_deg");
    p.fov_vertical_deg = vertical_fov_for_square_pixels(p.fov_horizontal_deg, p.width, p.height);
  }
  item.check(p.fov_horizontal_deg > 0 && p.fov_horizontal_deg < 170 && p.fov_vertical_deg > 0 &&
                 p.fov_vertical_deg < 170,
             "fov_deg", "field of view must be within (0, 170) degrees");
  p.rate_hz = item.get<double>("rate_hz", p.rate_hz);
  const double steps = 1.0 / (p.rate_hz * scenario.physics.dt_s);
  item.check(
      p.rate_hz > 0 && steps >= 1.0 - 1e-9 && std::abs(steps - std::round(steps)) < 1e-6, "rate_hz",
      "must divide the physics rate 1/dt_s = " + std::to_string(1.0 / scenario.physics.dt_s) +
          " Hz");
  p.min_range_m = item.get<double>("min_range_m", p.min_range_m);
  p.max_range_m = item.get<double>("max_range_m", p.max_range_m);
  item.check(p.min_range_m > 0.0, "min_range_m", "must be > 0");
  item.check(p.max_range_m > p.min_range_m, "max_range_m", "must exceed min_range_m");
  const ConfigNode distortion = item.child_or_null("distortion");
  distortion.expect_map();
  p.k1 = distortion.get<double>("k1", p.k1);
  p.k2 = distortion.get<double>("k2", p.k2);
  distortion.check(std::abs(p.k1) < 1.0 && std::abs(p.k2) < 1.0, "k1",
                   "|k1| and |k2| must be below 1");
  distortion.reject_unknown_keys();
  parse_laser(item.child_or_null("laser"), p.laser);
  parse_noise(item.child_or_null("noise"), p.noise);
  p.record = item.get<bool>("record", p.record);
  p.record_every = item.get<std::int64_t>("record_every", p.record_every);
  item.check(p.record_every >= 1, "record_every", "must be at least 1 (every frame)");
  return p;
}

YAML::Node flash_lidar_to_yaml(const FlashLidarParams& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["preset"] = p.preset;
  n["mount"]["entity"] = p.mount_entity;
  n["mount"]["xyz_m"] = vector_node(p.mount_xyz_m);
  n["mount"]["rpy_deg"] = vector_node(p.mount_rpy_deg);
  YAML::Node resolution(YAML::NodeType::Sequence);
  resolution.push_back(p.width);
  resolution.push_back(p.height);
  resolution.SetStyle(YAML::EmitterStyle::Flow);
  n["resolution"] = resolution;
  YAML::Node fov(YAML::NodeType::Sequence);
  fov.push_back(number_node(p.fov_horizontal_deg));
  fov.push_back(number_node(p.fov_vertical_deg));
  fov.SetStyle(YAML::EmitterStyle::Flow);
  n["fov_deg"] = fov;
  n["rate_hz"] = number_node(p.rate_hz);
  n["min_range_m"] = number_node(p.min_range_m);
  n["max_range_m"] = number_node(p.max_range_m);
  n["distortion"]["k1"] = number_node(p.k1);
  n["distortion"]["k2"] = number_node(p.k2);
  const LidarLaserParams& l = p.laser;
  n["laser"]["pulse_energy"] = number_node(l.pulse_energy);
  n["laser"]["gain"] = number_node(l.gain);
  n["laser"]["nd_transmission"] = number_node(l.nd_transmission);
  n["laser"]["radiometric_constant_counts_m2"] = number_node(l.radiometric_constant_counts_m2);
  n["laser"]["detection_threshold"] = number_node(l.detection_threshold_counts);
  n["laser"]["saturation_level"] = number_node(l.saturation_level_counts);
  n["laser"]["retro_gain"] = number_node(l.retro_gain);
  n["laser"]["retro_acceptance_deg"] = number_node(l.retro_acceptance_deg);
  const LidarNoiseParams& z = p.noise;
  n["noise"]["enabled"] = z.enabled;
  n["noise"]["range_sigma_m"] = number_node(z.range_sigma_m);
  n["noise"]["range_sigma_per_m"] = number_node(z.range_sigma_per_m);
  n["noise"]["range_walk"]["enabled"] = z.range_walk_enabled;
  n["noise"]["range_walk"]["rise_time_s"] = number_node(z.rise_time_s);
  n["noise"]["quantization_m"] = number_node(z.quantization_m);
  n["noise"]["dead_pixel_fraction"] = number_node(z.dead_pixel_fraction);
  n["noise"]["hot_pixel_fraction"] = number_node(z.hot_pixel_fraction);
  n["noise"]["gain_nonuniformity"] = number_node(z.gain_nonuniformity);
  n["noise"]["dropout_probability"] = number_node(z.dropout_probability);
  n["record"] = p.record;
  n["record_every"] = p.record_every;
  return n;
}

FlashLidarParams flash_lidar_from_yaml(const YAML::Node& n) {
  FlashLidarParams p;
  p.preset = n["preset"].as<std::string>();
  p.mount_entity = n["mount"]["entity"].as<std::string>();
  for (int i = 0; i < 3; ++i) {
    p.mount_xyz_m[i] = n["mount"]["xyz_m"][i].as<double>();
    p.mount_rpy_deg[i] = n["mount"]["rpy_deg"][i].as<double>();
  }
  p.width = n["resolution"][0].as<int>();
  p.height = n["resolution"][1].as<int>();
  p.fov_horizontal_deg = n["fov_deg"][0].as<double>();
  p.fov_vertical_deg = n["fov_deg"][1].as<double>();
  p.rate_hz = n["rate_hz"].as<double>();
  p.min_range_m = n["min_range_m"].as<double>();
  p.max_range_m = n["max_range_m"].as<double>();
  p.k1 = n["distortion"]["k1"].as<double>();
  p.k2 = n["distortion"]["k2"].as<double>();
  const YAML::Node l = n["laser"];
  p.laser.pulse_energy = l["pulse_energy"].as<double>();
  p.laser.gain = l["gain"].as<double>();
  p.laser.nd_transmission = l["nd_transmission"].as<double>();
  p.laser.radiometric_constant_counts_m2 = l["radiometric_constant_counts_m2"].as<double>();
  p.laser.detection_threshold_counts = l["detection_threshold"].as<double>();
  p.laser.saturation_level_counts = l["saturation_level"].as<double>();
  p.laser.retro_gain = l["retro_gain"].as<double>();
  p.laser.retro_acceptance_deg = l["retro_acceptance_deg"].as<double>();
  const YAML::Node z = n["noise"];
  p.noise.enabled = z["enabled"].as<bool>();
  p.noise.range_sigma_m = z["range_sigma_m"].as<double>();
  p.noise.range_sigma_per_m = z["range_sigma_per_m"].as<double>();
  p.noise.range_walk_enabled = z["range_walk"]["enabled"].as<bool>();
  p.noise.rise_time_s = z["range_walk"]["rise_time_s"].as<double>();
  p.noise.quantization_m = z["quantization_m"].as<double>();
  p.noise.dead_pixel_fraction = z["dead_pixel_fraction"].as<double>();
  p.noise.hot_pixel_fraction = z["hot_pixel_fraction"].as<double>();
  p.noise.gain_nonuniformity = z["gain_nonuniformity"].as<double>();
  p.noise.dropout_probability = z["dropout_probability"].as<double>();
  p.record = n["record"].as<bool>();
  p.record_every = n["record_every"].as<std::int64_t>();
  return p;
}

}  // namespace vtr
