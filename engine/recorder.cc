#include "engine/recorder.h"

#include <cmath>

#include "engine/air_mass.h"
#include "engine/number_format.h"
#include "engine/scenario_writer.h"

namespace vtr {

const char* vtr_version() {
  return VTR_VERSION;
}

RunRecorder::RunRecorder(const std::string& run_dir, const Scenario& scenario, const World& world)
    : run_dir_(run_dir),
      scenario_(scenario),
      truth_(run_dir + "/truth.csv"),
      events_(run_dir + "/events.jsonl") {
  write_file_atomic(run_dir_ + "/scenario.resolved.yaml", write_scenario_yaml(scenario));
  std::ostream& out = truth_.stream();
  out << "t_s";
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    if (world.body_kind(i) == BodyKind::kStatic) continue;
    recorded_bodies_.push_back(i);
    const std::string& b = world.body_name(i);
    for (const char* column :
         {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz", "vx_mps", "vy_mps", "vz_mps"}) {
      out << ',' << b << '.' << column;
    }
  }
  // The environment's turbulence at the world origin, world axes (zero in still air).
  out << ",air.u_mps,air.v_mps,air.w_mps\n";
}

void RunRecorder::record_truth(const World& world) {
  std::ostream& out = truth_.stream();
  out << format_number(world.time_s());
  for (const std::size_t i : recorded_bodies_) {
    const BodyState s = world.state(i);
    Eigen::Quaterniond q = s.q_WB.normalized();
    if (q.w() < 0) q.coeffs() *= -1.0;  // one sign per orientation: qw >= 0
    const double values[] = {s.p_WB_m.x(),   s.p_WB_m.y(),  s.p_WB_m.z(), q.w(),
                             q.x(),          q.y(),         q.z(),        s.v_WB_mps.x(),
                             s.v_WB_mps.y(), s.v_WB_mps.z()};
    for (const double v : values) out << ',' << format_number(v);
  }
  const auto air = world.port<AirMass>("air");
  const Eigen::Vector3d gust = air ? air->gust_W_mps() : Eigen::Vector3d::Zero();
  out << ',' << format_number(gust.x()) << ',' << format_number(gust.y()) << ','
      << format_number(gust.z()) << '\n';
}

void RunRecorder::record_event(double t_s, const std::string& type, const nlohmann::json& fields) {
  nlohmann::json line = {{"t_s", t_s}, {"type", type}};
  line.update(fields);
  events_.stream() << line.dump() << '\n';
}

void RunRecorder::finish(RunSummary& summary) {
  // A write that failed makes the run an error, said in events.jsonl (when it can still be
  // written) and in summary.json; the file cut short keeps its .partial name.
  const auto note_write_error = [&](const WriteError& failure) {
    if (summary.outcome != "error") summary.message = failure.what();
    summary.outcome = "error";
  };
  try {
    truth_.commit();
  } catch (const WriteError& failure) {
    note_write_error(failure);
    record_event(summary.sim_time_s, "error", {{"message", summary.message}});
  }
  record_event(summary.sim_time_s, "run_end", {{"outcome", summary.outcome}});
  try {
    events_.commit();
  } catch (const WriteError& failure) {
    note_write_error(failure);
  }
  nlohmann::json j;
  j["vtr_version"] = vtr_version();
  j["scenario"] = scenario_.name;
  j["description"] = scenario_.description;
  j["seed"] = scenario_.seed;
  j["sim_time_s"] = summary.sim_time_s;
  j["wall_time_s"] = summary.wall_time_s;
  j["real_time_factor"] = summary.wall_time_s > 0 ? summary.sim_time_s / summary.wall_time_s : 0.0;
  j["steps"] = summary.steps;
  j["outcome"] = summary.outcome;
  j["message"] = summary.message;
  j["metrics"] = summary.metrics;
  j["frames"] = summary.frames;
  j["warnings"] = summary.warnings;
  write_file_atomic(run_dir_ + "/summary.json", j.dump(2) + "\n");
}

}  // namespace vtr
