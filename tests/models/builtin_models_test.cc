// The built-in model registry (models/builtin_models.h): exactly the shipped `model:` types, each
// complete, and each type's declared parameters describable and consistent with what resolving
// the defaults emits.
#include "models/builtin_models.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "engine/input_error.h"
#include "engine/params.h"
#include "engine/scenario_loader.h"
#include "engine/shipped_scenarios.h"
#include "engine/spawn.h"
#include "engine/world.h"
#include "tests/test_support.h"

namespace vtr {
namespace builtin_models_test {

Extensions registered() {
  Extensions e;
  register_builtin_models(e);
  return e;
}

// The scenario loaded "so far" when a model's params are resolved: the default material and a
// tanker above (hose_drogue must name one).
Scenario scenario_so_far() {
  Scenario s;
  s.materials["default"] = MaterialSpec{};
  EntitySpec tanker;
  tanker.name = "tanker";
  tanker.model = "tanker";
  s.entities.push_back(tanker);
  return s;
}

ConfigNode params_node(const std::string& yaml) {
  auto doc = std::make_shared<ConfigDocument>();
  doc->file = "test.yaml";
  return ConfigNode(YAML::Load(yaml), "entities.x.params", doc);
}

// The minimal params mapping of each type: its required keys only.
std::string minimal_params(const std::string& type) {
  if (type == "refuelling_boom") return "{mount: {entity: tanker/body}}";
  return type == "hose_drogue" || type == "c12_receiver" ? "{tanker: tanker}" : "{}";
}

TEST(BuiltinModels, RegistersExactlyTheShippedModelTypes) {
  const Extensions e = registered();
  const std::vector<std::string> expected = {
      "b737_refuel_panel", "c12_receiver",      "checkerboard",
      "conference_room",   "ground_robot",      "hose_drogue",
      "ma3_drogue",        "mock_drogue",       "multicopter",
      "pseudo_receiver",   "receiver_aircraft", "refuelling_adaptor",
      "refuelling_boom",   "robot_arm",         "tanker"};
  EXPECT_EQ(e.models.names(), expected);
  // Models only: sensors and pipelines register elsewhere.
  EXPECT_TRUE(e.sensors.names().empty());
  EXPECT_TRUE(e.pipelines.names().empty());
  EXPECT_EQ(e.models.find("tankr"), nullptr);
  EXPECT_EQ(e.models.find("Tanker"), nullptr);
}

TEST(BuiltinModels, EveryTypeIsComplete) {
  const Extensions e = registered();
  for (const std::string& name : e.models.names()) {
    const ModelType* type = e.models.find(name);
    ASSERT_NE(type, nullptr) << name;
    EXPECT_EQ(type->name, name);
    EXPECT_FALSE(type->description.empty()) << name;
    EXPECT_TRUE(static_cast<bool>(type->resolve_params)) << name;
    EXPECT_TRUE(static_cast<bool>(type->describe)) << name;
    EXPECT_TRUE(static_cast<bool>(type->build)) << name;
    EXPECT_TRUE(static_cast<bool>(type->parts)) << name;  // mounts on parts are checked at load
  }
}

TEST(BuiltinModels, EveryDeclaredParameterIsDescribed) {
  const Extensions e = registered();
  for (const std::string& name : e.models.names()) {
    const std::vector<ParamRow> rows = e.models.find(name)->describe();
    EXPECT_FALSE(rows.empty()) << name;
    std::set<std::string> keys;
    for (const ParamRow& row : rows) {
      EXPECT_FALSE(row.key.empty()) << name;
      EXPECT_TRUE(keys.insert(row.key).second) << name << ": " << row.key << " listed twice";
      EXPECT_FALSE(row.type.empty()) << name << "." << row.key;
      EXPECT_FALSE(row.doc.empty()) << name << "." << row.key;
      // Keys are written with their unit (DESIGN.md): a key ending in a unit suffix says so.
      for (const auto& [suffix, unit] :
           {std::pair{"_m", "m"}, std::pair{"_mps", "m/s"}, std::pair{"_deg", "deg"},
            std::pair{"_hz", "Hz"}, std::pair{"_kg", "kg"}, std::pair{"_s", "s"}}) {
        const std::string s = suffix;
        if (row.key.size() > s.size() && row.key.ends_with(s) && row.type == "number") {
          EXPECT_EQ(row.unit, unit) << name << "." << row.key;
        }
      }
    }
  }
}

TEST(BuiltinModels, DescribedDefaultsAreWhatResolvingEmptyParamsGives) {
  const Extensions e = registered();
  const Scenario scenario = scenario_so_far();
  for (const std::string& name : e.models.names()) {
    const ModelType* type = e.models.find(name);
    ParamSet resolved;
    ASSERT_NO_THROW(resolved = type->resolve_params(params_node(minimal_params(name)), scenario))
        << name;
    const YAML::Node yaml = resolved.yaml();
    ASSERT_TRUE(yaml.IsMap()) << name;
    std::set<std::string> emitted;
    test::dotted_keys(yaml, "", emitted);
    std::set<std::string> described;
    for (const ParamRow& row : type->describe()) {
      // An optional number without a default is left out of the resolved YAML.
      if (row.type == "number (optional)" && row.default_value.empty()) continue;
      described.insert(row.key);
      const YAML::Node value = test::node_at_path(yaml, row.key);
      ASSERT_TRUE(value.IsDefined()) << name << "." << row.key;
      if (row.type == "number" || row.type == "integer") {
        EXPECT_DOUBLE_EQ(value.as<double>(), YAML::Load(row.default_value).as<double>())
            << name << "." << row.key << " described " << row.default_value;
      } else if (row.type == "bool" || row.type == "material" || row.type == "choice" ||
                 row.type == "text") {
        EXPECT_EQ(value.as<std::string>(), row.default_value) << name << "." << row.key;
      } else if (row.type == "[x, y, z]") {
        const YAML::Node described_value = YAML::Load(row.default_value);
        ASSERT_TRUE(described_value.IsSequence() && value.IsSequence()) << name << "." << row.key;
        ASSERT_EQ(value.size(), 3u);
        ASSERT_EQ(described_value.size(), 3u);
        for (std::size_t i = 0; i < 3; ++i)
          EXPECT_DOUBLE_EQ(value[i].as<double>(), described_value[i].as<double>())
              << name << "." << row.key << "[" << i << "]";
      }
    }
    EXPECT_EQ(described, emitted) << name;
  }
}

TEST(BuiltinModels, ResolvingRejectsAnUnknownKeyAtItsPath) {
  const Extensions e = registered();
  const Scenario scenario = scenario_so_far();
  for (const std::string& name : e.models.names()) {
    std::string params = minimal_params(name);
    params.insert(params.size() - 1, params == "{}" ? "bogus_key: 1" : ", bogus_key: 1");
    try {
      e.models.find(name)->resolve_params(params_node(params), scenario);
      ADD_FAILURE() << name << " accepted " << params;
    } catch (const InputError& error) {
      EXPECT_EQ(error.key_path(), "entities.x.params.bogus_key") << name;
      EXPECT_NE(error.message().find("unknown key 'bogus_key'"), std::string::npos)
          << name << ": " << error.what();
    }
  }
}

// Brute force against the built world: each model entity's declared parts (EntitySpec::parts,
// from ModelType::parts) are exactly the PART names of the bodies ENTITY/PART that its build
// added, no more, none twice. Ports named ENTITY/x are not bodies and are not parts.
void expect_parts_are_the_built_bodies(const Scenario& scenario, const World& world,
                                       std::set<std::string>* models_seen) {
  for (const EntitySpec& entity : scenario.entities) {
    if (entity.model.empty()) {
      EXPECT_TRUE(entity.parts.empty()) << entity.name;
      continue;
    }
    models_seen->insert(entity.model);
    const std::string prefix = entity.name + "/";
    std::multiset<std::string> built;
    for (std::size_t i = 0; i < world.body_count(); ++i) {
      const std::string& name = world.body_name(i);
      if (name.compare(0, prefix.size(), prefix) == 0) built.insert(name.substr(prefix.size()));
    }
    const std::multiset<std::string> declared(entity.parts.begin(), entity.parts.end());
    EXPECT_FALSE(built.empty()) << entity.name;
    EXPECT_EQ(declared, built) << "entity " << entity.name << " (" << entity.model << ")";
  }
}

TEST(BuiltinModels, DeclaredPartsAreExactlyTheBodiesBuiltForEveryShippedScenario) {
  std::set<std::string> models_seen;
  for (const ShippedScenario& shipped : shipped_scenarios()) {
    SCOPED_TRACE(shipped.name);
    const Scenario scenario = load_shipped_scenario(shipped, {}, test::extensions());
    World world(scenario.physics);
    spawn_entities(scenario, test::extensions(), world);  // as the runner builds its world
    expect_parts_are_the_built_bodies(scenario, world, &models_seen);
  }
  // Params that change the parts, the other way round from the shipped scenarios, and the
  // models no shipped scenario uses.
  const std::vector<std::string> more = {
      "name: t\nentities:\n  - name: board\n    model: checkerboard\n",
      "name: t\nentities:\n  - name: room\n    model: conference_room\n"
      "    params: {ceiling: true}\n",
      "name: t\nentities:\n  - name: room\n    model: conference_room\n",
      "name: t\nentities:\n  - name: tanker\n    model: tanker\n  - name: hose\n"
      "    model: hose_drogue\n    params: {tanker: tanker, links: 3, reel_take_up: true}\n",
      "name: t\nentities:\n  - name: tanker\n    model: tanker\n  - name: hose\n"
      "    model: hose_drogue\n    params: {tanker: tanker, links: 12}\n",
      "name: t\nentities:\n  - name: copter\n    model: multicopter\n"};
  for (const std::string& yaml : more) {
    SCOPED_TRACE(yaml);
    const test::SpawnedScenario spawned = test::spawn_text(yaml);
    expect_parts_are_the_built_bodies(spawned.scenario, *spawned.world, &models_seen);
  }
  EXPECT_EQ(std::vector<std::string>(models_seen.begin(), models_seen.end()),
            registered().models.names());
}

}  // namespace builtin_models_test
}  // namespace vtr
