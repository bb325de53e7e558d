#include "onboard/onboard_config.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <vector>

namespace vtr {
namespace {

using nlohmann::json;

// One archive walks a struct's keys in both directions (as Drake's Serialize does), so each key is
// listed once: writing fills a JSON object, reading takes values out of one and refuses the keys
// it was not asked for.
class JsonArchive {
 public:
  explicit JsonArchive(json* out) : objects_{out} {}
  JsonArchive(const json* in, std::string file) : file_(std::move(file)), in_{in} {}

  bool reading() const { return !in_.empty(); }

  void number(const char* key, double& value, double lo = -HUGE_VAL, double hi = HUGE_VAL) {
    if (!reading()) {
      put(key, std::isfinite(value) ? json(value)
                                    : json(std::isnan(value) ? "nan"
                                           : value > 0       ? "inf"
                                                             : "-inf"));
      return;
    }
    const json* v = get(key);
    if (v == nullptr) return;
    double x = 0;
    if (v->is_number()) {
      x = v->get<double>();
    } else if (v->is_string() && (*v == "inf" || *v == "-inf" || *v == "nan")) {
      x = *v == "nan"   ? std::numeric_limits<double>::quiet_NaN()
          : *v == "inf" ? HUGE_VAL
                        : -HUGE_VAL;
    } else {
      fail(key, "expected a number");
    }
    if (!(x >= lo && x <= hi))
      fail(key, "expected a number in [" + text_of(lo) + ", " + text_of(hi) + "]");
    value = x;
  }
  template <typename Int>
  void integer(const char* key, Int& value, long long lo, long long hi) {
    if (!reading()) return put(key, json(static_cast<long long>(value)));
    const json* v = get(key);
    if (v == nullptr) return;
    if (!v->is_number_integer()) fail(key, "expected an integer");
    const long long x = v->is_number_unsigned()
                            ? static_cast<long long>(std::min<unsigned long long>(
                                  v->get<unsigned long long>(), 1ull << 62))
                            : v->get<long long>();
    if (x < lo || x > hi)
      fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    value = static_cast<Int>(x);
  }
  void flag(const char* key, bool& value) {
    if (!reading()) return put(key, json(value));
    const json* v = get(key);
    if (v == nullptr) return;
    if (!v->is_boolean()) fail(key, "expected true or false");
    value = v->get<bool>();
  }
  void text(const char* key, std::string& value, const std::vector<std::string>& options = {}) {
    if (!reading()) return put(key, json(value));
    const json* v = get(key);
    if (v == nullptr) return;
    if (!v->is_string()) fail(key, "expected a string");
    std::string s = v->get<std::string>();
    if (!options.empty() && std::find(options.begin(), options.end(), s) == options.end()) {
      std::string list;
      for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
      fail(key, "expected one of " + list + ", got '" + s + "'");
    }
    value = std::move(s);
  }
  template <std::size_t N>
  void numbers(const char* key, std::array<double, N>& value) {
    if (!reading()) return put(key, json(value));
    const json* v = get(key);
    if (v == nullptr) return;
    if (!v->is_array() || v->size() != N)
      fail(key, "expected a list of " + std::to_string(N) + " numbers");
    for (std::size_t i = 0; i < N; ++i) {
      if (!(*v)[i].is_number()) fail(key, "expected a list of " + std::to_string(N) + " numbers");
      value[i] = (*v)[i].get<double>();
    }
  }
  void endpoint(const char* key, UdpEndpoint& value) {
    group(key, [&] {
      text("address", value.address);
      if (reading() && !is_ipv4_address(value.address))
        fail("address", "expected an IPv4 address such as 127.0.0.1, got '" + value.address + "'");
      integer("port", value.port, 0, 65535);
    });
  }
  void group(const char* key, const std::function<void()>& body) {
    if (!reading()) {
      json& child = (*objects_.back())[key] = json::object();
      objects_.push_back(&child);
      body();
      objects_.pop_back();
      return;
    }
    const json* v = get(key);
    if (v == nullptr) return;
    if (!v->is_object()) fail(key, "expected a mapping");
    path_.push_back(key);
    in_.push_back(v);
    seen_.emplace_back();
    body();
    finish_object();
    seen_.pop_back();
    in_.pop_back();
    path_.pop_back();
  }
  // Reading: the keys of the current object that no visit asked for.
  void finish_object() {
    for (auto it = in_.back()->begin(); it != in_.back()->end(); ++it) {
      if (seen_.back().count(it.key()) == 0) fail(it.key().c_str(), "unknown key");
    }
  }
  void begin_root() {
    if (!reading()) return;
    if (!in_.back()->is_object()) throw OnboardConfigError(file_ + ": expected a JSON object");
    seen_.emplace_back();
  }

 private:
  void put(const char* key, json value) { (*objects_.back())[key] = std::move(value); }
  const json* get(const char* key) {
    seen_.back().insert(key);
    auto it = in_.back()->find(key);
    return it == in_.back()->end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const char* key, const std::string& what) const {
    std::string dotted;
    for (const std::string& p : path_) dotted += p + ".";
    throw OnboardConfigError(file_ + ": " + dotted + key + ": " + what);
  }
  static std::string text_of(double x) {
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return json(x).dump();
  }

  std::string file_;
  std::vector<json*> objects_;
  std::vector<const json*> in_;
  std::vector<std::set<std::string>> seen_;
  std::vector<std::string> path_;
};

void visit(JsonArchive& a, PidGains& g) {
  a.number("kp", g.kp);
  a.number("ki", g.ki);
  a.number("kd", g.kd);
  a.number("derivative_filter_tau_s", g.derivative_filter_tau_s, 0);
  a.number("output_min", g.output_min);
  a.number("output_max", g.output_max);
}

void visit(JsonArchive& a, DrogueCentreParams& p) {
  a.number("intensity_floor_counts", p.intensity_floor_counts, 0);
  a.number("intensity_at_1m_counts", p.intensity_at_1m_counts, 0);
  a.number("intensity_cap_counts", p.intensity_cap_counts, 0);
  a.integer("min_pixels", p.min_pixels, 3, 1 << 24);
  std::string method = circle_fit_method_name(p.method);
  std::vector<std::string> methods;
  for (CircleFitMethod m : all_circle_fit_methods()) methods.push_back(circle_fit_method_name(m));
  a.text("method", method, methods);
  for (CircleFitMethod m : all_circle_fit_methods())
    if (circle_fit_method_name(m) == method) p.method = m;
  a.flag("ransac_centre", p.ransac_centre);
  a.number("ransac_centre_tolerance_px", p.ransac_centre_tolerance_px, 0);
  a.flag("ransac_range", p.ransac_range);
  a.number("ransac_range_tolerance_m", p.ransac_range_tolerance_m, 0);
  a.integer("ransac_iterations", p.ransac_iterations, 1, 1000000);
  a.integer("clipped_border_pixels", p.clipped_border_pixels, 0, 1 << 24);
  a.number("clipped_edge_tolerance_px", p.clipped_edge_tolerance_px, 0);
  a.integer("clipped_edge_iterations", p.clipped_edge_iterations, 1, 1000000);
  a.integer("ransac_seed", p.ransac_seed, 0, 0xFFFFFFFFll);
}

void visit(JsonArchive& a, GroundTestGuidanceParams& g) {
  a.flag("tracking", g.tracking);
  a.number("trail_distance_m", g.trail_distance_m, 0);
  a.number("precontact_distance_m", g.precontact_distance_m, 0);
  a.number("cruise_speed_mps", g.cruise_speed_mps, 0);
  a.number("braking_mps2", g.braking_mps2, 0);
  a.number("station_tolerance_m", g.station_tolerance_m, 0);
  a.number("settle_s", g.settle_s, 0);
  a.number("closure_speed_mps", g.closure_speed_mps, 0);
  a.number("distance_threshold_m", g.distance_threshold_m, 0);
  a.number("hold_speed_mps", g.hold_speed_mps, 0);
  a.number("hold_ahead_m", g.hold_ahead_m, 0);
  a.number("smoothing_time_s", g.smoothing_time_s, 0);
  a.flag("average_from_precontact", g.average_from_precontact);
  a.number("capture_margin_m", g.capture_margin_m, 0);
  a.group("pan", [&] { visit(a, g.pan); });
  a.group("lift", [&] { visit(a, g.lift); });
  a.group("yaw", [&] { visit(a, g.yaw); });
}

void visit(JsonArchive& a, ProbeDrogueGuidanceParams& g) {
  a.number("precontact_distance_m", g.precontact_distance_m, 0);
  a.number("station_tolerance_m", g.station_tolerance_m, 0);
  a.number("settle_s", g.settle_s, 0);
  a.number("closure_speed_mps", g.closure_speed_mps, 0);
  a.number("approach_speed_mps", g.approach_speed_mps, 0);
  a.number("along_gain_per_s", g.along_gain_per_s, 0);
  a.number("push_in_s", g.push_in_s, 0);
  a.number("drogue_period_s", g.drogue_period_s, 0.5, 100);
  a.number("drogue_damping_ratio", g.drogue_damping_ratio, 0, 5);
  a.number("drogue_force_sigma_mps2", g.drogue_force_sigma_mps2, 0);
  a.number("drogue_force_time_s", g.drogue_force_time_s, 0.01, 100);
  a.number("drogue_accel_psd_m2ps3", g.drogue_accel_psd_m2ps3, 0);
  a.number("drogue_drift_psd_m2ps", g.drogue_drift_psd_m2ps, 0);
  a.number("cross_sigma_m", g.cross_sigma_m, 0);
  a.number("range_sigma_m", g.range_sigma_m, 0);
  a.number("lead_time_s", g.lead_time_s, 0);
  a.number("receiver_time_constant_s", g.receiver_time_constant_s, 0);
  a.number("max_accel_mps2", g.max_accel_mps2, 0);
  a.number("max_jerk_mps3", g.max_jerk_mps3, 0);
  a.number("track_bandwidth_radps", g.track_bandwidth_radps, 0);
  a.number("track_damping_ratio", g.track_damping_ratio, 0);
  a.number("along_velocity_gain_per_s", g.along_velocity_gain_per_s, 0);
  a.number("push_gate_m", g.push_gate_m, 0);
  a.number("push_accel_fraction", g.push_accel_fraction, 0);
  a.number("abort_cross_error_m", g.abort_cross_error_m, 0);
  a.number("abort_distance_m", g.abort_distance_m, 0);
}

void visit(JsonArchive& a, OnboardConfig& c) {
  a.text("program", c.program, {"drogue_ground_test", "probe_drogue_approach"});
  a.text("clock", c.clock, {"lockstep", "wall"});
  a.number("frame_wait_s", c.frame_wait_s, 0.001, 60);
  a.number("idle_timeout_s", c.idle_timeout_s, 0.01, 86400);
  a.group("camera", [&] {
    OnboardCameraConfig& k = c.camera;
    a.endpoint("camera", k.camera);
    a.endpoint("local", k.local);
    a.integer("width", k.width, 1, 4096);
    a.integer("height", k.height, 1, 4096);
    a.integer("packets_per_frame", k.packets_per_frame, 1, 1024);
    a.number("rate_hz", k.rate_hz, 0.01, 10000);
    a.numbers("K", k.K);
    a.numbers("distortion", k.distortion);
    a.number("fov_horizontal_rad", k.fov_horizontal_rad, 0, M_PI);
    a.number("fov_vertical_rad", k.fov_vertical_rad, 0, M_PI);
  });
  a.group("vehicle", [&] {
    a.text("link", c.vehicle.link, {"udp", "serial"});
    a.endpoint("address", c.vehicle.address);
    a.text("device", c.vehicle.device);
    a.integer("baud", c.vehicle.baud, 9600, 4000000);
  });
  a.group("perception", [&] { visit(a, c.perception); });
  if (c.program == "drogue_ground_test") {
    a.group("guidance", [&] { visit(a, c.guidance); });
  } else {
    a.group("guidance", [&] { visit(a, c.probe_guidance); });
  }
}

}  // namespace

OnboardConfig parse_onboard_config(const std::string& json_text, const std::string& file) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    // The byte offset of the error as a line number: count the newlines before it.
    const std::size_t at = std::min<std::size_t>(e.byte, json_text.size());
    const long line = 1 + std::count(json_text.begin(), json_text.begin() + at, '\n');
    throw OnboardConfigError(file + ":" + std::to_string(line) + ": not valid JSON");
  }
  OnboardConfig config;
  JsonArchive a(&root, file);
  a.begin_root();
  visit(a, config);
  a.finish_object();
  if (config.vehicle.link == "serial" && config.vehicle.device.empty())
    throw OnboardConfigError(file + ": vehicle.device: a serial link needs a device path");
  const long long pixels = static_cast<long long>(config.camera.width) * config.camera.height;
  if ((pixels + config.camera.packets_per_frame - 1) / config.camera.packets_per_frame * 4 + 16 >
      65507)
    throw OnboardConfigError(
        file + ": camera.packets_per_frame: " + std::to_string(config.camera.packets_per_frame) +
        " packets cannot carry a " + std::to_string(config.camera.width) + "x" +
        std::to_string(config.camera.height) + " frame in UDP datagrams (65507 bytes at most)");
  return config;
}

std::string onboard_config_json(const OnboardConfig& config) {
  json root = json::object();
  OnboardConfig copy = config;
  JsonArchive a(&root);
  visit(a, copy);
  return root.dump(2) + "\n";
}

void apply_camera_geometry(const OnboardCameraConfig& camera, FlashLidarFrame& frame) {
  frame.width = camera.width;
  frame.height = camera.height;
  frame.K = camera.K;
  frame.distortion = camera.distortion;
  frame.fov_horizontal_rad = camera.fov_horizontal_rad;
  frame.fov_vertical_rad = camera.fov_vertical_rad;
}

}  // namespace vtr
