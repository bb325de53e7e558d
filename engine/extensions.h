// Registries of the built-in model, sensor and pipeline types that scenarios refer to by name.
// The engine owns the registries; models/, sensors/ and later folders register into them, so the
// engine never depends on them (DESIGN.md layering).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/config_node.h"
#include "engine/scenario.h"
#include "engine/sim_pipeline.h"
#include "engine/sim_sensor.h"

namespace vtr {

class World;

/// A built-in `model:` type.
struct ModelType {
  std::string name;         ///< the YAML `model:` value
  std::string description;  ///< one line for `vtr scenarios` / error messages
  /// Validates the entity's `params` mapping against the scenario loaded so far (materials and
  /// the entities above are known) and returns the typed params with every default filled in
  /// (normally resolve_params<P> over the type's visit_params).
  std::function<ParamSet(const ConfigNode& params, const Scenario& scenario)> resolve_params;
  /// Every key of `params` with unit, default, bounds and doc (`vtr describe`).
  std::function<std::vector<ParamRow>()> describe;
  /// Adds the model's bodies (named "ENTITY/PART"), constraints and force callbacks.
  std::function<void(const EntitySpec& entity, const Scenario& scenario, World& world)> build;
  /// The PART names (without "ENTITY/") of exactly the bodies `build` adds for these resolved
  /// params, in build order. The loader stores them in EntitySpec::parts, so that a mount on a
  /// part the model does not have is refused at load time. Optional: unset = not known.
  std::function<std::vector<std::string>(const ParamSet& params)> parts;
  /// Only for a model that flies the world frame through the air (a tanker, see
  /// AirMass::set_frame_motion): the true airspeed its resolved params give, m/s. The loader uses
  /// it to refuse Dryden turbulence without a mean airspeed before the run.
  std::function<double(const ParamSet& params)> frame_airspeed_mps;
};

/// A `sensors[]` or `pipelines[]` type.
struct ComponentType {
  std::string name;         ///< the YAML `type:` value
  std::string description;  ///< one line
  /// Validates the whole list item (name and type are already read) against the scenario loaded
  /// so far (entities and sensors before it are known); returns every other key as the type's
  /// typed parameters, resolved (normally resolve_params<P> with other_keys {"name", "type"}).
  std::function<ParamSet(const ConfigNode& item, const Scenario& scenario)> resolve;
  /// Every key besides name and type, with unit, default, bounds and doc (`vtr describe`).
  std::function<std::vector<ParamRow>()> describe;
  /// Sensors: the output kinds published (e.g. "lidar_frame"); a pipeline's `sensor:` must name
  /// a sensor that has the kinds it needs.
  std::vector<std::string> outputs;
  /// Pipelines: the files each writes at the run directory's root (e.g. "estimates.csv"); the
  /// loader refuses a second pipeline that would write a file an earlier one writes.
  std::vector<std::string> run_files;
  /// Sensors only: creates the run-time instance (the world is fully built).
  std::function<std::unique_ptr<SimSensor>(const SensorSpec& spec, const World& world,
                                           SensorRuntime& runtime)>
      create_sensor;
  /// Pipelines only: creates the run-time instance (the world and the sensors exist).
  std::function<std::unique_ptr<SimPipeline>(const PipelineSpec& spec, World& world,
                                             PipelineRuntime& runtime)>
      create_pipeline;
};

/// Fills a model type's resolve_params and describe from P's visit_params (engine/params.h).
template <class P>
void declare_params(ModelType& type, P defaults = P{}) {
  type.resolve_params = [defaults](const ConfigNode& params, const Scenario& scenario) {
    return resolve_params(params, scenario, defaults);
  };
  type.describe = [defaults] { return describe_params(defaults); };
}

/// Fills a sensor or pipeline type's resolve and describe from P's visit_params: every key of
/// the list item besides name and type.
template <class P>
void declare_params(ComponentType& type, P defaults = P{}) {
  type.resolve = [defaults](const ConfigNode& item, const Scenario& scenario) {
    return resolve_params(item, scenario, defaults, {"name", "type"});
  };
  type.describe = [defaults] { return describe_params(defaults); };
}

/// Name -> type table with "did you mean" lookups.
template <class T>
class TypeRegistry {
 public:
  /// Adds a type. Precondition: the name is new.
  void add(T type) { types_.emplace(type.name, std::move(type)); }
  /// The type with this name, or nullptr.
  const T* find(const std::string& name) const {
    const auto it = types_.find(name);
    return it == types_.end() ? nullptr : &it->second;
  }
  /// All names, sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, type] : types_) out.push_back(name);
    return out;
  }

 private:
  std::map<std::string, T> types_;
};

/// Every extension point a scenario can name.
struct Extensions {
  TypeRegistry<ModelType> models;
  TypeRegistry<ComponentType> sensors;
  TypeRegistry<ComponentType> pipelines;
};

}  // namespace vtr
