// Physics step cost of the shipped scenarios (Google Benchmark). Run through bench/run.
#include <benchmark/benchmark.h>

#include <string>

#include "engine/scenario_loader.h"
#include "engine/shipped_scenarios.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "models/builtin_models.h"
#include "pipelines/builtin_pipelines.h"
#include "sensors/builtin_sensors.h"

namespace {

vtr::Scenario load_shipped(const char* name, const vtr::Extensions& extensions) {
  return vtr::load_shipped_scenario(*vtr::find_shipped_scenario(name), {}, extensions);
}

// Times World::step() (dt_s of physics, all substeps) of the scenario's world.
void time_world_steps(benchmark::State& state, const vtr::Scenario& scenario,
                      const vtr::Extensions& extensions) {
  vtr::World world(scenario.physics);
  vtr::spawn_entities(scenario, extensions, world);
  for (auto _ : state) {
    world.step();
    benchmark::DoNotOptimize(world.step_index());
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * scenario.physics.dt_s, benchmark::Counter::kIsRate);
}

// One World::step() of a shipped scenario (its sensors and pipelines are parsed, not run).
void BM_PhysicsStep(benchmark::State& state, const char* scenario_name) {
  vtr::Extensions extensions;
  vtr::register_builtin_models(extensions);
  vtr::register_builtin_sensors(extensions);
  vtr::register_builtin_pipelines(extensions);
  const vtr::Scenario scenario = load_shipped(scenario_name, extensions);
  time_world_steps(state, scenario, extensions);
}

// One World::step() of the RflySimAAR hose and drogue behind a tanker with N links (calm air,
// no receiver): the aerodynamic loads of every link, the drogue drag and N + 1 ball joints. At
// N = 40 the solver runs the 100 iterations the chain needs (README, hose_drogue).
void BM_HoseDrogueStep(benchmark::State& state) {
  vtr::Extensions extensions;
  vtr::register_builtin_models(extensions);
  const auto links = state.range(0);
  const std::string text = "name: hose_bench\nphysics: {dt_s: 0.002, solver_iterations: " +
                           std::to_string(links > 10 ? 100 : 10) +
                           "}\nentities:\n  - {name: tanker, model: tanker}\n"
                           "  - {name: hose, model: hose_drogue, params: {tanker: tanker, links: " +
                           std::to_string(links) + "}}\n";
  const vtr::Scenario scenario = vtr::load_scenario_text(text, "<hose bench>", ".", {}, extensions);
  time_world_steps(state, scenario, extensions);
}

BENCHMARK(BM_HoseDrogueStep)->Name("physics_step/hose_drogue")->ArgName("links")->Arg(10)->Arg(40);
// The 30 deg ground test's world (room, robot, drogue), without its pipeline and sensor.
BENCHMARK_CAPTURE(BM_PhysicsStep, ground_test_fov30, "ground_test_fov30");
BENCHMARK_CAPTURE(BM_PhysicsStep, falling_bodies, "falling_bodies");
BENCHMARK_CAPTURE(BM_PhysicsStep, mesh_drop, "mesh_drop");
BENCHMARK_CAPTURE(BM_PhysicsStep, conference_room, "conference_room");

}  // namespace

BENCHMARK_MAIN();
