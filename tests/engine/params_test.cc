// engine/params.h: one declaration per params struct gives parsing (with FILE:LINE:COL errors and
// did-you-mean), bounds, the resolved YAML, the describe rows and the type-erased ParamSet.
#include "engine/params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "engine/config_node.h"
#include "engine/input_error.h"
#include "engine/scenario.h"
#include "engine/scenario_loader.h"
#include "engine/shipped_scenarios.h"
#include "tests/test_support.h"

namespace vtr {
namespace params_test {

// ---- a test-only params struct with one key of every kind ------------------------------------

struct ProbeParams {
  struct Inner {
    double gain = 1.5;
    std::int64_t count = 10;
    bool enabled = true;
  } inner;
  double length_m = 2.0;
  int samples = 50;
  bool verbose = false;
  std::string label = "probe";
  Eigen::Vector3d offset_m{0.0, 0.0, 1.0};
  std::string mode = "fast";
  std::optional<double> limit;
  int width = 4;
  int height = 3;
  std::string surface = "default";
  double min_range_m = 0.1;
  double max_range_m = 5.0;
};

void visit_params(ParamVisitor& v, ProbeParams& p) {
  v.group("inner", "the nested group", [&] {
    v.number("gain", p.inner.gain, "", "receiver gain").at_least(0).below(10);
    v.integer("count", p.inner.count, "frames", "frames to average").at_least(1);
    v.flag("enabled", p.inner.enabled, "switch the group on");
  });
  v.number("length_m", p.length_m, "m", "probe length").above(0);
  v.integer("samples", p.samples, "", "samples per frame").within(1, 200);
  v.flag("verbose", p.verbose, "print more");
  v.text("label", p.label, "free text");
  v.vector3("offset_m", p.offset_m, "m", "offset in the body frame");
  v.choice("mode", p.mode, {"fast", "slow"}, "how fast");
  v.optional_number("limit", p.limit, "", "optional limit").within(0, 1, true, false);
  v.custom("size", {"[width, height]", "px", "image size",
                    [&](const ConfigNode& node) {
                      const std::vector<double> wh = node.as_number_list();
                      if (wh.size() != 2) node.fail("expected [width, height]");
                      p.width = static_cast<int>(wh[0]);
                      p.height = static_cast<int>(wh[1]);
                    },
                    [&] {
                      YAML::Node out(YAML::NodeType::Sequence);
                      out.push_back(p.width);
                      out.push_back(p.height);
                      out.SetStyle(YAML::EmitterStyle::Flow);
                      return out;
                    }});
  v.material("surface", p.surface, "material of the probe");
  v.number("min_range_m", p.min_range_m, "m", "closest range").above(0);
  v.number("max_range_m", p.max_range_m, "m", "farthest range");
  v.require(p.max_range_m > p.min_range_m, "max_range_m", "must exceed min_range_m");
}

struct OtherParams {
  double x = 0.0;
};

void visit_params(ParamVisitor& v, OtherParams& p) {
  v.number("x", p.x, "", "x");
}

void expect_same(const ProbeParams& a, const ProbeParams& b) {
  EXPECT_EQ(a.inner.gain, b.inner.gain);
  EXPECT_EQ(a.inner.count, b.inner.count);
  EXPECT_EQ(a.inner.enabled, b.inner.enabled);
  EXPECT_EQ(a.length_m, b.length_m);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.verbose, b.verbose);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.offset_m, b.offset_m);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.limit, b.limit);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.min_range_m, b.min_range_m);
  EXPECT_EQ(a.max_range_m, b.max_range_m);
}

Scenario minimal_scenario() {
  Scenario scenario;
  scenario.materials["default"] = MaterialSpec{};
  scenario.materials["steel"] = MaterialSpec{};
  return scenario;
}

// Parses `yaml` (file "t.yaml") as the mapping at key path "probe".
ProbeParams parse(const std::string& yaml) {
  auto document = std::make_shared<ConfigDocument>();
  document->file = "t.yaml";
  const ConfigNode node(parse_yaml_text(yaml, "t.yaml"), "probe", document);
  const Scenario scenario = minimal_scenario();
  ProbeParams params;
  ParseVisitor visitor(node, scenario);
  visit_params(visitor, params);
  visitor.finish();
  return params;
}

std::string parse_error(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string emitted_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

std::vector<std::string> keys_of(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (auto it = map.begin(); it != map.end(); ++it) keys.push_back(it->first.Scalar());
  return keys;
}

// ---- parsing -----------------------------------------------------------------------------------

TEST(Params, DefaultsSurviveWhenKeysAreAbsent) {
  expect_same(parse(""), ProbeParams{});
  expect_same(parse("{}"), ProbeParams{});
  expect_same(parse("inner: {}"), ProbeParams{});
  EXPECT_FALSE(parse("").limit.has_value());
}

TEST(Params, GivenValuesAreRead) {
  const ProbeParams p = parse(
      "inner: {gain: 2.5, count: 7, enabled: false}\n"
      "length_m: 0.75\n"
      "samples: 200\n"
      "verbose: true\n"
      "label: hello world\n"
      "offset_m: [1, -2, 3.5]\n"
      "mode: slow\n"
      "limit: 1\n"
      "size: [640, 480]\n"
      "surface: steel\n"
      "min_range_m: 1\n"
      "max_range_m: 2\n");
  EXPECT_EQ(p.inner.gain, 2.5);
  EXPECT_EQ(p.inner.count, 7);
  EXPECT_FALSE(p.inner.enabled);
  EXPECT_EQ(p.length_m, 0.75);
  EXPECT_EQ(p.samples, 200);
  EXPECT_TRUE(p.verbose);
  EXPECT_EQ(p.label, "hello world");
  EXPECT_EQ(p.offset_m, Eigen::Vector3d(1, -2, 3.5));
  EXPECT_EQ(p.mode, "slow");
  ASSERT_TRUE(p.limit.has_value());
  EXPECT_EQ(*p.limit, 1.0);  // (0, 1]: 1 itself is allowed
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 480);
  EXPECT_EQ(p.surface, "steel");
  EXPECT_EQ(p.min_range_m, 1.0);
  EXPECT_EQ(p.max_range_m, 2.0);
  // Keys of a group that are absent keep their defaults.
  EXPECT_EQ(parse("inner: {count: 3}").inner.gain, 1.5);
}

TEST(Params, OutOfBoundsValuesFailAtTheValue) {
  EXPECT_EQ(parse_error("verbose: true\nlength_m: -1\n"),
            "t.yaml:2:11: probe.length_m: must be > 0 m, got -1");
  EXPECT_EQ(parse_error("length_m: 0"), "t.yaml:1:11: probe.length_m: must be > 0 m, got 0");
  EXPECT_EQ(parse_error("inner:\n  gain: 12\n"),
            "t.yaml:2:9: probe.inner.gain: must be < 10, got 12");
  EXPECT_EQ(parse_error("inner: {gain: -0.5}"),
            "t.yaml:1:15: probe.inner.gain: must be >= 0, got -0.5");
  EXPECT_EQ(parse_error("inner: {count: 0}"),
            "t.yaml:1:16: probe.inner.count: must be >= 1 frames, got 0");
  EXPECT_EQ(parse_error("limit: 0"), "t.yaml:1:8: probe.limit: must be within (0, 1], got 0");
  EXPECT_EQ(parse_error("limit: 1.5"), "t.yaml:1:8: probe.limit: must be within (0, 1], got 1.5");
  EXPECT_EQ(parse_error("min_range_m: 3\nmax_range_m: 2\n"),
            "t.yaml:2:14: probe.max_range_m: must exceed min_range_m");
}

TEST(Params, IntegersMustBeWholeNumbersInTheirRange) {
  EXPECT_EQ(parse_error("samples: 0"),
            "t.yaml:1:10: probe.samples: must be a whole number in [1, 200], got 0");
  EXPECT_EQ(parse_error("\n\n  samples: 201"),
            "t.yaml:3:12: probe.samples: must be a whole number in [1, 200], got 201");
  EXPECT_NE(parse_error("samples: 2.5").find("t.yaml:1:10: probe.samples: expected a whole number"),
            std::string::npos);
  // A value far outside int is refused by the bounds, not narrowed first.
  EXPECT_EQ(parse_error("samples: 10000000000")
                .rfind("t.yaml:1:10: probe.samples: must be a whole number in [1, 200], got ", 0),
            0u);
}

TEST(Params, WrongTypesFailWithWhatWasExpected) {
  EXPECT_NE(parse_error("length_m: long").find("t.yaml:1:11: probe.length_m: expected a number"),
            std::string::npos);
  EXPECT_NE(
      parse_error("verbose: maybe").find("t.yaml:1:10: probe.verbose: expected true or false"),
      std::string::npos);
  EXPECT_NE(parse_error("offset_m: [1, 2]").find("probe.offset_m: expected a list of three"),
            std::string::npos);
  EXPECT_NE(parse_error("mode: slwo").find("t.yaml:1:7: probe.mode:"), std::string::npos);
  EXPECT_NE(parse_error("mode: slwo").find("did you mean 'slow'?"), std::string::npos);
  EXPECT_NE(parse_error("size: [1]").find("t.yaml:1:7: probe.size: expected [width, height]"),
            std::string::npos);
  EXPECT_NE(parse_error("surface: steal")
                .find("t.yaml:1:10: probe.surface: unknown material "
                      "'steal' (did you mean 'steel'?)"),
            std::string::npos);
  EXPECT_NE(parse_error("inner: 3").find("t.yaml:1:8: probe.inner: expected a mapping"),
            std::string::npos);
}

TEST(Params, UnknownKeysFailWithDidYouMean) {
  const std::string top = parse_error("length_m: 1\nlenght_m: 2\n");
  EXPECT_EQ(top.rfind("t.yaml:2:1: probe.lenght_m: unknown key 'lenght_m' (did you mean "
                      "'length_m'?); expected one of: ",
                      0),
            0u)
      << top;
  EXPECT_NE(top.find("inner"), std::string::npos) << top;
  EXPECT_NE(top.find("size"), std::string::npos) << top;
  const std::string inner = parse_error("inner:\n  gian: 2\n");
  EXPECT_EQ(inner,
            "t.yaml:2:3: probe.inner.gian: unknown key 'gian' (did you mean 'gain'?); expected "
            "one of: count, enabled, gain")
      << inner;
}

TEST(Params, ResolveParamsAllowsTheKeysOthersRead) {
  auto document = std::make_shared<ConfigDocument>();
  document->file = "t.yaml";
  const ConfigNode item(parse_yaml_text("name: p\ntype: probe\nlength_m: 3\n", "t.yaml"), "probe",
                        document);
  const Scenario scenario = minimal_scenario();
  const ParamSet set = resolve_params(item, scenario, ProbeParams{}, {"name", "type"});
  ASSERT_TRUE(set.holds<ProbeParams>());
  EXPECT_EQ(set.get<ProbeParams>().length_m, 3.0);
  EXPECT_EQ(set.yaml()["length_m"].Scalar(), "3");
  const ConfigNode bad(parse_yaml_text("name: p\nlength_m: 3\n", "t.yaml"), "probe", document);
  EXPECT_THROW(resolve_params(bad, scenario, ProbeParams{}), InputError);
}

// ---- emit_params -------------------------------------------------------------------------------

TEST(Params, EmitGivesEveryKeyInDeclarationOrder) {
  ProbeParams p;
  const YAML::Node yaml = emit_params(p);
  EXPECT_EQ(keys_of(yaml),
            (std::vector<std::string>{"inner", "length_m", "samples", "verbose", "label",
                                      "offset_m", "mode", "size", "surface", "min_range_m",
                                      "max_range_m"}));  // limit is absent: no value
  EXPECT_EQ(keys_of(yaml["inner"]), (std::vector<std::string>{"gain", "count", "enabled"}));
  EXPECT_EQ(emitted_text(yaml),
            "inner:\n"
            "  gain: 1.5\n"
            "  count: 10\n"
            "  enabled: true\n"
            "length_m: 2\n"
            "samples: 50\n"
            "verbose: false\n"
            "label: probe\n"
            "offset_m: [0, 0, 1]\n"
            "mode: fast\n"
            "size: [4, 3]\n"
            "surface: default\n"
            "min_range_m: 0.1\n"
            "max_range_m: 5");
}

TEST(Params, EmitWritesShortestRoundTripNumbers) {
  ProbeParams p;
  p.length_m = 0.1 + 0.2;
  p.inner.gain = 1.0 / 3.0;
  p.limit = 1e-5;
  p.offset_m = {0.002, -1e20, 2.5};
  const YAML::Node yaml = emit_params(p);
  EXPECT_EQ(yaml["length_m"].Scalar(), "0.30000000000000004");
  EXPECT_EQ(yaml["inner"]["gain"].Scalar(), "0.3333333333333333");
  EXPECT_EQ(yaml["limit"].Scalar(), "1e-05");
  EXPECT_EQ(emitted_text(yaml["offset_m"]), "[0.002, -1e+20, 2.5]");
  // What was parsed is written in its shortest form, not as typed.
  EXPECT_EQ(emit_params(parse("length_m: 2.50")).operator[]("length_m").Scalar(), "2.5");
}

TEST(Params, EmittedYamlParsesBackToAnEqualStruct) {
  const ProbeParams given = parse(
      "inner: {gain: 0.30000000000000004, count: 123456789012, enabled: false}\n"
      "length_m: 1e-7\n"
      "samples: 1\n"
      "verbose: true\n"
      "label: 'two words: yes'\n"
      "offset_m: [0.1, 0.2, 0.7]\n"
      "mode: slow\n"
      "limit: 0.3333333333333333\n"
      "size: [1, 4096]\n"
      "surface: steel\n"
      "min_range_m: 0.5\n"
      "max_range_m: 123.456\n");
  const std::string text = emitted_text(emit_params(given));
  const ProbeParams again = parse(text);
  expect_same(again, given);
  EXPECT_EQ(emitted_text(emit_params(again)), text);
  // Texts that YAML would read as something else are quoted.
  for (const char* label : {"null", "~", "", "yes", "# not a comment", "1.50"}) {
    ProbeParams p;
    p.label = label;
    EXPECT_EQ(parse(emitted_text(emit_params(p))).label, label) << label;
  }
  // The defaults round-trip too.
  expect_same(parse(emitted_text(emit_params(ProbeParams{}))), ProbeParams{});
}

// ---- describe_params ---------------------------------------------------------------------------

TEST(Params, DescribeRowsHaveDottedKeysUnitsDefaultsAndBounds) {
  const std::vector<ParamRow> rows = describe_params(ProbeParams{});
  std::vector<std::string> keys;
  for (const auto& row : rows) keys.push_back(row.key);
  EXPECT_EQ(keys,
            (std::vector<std::string>{"inner", "inner.gain", "inner.count", "inner.enabled",
                                      "length_m", "samples", "verbose", "label", "offset_m", "mode",
                                      "limit", "size", "surface", "min_range_m", "max_range_m"}));
  const auto row = [&](const std::string& key) {
    for (const auto& r : rows) {
      if (r.key == key) return r;
    }
    ADD_FAILURE() << "no row " << key;
    return ParamRow{};
  };
  const auto expect_row = [&](const std::string& key, const std::string& type,
                              const std::string& unit, const std::string& default_value,
                              const std::string& bounds) {
    const ParamRow r = row(key);
    EXPECT_EQ(r.type, type) << key;
    EXPECT_EQ(r.unit, unit) << key;
    EXPECT_EQ(r.default_value, default_value) << key;
    EXPECT_EQ(r.bounds, bounds) << key;
    EXPECT_FALSE(r.doc.empty()) << key;
  };
  expect_row("inner", "group", "", "", "");
  expect_row("inner.gain", "number", "", "1.5", ">= 0 and < 10");
  expect_row("inner.count", "integer", "frames", "10", ">= 1");
  expect_row("inner.enabled", "bool", "", "true", "");
  expect_row("length_m", "number", "m", "2", "> 0");
  expect_row("samples", "integer", "", "50", "[1, 200]");
  expect_row("verbose", "bool", "", "false", "");
  expect_row("label", "text", "", "probe", "");
  expect_row("offset_m", "[x, y, z]", "m", "[0, 0, 1]", "");
  expect_row("mode", "choice", "", "fast", "fast, slow");
  expect_row("limit", "number (optional)", "", "", "(0, 1]");
  expect_row("size", "[width, height]", "px", "[4, 3]", "");
  expect_row("surface", "material", "", "default", "a key of materials");
  expect_row("max_range_m", "number", "m", "5", "");
  EXPECT_EQ(row("inner").doc, "the nested group");
  EXPECT_EQ(row("length_m").doc, "probe length");
  // The defaults are the struct's current values.
  ProbeParams other;
  other.length_m = 0.04;
  other.limit = 0.5;
  EXPECT_EQ(describe_params(other)[4].default_value, "0.04");
  EXPECT_EQ(describe_params(other)[10].default_value, "0.5");
}

// ---- ParamSet ----------------------------------------------------------------------------------

TEST(ParamSet, HoldsTheTypedStructAndItsYaml) {
  const ParamSet empty;
  EXPECT_FALSE(empty.holds<ProbeParams>());
  EXPECT_TRUE(empty.yaml().IsMap());
  EXPECT_EQ(empty.yaml().size(), 0u);
  EXPECT_THROW(empty.get<ProbeParams>(), std::logic_error);

  ProbeParams p;
  p.length_m = 7.0;
  const ParamSet set = ParamSet::of(p);
  EXPECT_TRUE(set.holds<ProbeParams>());
  EXPECT_FALSE(set.holds<OtherParams>());
  EXPECT_EQ(set.get<ProbeParams>().length_m, 7.0);
  EXPECT_EQ(set.yaml()["length_m"].Scalar(), "7");
  EXPECT_EQ(emitted_text(set.yaml()), emitted_text(emit_params(p)));
  EXPECT_THROW(set.get<OtherParams>(), std::logic_error);
  try {
    set.get<OtherParams>();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("internal error"), std::string::npos) << e.what();
  }
  const ParamSet other = ParamSet::of(OtherParams{2.5});
  EXPECT_TRUE(other.holds<OtherParams>());
  EXPECT_FALSE(other.holds<ProbeParams>());
  EXPECT_EQ(other.yaml()["x"].Scalar(), "2.5");
  EXPECT_THROW(other.get<ProbeParams>(), std::logic_error);
  // Copies share the held struct.
  const ParamSet copy = set;
  EXPECT_EQ(&copy.get<ProbeParams>(), &set.get<ProbeParams>());
}

// ---- ParamBounds -------------------------------------------------------------------------------

TEST(ParamBounds, TextAndContainsForOpenAndClosedEnds) {
  const ParamBounds none;
  EXPECT_EQ(none.text(), "");
  EXPECT_TRUE(none.contains(-1e300));

  const ParamBounds above{0.0, std::nullopt, true, false};
  EXPECT_EQ(above.text(), "> 0");
  EXPECT_FALSE(above.contains(0.0));
  EXPECT_TRUE(above.contains(1e-300));
  const ParamBounds at_least{0.0, std::nullopt, false, false};
  EXPECT_EQ(at_least.text(), ">= 0");
  EXPECT_TRUE(at_least.contains(0.0));
  EXPECT_FALSE(at_least.contains(-1e-300));
  const ParamBounds below{std::nullopt, 1.0, false, true};
  EXPECT_EQ(below.text(), "< 1");
  EXPECT_FALSE(below.contains(1.0));
  EXPECT_TRUE(below.contains(0.999));
  const ParamBounds at_most{std::nullopt, 1.0, false, false};
  EXPECT_EQ(at_most.text(), "<= 1");
  EXPECT_TRUE(at_most.contains(1.0));
  EXPECT_FALSE(at_most.contains(1.001));

  const ParamBounds closed{1.0, 200.0, false, false};
  EXPECT_EQ(closed.text(), "[1, 200]");
  EXPECT_TRUE(closed.contains(1.0));
  EXPECT_TRUE(closed.contains(200.0));
  EXPECT_FALSE(closed.contains(200.5));
  const ParamBounds half_open{0.0, 1.0, true, false};
  EXPECT_EQ(half_open.text(), "(0, 1]");
  EXPECT_FALSE(half_open.contains(0.0));
  EXPECT_TRUE(half_open.contains(1.0));
  const ParamBounds open{-1.0, 0.5, true, true};
  EXPECT_EQ(open.text(), "(-1, 0.5)");
  EXPECT_FALSE(open.contains(-1.0));
  EXPECT_FALSE(open.contains(0.5));
  EXPECT_TRUE(open.contains(0.0));
  const ParamBounds right_open{0.0, 0.5, false, true};
  EXPECT_EQ(right_open.text(), "[0, 0.5)");
  // NaN lies inside no bounded interval.
  EXPECT_FALSE(closed.contains(std::nan("")));
  EXPECT_FALSE(above.contains(std::nan("")));
}

// ---- every registered type ---------------------------------------------------------------------

std::vector<std::pair<std::string, std::vector<ParamRow>>> every_type_rows() {
  const Extensions& extensions = test::extensions();
  std::vector<std::pair<std::string, std::vector<ParamRow>>> out;
  for (const auto& name : extensions.models.names()) {
    out.emplace_back("model " + name, extensions.models.find(name)->describe());
  }
  for (const auto& name : extensions.sensors.names()) {
    out.emplace_back("sensor " + name, extensions.sensors.find(name)->describe());
  }
  for (const auto& name : extensions.pipelines.names()) {
    out.emplace_back("pipeline " + name, extensions.pipelines.find(name)->describe());
  }
  return out;
}

TEST(ParamsOfEveryType, EveryRowHasADocAndAType) {
  const auto types = every_type_rows();
  EXPECT_GE(types.size(), 10u);
  for (const auto& [type, rows] : types) {
    EXPECT_FALSE(rows.empty()) << type;
    std::set<std::string> seen;
    for (const auto& row : rows) {
      EXPECT_FALSE(row.key.empty()) << type;
      EXPECT_FALSE(row.doc.empty()) << type << " " << row.key;
      EXPECT_FALSE(row.type.empty()) << type << " " << row.key;
      EXPECT_TRUE(seen.insert(row.key).second) << type << ": duplicate row " << row.key;
    }
  }
}

void collect_keys(const YAML::Node& map, const std::string& prefix,
                  std::vector<std::string>* keys) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = prefix + it->first.Scalar();
    keys->push_back(key);
    if (it->second.IsMap()) collect_keys(it->second, key + ".", keys);
  }
}

void expect_keys_described(const std::string& what, const ParamSet& params,
                           const std::vector<ParamRow>& rows) {
  std::set<std::string> described, custom;
  for (const auto& row : rows) {
    described.insert(row.key);
    if (row.type != "group") custom.insert(row.key);
  }
  // A key below a custom row (`stereo: {baseline_m, ...}`) is that row's own YAML form.
  const auto under_custom_row = [&](const std::string& key) {
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1))
      if (custom.count(key.substr(0, dot))) return true;
    return false;
  };
  std::vector<std::string> keys;
  collect_keys(params.yaml(), "", &keys);
  for (const auto& key : keys) {
    EXPECT_TRUE(described.count(key) || under_custom_row(key))
        << what << ": resolved key '" << key << "' has no row";
  }
}

TEST(ParamsOfEveryType, EveryResolvedKeyOfTheShippedScenariosIsDescribed) {
  const Extensions& extensions = test::extensions();
  std::set<std::string> types_seen;
  ASSERT_FALSE(shipped_scenarios().empty());
  for (const auto& shipped : shipped_scenarios()) {
    SCOPED_TRACE(shipped.name);
    const Scenario scenario = load_shipped_scenario(shipped, {}, extensions);
    for (const auto& entity : scenario.entities) {
      if (entity.model.empty()) continue;
      types_seen.insert(entity.model);
      expect_keys_described(std::string(shipped.name) + " entity " + entity.name, entity.params,
                            extensions.models.find(entity.model)->describe());
    }
    for (const auto& sensor : scenario.sensors) {
      types_seen.insert(sensor.type);
      expect_keys_described(std::string(shipped.name) + " sensor " + sensor.name, sensor.params,
                            extensions.sensors.find(sensor.type)->describe());
    }
    for (const auto& pipeline : scenario.pipelines) {
      types_seen.insert(pipeline.type);
      expect_keys_described(std::string(shipped.name) + " pipeline " + pipeline.name,
                            pipeline.params, extensions.pipelines.find(pipeline.type)->describe());
    }
  }
  // The shipped scenarios exercise the main types.
  for (const char* type : {"flash_lidar", "hose_drogue", "drogue_ground_test"}) {
    EXPECT_TRUE(types_seen.count(type)) << type;
  }
}

// A mount names ENTITY/PART: a PART the model does not build (here a typo of the arm's camera)
// is refused at load time, at the key, with the near name and the parts the model has.
TEST(ParamsEntity, AMountOnAPartTheModelDoesNotHaveFailsAtLoadWithTheNearName) {
  const auto arm_with_lidar_on = [](const std::string& mount) {
    return "name: t\n"
           "duration_s: 0.01\n"
           "entities:\n"
           "  - name: arm\n"
           "    model: robot_arm\n"
           "sensors:\n"
           "  - name: lidar\n"
           "    type: flash_lidar\n"
           "    mount: {entity: " +
           mount + "}\n";
  };
  const std::string error = test::load_error(arm_with_lidar_on("arm/camra"));
  EXPECT_NE(error.find("test.yaml:9:21: sensors.lidar.mount.entity: entity 'arm' (robot_arm) has "
                       "no part 'camra' (did you mean 'arm/camera'?); its parts: base, shoulder, "
                       "upper_arm, forearm, wrist_1, wrist_2, wrist_3, camera, nozzle"),
            std::string::npos)
      << error;
  // No near name: no suggestion, still the parts.
  const std::string far = test::load_error(arm_with_lidar_on("arm/nosuch"));
  EXPECT_NE(far.find("entity 'arm' (robot_arm) has no part 'nosuch'; its parts: base,"),
            std::string::npos)
      << far;
  // Every declared part loads.
  for (const char* part : {"base", "wrist_3", "camera", "nozzle"}) {
    EXPECT_EQ(test::load_error(arm_with_lidar_on(std::string("arm/") + part)), "") << part;
  }
}

// The parts follow the resolved params: a conference room has a ceiling only with ceiling: true.
TEST(ParamsEntity, APartThatTheParamsLeaveOutIsRefused) {
  const auto room = [](const std::string& params) {
    return "name: t\n"
           "duration_s: 0.01\n"
           "entities:\n"
           "  - name: room\n"
           "    model: conference_room\n"
           "    params: " +
           params +
           "\n"
           "sensors:\n"
           "  - name: lidar\n"
           "    type: flash_lidar\n"
           "    mount: {entity: room/ceiling}\n";
  };
  EXPECT_NE(test::load_error(room("{}"))
                .find("sensors.lidar.mount.entity: entity 'room' (conference_room) has no part "
                      "'ceiling'; its parts: floor, wall_front, wall_back, wall_left, wall_right"),
            std::string::npos)
      << test::load_error(room("{}"));
  EXPECT_EQ(test::load_error(room("{ceiling: true}")), "");
}

// Model params that name a part are checked the same way (a boom's mount).
TEST(ParamsEntity, ABoomMountOnAMissingPartFailsAtItsKey) {
  const std::string error = test::load_error(
      "name: t\n"
      "duration_s: 0.01\n"
      "entities:\n"
      "  - name: tanker\n"
      "    model: multicopter\n"
      "  - name: boom\n"
      "    model: refuelling_boom\n"
      "    params: {mount: {entity: tanker/bdy}}\n");
  EXPECT_NE(error.find("entities.boom.params.mount.entity: entity 'tanker' (multicopter) has no "
                       "part 'bdy' (did you mean 'tanker/body'?); its parts: body, rotors"),
            std::string::npos)
      << error;
}

}  // namespace params_test
}  // namespace vtr
