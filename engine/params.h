// Parameters declared once (DESIGN.md "Parameters are declared once"; Drake's Serialize with
// DRAKE_NVP is the model): each model, sensor and pipeline type writes one function
//
//   void visit_params(ParamVisitor& v, MyParams& p) {
//     v.number("length_m", p.length_m, "m", "hose length").above(0);
//   }
//
// that names every key with its unit, default (the struct's value), bounds and a one-line doc.
// From that one list come parsing with FILE:LINE:COL errors and did-you-mean (ParseVisitor),
// validation of bounds, the resolved YAML (emit_params), the rows of `vtr describe` and of
// docs/reference.md (describe_params), and the typed struct the run uses (ParamSet).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <vector>

#include "engine/config_node.h"

namespace vtr {

struct Scenario;
class ParamVisitor;

/// Allowed interval of a number; either end may be missing, open or closed.
struct ParamBounds {
  std::optional<double> min;  ///< lower end (none = unbounded)
  std::optional<double> max;  ///< upper end (none = unbounded)
  bool min_open = false;      ///< min itself is excluded
  bool max_open = false;      ///< max itself is excluded

  /// True when `value` lies inside.
  bool contains(double value) const;
  /// "> 0", ">= 0", "< 1", "<= 1" or "[0, 1]", "(0, 400]", ...
  std::string text() const;
};

/// The bounds of the number just visited; each call adds one limit. Parsing checks it at once
/// and fails at the key; describing records it; other visitors ignore it.
class ParamCheck {
 public:
  ParamCheck(ParamVisitor* visitor, std::string key, double value, std::string unit, bool integer);
  ParamCheck& above(double limit);     ///< value > limit
  ParamCheck& at_least(double limit);  ///< value >= limit
  ParamCheck& below(double limit);     ///< value < limit
  ParamCheck& at_most(double limit);   ///< value <= limit
  /// lo <= value <= hi, or with open ends as given.
  ParamCheck& within(double lo, double hi, bool lo_open = false, bool hi_open = false);

 private:
  ParamCheck& add(const ParamBounds& limit);
  ParamVisitor* visitor_;
  std::string key_;
  double value_;
  std::string unit_;
  bool integer_;
};

/// What a `custom` parameter does in each visitor (for keys with more than one YAML form).
struct CustomParam {
  const char* type = "";                        ///< shown by describe ("number or [h, v]")
  const char* unit = "";                        ///< shown by describe
  const char* doc = "";                         ///< one line
  std::function<void(const ConfigNode&)> read;  ///< parse the (present) value into the struct
  std::function<YAML::Node()> write;            ///< the resolved value
};

/// The visitor every params struct accepts. Keys are relative to the current group.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  /// A real number (finite). unit: SI unit as written in the key ("m", "m/s", "" = none).
  virtual ParamCheck number(const char* key, double& value, const char* unit, const char* doc) = 0;
  /// A number that may be absent (no default).
  virtual ParamCheck optional_number(const char* key, std::optional<double>& value,
                                     const char* unit, const char* doc) = 0;
  /// A whole number.
  virtual ParamCheck integer(const char* key, std::int64_t& value, const char* unit,
                             const char* doc) = 0;
  /// A whole number stored in an int (bounds should keep it in range).
  ParamCheck integer(const char* key, int& value, const char* unit, const char* doc);
  /// true / false.
  virtual void flag(const char* key, bool& value, const char* doc) = 0;
  /// Free text.
  virtual void text(const char* key, std::string& value, const char* doc) = 0;
  /// Three numbers [x, y, z].
  virtual void vector3(const char* key, Eigen::Vector3d& value, const char* unit,
                       const char* doc) = 0;
  /// One of `options`.
  virtual void choice(const char* key, std::string& value, const std::vector<std::string>& options,
                      const char* doc) = 0;
  /// The name of an entity defined above (required: no default). models: allowed `model:` types
  /// (empty = any entity); with allow_part, "ENTITY/PART" names a part of a model entity.
  virtual void entity(const char* key, std::string& value, const std::vector<std::string>& models,
                      const char* doc, bool allow_part = false) = 0;
  /// The name of a material of the scenario.
  virtual void material(const char* key, std::string& value, const char* doc) = 0;
  /// The name of a sensor defined above (required) that publishes every output kind in `needs`
  /// (see SensorSpec::outputs).
  virtual void sensor(const char* key, std::string& value, const std::vector<std::string>& needs,
                      const char* doc) = 0;
  /// A key with its own YAML forms.
  virtual void custom(const char* key, const CustomParam& param) = 0;
  /// A nested mapping; `body` visits its keys.
  virtual void group(const char* key, const char* doc, const std::function<void()>& body) = 0;
  /// A rule between keys: parsing fails at `key` with `message` when `ok` is false.
  virtual void require(bool ok, const char* key, const std::string& message) = 0;
  /// True while parsing user input (values are being read).
  virtual bool parsing() const { return false; }
  /// Parsing only: the scenario loaded so far (entities, materials, sensors above); else null.
  virtual const Scenario* scenario() const { return nullptr; }

 protected:
  friend class ParamCheck;
  /// Called by ParamCheck for each limit of the number just visited.
  virtual void bound(const std::string& key, double value, const ParamBounds& limit,
                     const std::string& unit, bool integer);
};

/// One row of `vtr describe` / docs/reference.md.
struct ParamRow {
  std::string key;            ///< dotted path below the component ("noise.range_sigma_m")
  std::string type;           ///< "number", "integer", "bool", "text", "[x, y, z]", ...
  std::string unit;           ///< SI unit, or ""
  std::string default_value;  ///< YAML text of the default ("" = required or none)
  std::string bounds;         ///< allowed values ("> 0", "[0, 1]", "light, moderate")
  std::string doc;            ///< one line
};

/// Reads a mapping into a params struct: the struct's current values are the defaults; every
/// value is type- and bounds-checked; unknown keys fail with a did-you-mean (call finish()).
class ParseVisitor final : public ParamVisitor {
 public:
  /// node: the mapping to read; scenario: as loaded so far (references are checked against it).
  ParseVisitor(const ConfigNode& node, const Scenario& scenario);
  ParamCheck number(const char* key, double& value, const char* unit, const char* doc) override;
  ParamCheck optional_number(const char* key, std::optional<double>& value, const char* unit,
                             const char* doc) override;
  ParamCheck integer(const char* key, std::int64_t& value, const char* unit,
                     const char* doc) override;
  using ParamVisitor::integer;
  void flag(const char* key, bool& value, const char* doc) override;
  void text(const char* key, std::string& value, const char* doc) override;
  void vector3(const char* key, Eigen::Vector3d& value, const char* unit, const char* doc) override;
  void choice(const char* key, std::string& value, const std::vector<std::string>& options,
              const char* doc) override;
  void entity(const char* key, std::string& value, const std::vector<std::string>& models,
              const char* doc, bool allow_part) override;
  void material(const char* key, std::string& value, const char* doc) override;
  void sensor(const char* key, std::string& value, const std::vector<std::string>& needs,
              const char* doc) override;
  void custom(const char* key, const CustomParam& param) override;
  void group(const char* key, const char* doc, const std::function<void()>& body) override;
  void require(bool ok, const char* key, const std::string& message) override;
  bool parsing() const override { return true; }
  const Scenario* scenario() const override { return &scenario_; }
  /// The mapping being read now (the current group).
  const ConfigNode& node() const { return nodes_.back(); }
  /// Rejects unknown keys of the top mapping.
  void finish() const;

 protected:
  void bound(const std::string& key, double value, const ParamBounds& limit,
             const std::string& unit, bool integer) override;

 private:
  std::vector<ConfigNode> nodes_;
  const Scenario& scenario_;
};

/// The resolved YAML of a params struct (every key, in declaration order).
template <class P>
YAML::Node emit_params(const P& params);
/// Describe rows of a params struct (defaults are its current values).
template <class P>
std::vector<ParamRow> describe_params(const P& defaults);

/// Type-erased resolved parameters of one entity, sensor or pipeline entry: the typed struct the
/// run uses and its resolved YAML (for scenario.resolved.yaml and frame metadata).
class ParamSet {
 public:
  ParamSet() = default;
  /// Holds `params` and its resolved YAML.
  template <class P>
  static ParamSet of(P params) {
    ParamSet set;
    set.yaml_ = emit_params(params);
    set.type_ = std::type_index(typeid(P));
    set.value_ = std::make_shared<const P>(std::move(params));
    return set;
  }
  /// True when it holds a P.
  template <class P>
  bool holds() const {
    return value_ && type_ == std::type_index(typeid(P));
  }
  /// The typed params. Precondition: holds<P>() (an internal error otherwise).
  template <class P>
  const P& get() const {
    if (!holds<P>()) wrong_type(typeid(P).name());
    return *static_cast<const P*>(value_.get());
  }
  /// Resolved YAML mapping (empty mapping when nothing is held).
  const YAML::Node& yaml() const { return yaml_; }

 private:
  [[noreturn]] void wrong_type(const char* wanted) const;
  std::shared_ptr<const void> value_;
  std::type_index type_ = std::type_index(typeid(void));
  YAML::Node yaml_{YAML::NodeType::Map};
};

/// Parses `node` (a mapping) into a copy of `initial` and holds the result. Unknown keys fail,
/// except those in `other_keys` (read by someone else, e.g. a list item's name and type).
template <class P>
ParamSet resolve_params(const ConfigNode& node, const Scenario& scenario, P initial,
                        const std::vector<std::string>& other_keys = {}) {
  node.expect_map();
  node.allow_keys(other_keys);
  ParseVisitor visitor(node, scenario);
  visit_params(visitor, initial);
  visitor.finish();
  return ParamSet::of(std::move(initial));
}

// ---- implementation of the generic visitors ----------------------------------------------------

/// Writes the resolved YAML.
class EmitVisitor final : public ParamVisitor {
 public:
  EmitVisitor();
  ParamCheck number(const char* key, double& value, const char* unit, const char* doc) override;
  ParamCheck optional_number(const char* key, std::optional<double>& value, const char* unit,
                             const char* doc) override;
  ParamCheck integer(const char* key, std::int64_t& value, const char* unit,
                     const char* doc) override;
  using ParamVisitor::integer;
  void flag(const char* key, bool& value, const char* doc) override;
  void text(const char* key, std::string& value, const char* doc) override;
  void vector3(const char* key, Eigen::Vector3d& value, const char* unit, const char* doc) override;
  void choice(const char* key, std::string& value, const std::vector<std::string>& options,
              const char* doc) override;
  void entity(const char* key, std::string& value, const std::vector<std::string>& models,
              const char* doc, bool allow_part) override;
  void material(const char* key, std::string& value, const char* doc) override;
  void sensor(const char* key, std::string& value, const std::vector<std::string>& needs,
              const char* doc) override;
  void custom(const char* key, const CustomParam& param) override;
  void group(const char* key, const char* doc, const std::function<void()>& body) override;
  void require(bool, const char*, const std::string&) override {}
  /// The mapping written so far.
  YAML::Node result() const { return nodes_.front(); }

 private:
  std::vector<YAML::Node> nodes_;
};

/// Collects describe rows.
class DescribeVisitor final : public ParamVisitor {
 public:
  ParamCheck number(const char* key, double& value, const char* unit, const char* doc) override;
  ParamCheck optional_number(const char* key, std::optional<double>& value, const char* unit,
                             const char* doc) override;
  ParamCheck integer(const char* key, std::int64_t& value, const char* unit,
                     const char* doc) override;
  using ParamVisitor::integer;
  void flag(const char* key, bool& value, const char* doc) override;
  void text(const char* key, std::string& value, const char* doc) override;
  void vector3(const char* key, Eigen::Vector3d& value, const char* unit, const char* doc) override;
  void choice(const char* key, std::string& value, const std::vector<std::string>& options,
              const char* doc) override;
  void entity(const char* key, std::string& value, const std::vector<std::string>& models,
              const char* doc, bool allow_part) override;
  void material(const char* key, std::string& value, const char* doc) override;
  void sensor(const char* key, std::string& value, const std::vector<std::string>& needs,
              const char* doc) override;
  void custom(const char* key, const CustomParam& param) override;
  void group(const char* key, const char* doc, const std::function<void()>& body) override;
  void require(bool, const char*, const std::string&) override {}
  /// The rows, in declaration order.
  const std::vector<ParamRow>& rows() const { return rows_; }

 protected:
  void bound(const std::string& key, double value, const ParamBounds& limit,
             const std::string& unit, bool integer) override;

 private:
  ParamRow& add(const char* key, std::string type, const char* unit, std::string default_value,
                const char* doc);
  std::string prefix_;
  std::vector<ParamRow> rows_;
};

template <class P>
YAML::Node emit_params(const P& params) {
  P copy = params;
  EmitVisitor visitor;
  visit_params(visitor, copy);
  return visitor.result();
}

template <class P>
std::vector<ParamRow> describe_params(const P& defaults) {
  P copy = defaults;
  DescribeVisitor visitor;
  visit_params(visitor, copy);
  return visitor.rows();
}

}  // namespace vtr
