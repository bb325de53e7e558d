#include "engine/params.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/did_you_mean.h"
#include "engine/entity_loader.h"
#include "engine/number_format.h"
#include "engine/scenario.h"
#include "engine/scenario_loader.h"
#include "engine/scenario_writer.h"

namespace vtr {
namespace {

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) +
         "]";
}

// Whole numbers in full ("1000000", not "1e+06"); others in shortest round-trip form.
std::string limit_text(double value) {
  if (std::abs(value) < 1e15 && value == std::floor(value)) {
    return std::to_string(static_cast<long long>(value));
  }
  return format_number(value);
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

bool ParamBounds::contains(double value) const {
  if (min && (min_open ? !(value > *min) : !(value >= *min))) return false;
  if (max && (max_open ? !(value < *max) : !(value <= *max))) return false;
  return true;
}

std::string ParamBounds::text() const {
  if (min && max) {
    return std::string(min_open ? "(" : "[") + limit_text(*min) + ", " + limit_text(*max) +
           (max_open ? ")" : "]");
  }
  if (min) return std::string(min_open ? "> " : ">= ") + limit_text(*min);
  if (max) return std::string(max_open ? "< " : "<= ") + limit_text(*max);
  return "";
}

ParamCheck::ParamCheck(ParamVisitor* visitor, std::string key, double value, std::string unit,
                       bool integer)
    : visitor_(visitor),
      key_(std::move(key)),
      value_(value),
      unit_(std::move(unit)),
      integer_(integer) {}

ParamCheck& ParamCheck::add(const ParamBounds& limit) {
  if (visitor_ != nullptr) visitor_->bound(key_, value_, limit, unit_, integer_);
  return *this;
}

ParamCheck& ParamCheck::above(double limit) {
  return add({limit, std::nullopt, true, false});
}
ParamCheck& ParamCheck::at_least(double limit) {
  return add({limit, std::nullopt, false, false});
}
ParamCheck& ParamCheck::below(double limit) {
  return add({std::nullopt, limit, false, true});
}
ParamCheck& ParamCheck::at_most(double limit) {
  return add({std::nullopt, limit, false, false});
}
ParamCheck& ParamCheck::within(double lo, double hi, bool lo_open, bool hi_open) {
  return add({lo, hi, lo_open, hi_open});
}

ParamCheck ParamVisitor::integer(const char* key, int& value, const char* unit, const char* doc) {
  std::int64_t wide = value;
  ParamCheck check = integer(key, wide, unit, doc);
  // Out-of-int values are refused by the visitor's own bounds (callers give them); clamp so that
  // a bounds failure is reported before any narrowing.
  wide = std::clamp<std::int64_t>(wide, std::numeric_limits<int>::min(),
                                  std::numeric_limits<int>::max());
  value = static_cast<int>(wide);
  return check;
}

void ParamVisitor::bound(const std::string&, double, const ParamBounds&, const std::string&, bool) {
}

// ---- ParseVisitor ------------------------------------------------------------------------------

ParseVisitor::ParseVisitor(const ConfigNode& node, const Scenario& scenario)
    : nodes_{node}, scenario_(scenario) {
  node.expect_map();
}

void ParseVisitor::bound(const std::string& key, double value, const ParamBounds& limit,
                         const std::string& unit, bool integer) {
  if (limit.contains(value)) return;
  std::string message =
      integer && limit.min && limit.max
          ? "must be a whole number in " + limit.text()
          : "must be " + std::string(limit.min && limit.max ? "within " : "") + limit.text();
  if (!unit.empty()) message += " " + unit;
  message += ", got " + limit_text(value);
  node().child_or_null(key).fail(message);
}

ParamCheck ParseVisitor::number(const char* key, double& value, const char* unit, const char*) {
  value = node().get<double>(key, value);
  return ParamCheck(this, key, value, unit, false);
}

ParamCheck ParseVisitor::optional_number(const char* key, std::optional<double>& value,
                                         const char* unit, const char*) {
  if (node().has(key)) value = node().require<double>(key);
  // An absent value has nothing to check.
  return ParamCheck(value ? this : nullptr, key, value.value_or(0.0), unit, false);
}

ParamCheck ParseVisitor::integer(const char* key, std::int64_t& value, const char* unit,
                                 const char*) {
  value = node().get<std::int64_t>(key, value);
  return ParamCheck(this, key, static_cast<double>(value), unit, true);
}

void ParseVisitor::flag(const char* key, bool& value, const char*) {
  value = node().get<bool>(key, value);
}

void ParseVisitor::text(const char* key, std::string& value, const char*) {
  value = node().get<std::string>(key, value);
}

void ParseVisitor::vector3(const char* key, Eigen::Vector3d& value, const char*, const char*) {
  value = node().get<Eigen::Vector3d>(key, value);
}

void ParseVisitor::choice(const char* key, std::string& value,
                          const std::vector<std::string>& options, const char*) {
  if (node().has(key)) value = parse_choice(node().child(key), options);
}

void ParseVisitor::entity(const char* key, std::string& value,
                          const std::vector<std::string>& models, const char*, bool allow_part) {
  value = node().require<std::string>(key);
  const std::string entity_name = allow_part ? value.substr(0, value.find('/')) : value;
  const EntitySpec* entity = scenario_.find_entity(entity_name);
  if (entity == nullptr) {
    std::vector<std::string> names;
    for (const auto& e : scenario_.entities) names.push_back(e.name);
    node().child(key).fail("unknown entity '" + entity_name + "'" +
                           did_you_mean(entity_name, names) + " (define it above)");
  }
  if (!models.empty() && std::find(models.begin(), models.end(), entity->model) == models.end()) {
    node().child(key).fail("entity '" + entity_name +
                           "' must be a model: " + joined(models, " or "));
  }
  // A model is several bodies named ENTITY/PART: riding on "the model" names none of them (the
  // run used to fail at its first step).
  if (allow_part && !entity->model.empty() && value.find('/') == std::string::npos) {
    node().child(key).fail("entity '" + entity_name + "' is a model (" + entity->model +
                           "), made of several bodies: name the one to ride on as " + entity_name +
                           "/PART");
  }
  if (allow_part && value.find('/') != std::string::npos && entity->model.empty()) {
    node().child(key).fail("entity '" + entity_name +
                           "' is a single shape and has no parts; write just '" + entity_name +
                           "'");
  }
  // A part the model does not build used to load and fail at the run's start, after the run
  // had written its first files.
  if (allow_part && value.find('/') != std::string::npos && !entity->parts.empty()) {
    const std::string part = value.substr(value.find('/') + 1);
    if (std::find(entity->parts.begin(), entity->parts.end(), part) == entity->parts.end()) {
      std::vector<std::string> full;
      for (const auto& p : entity->parts) full.push_back(entity_name + "/" + p);
      node().child(key).fail("entity '" + entity_name + "' (" + entity->model + ") has no part '" +
                             part + "'" + did_you_mean(value, full) +
                             "; its parts: " + joined(entity->parts, ", "));
    }
  }
}

void ParseVisitor::material(const char* key, std::string& value, const char*) {
  value = node().get<std::string>(key, value);
  require_material(node(), key, value, scenario_);
}

void ParseVisitor::sensor(const char* key, std::string& value,
                          const std::vector<std::string>& needs, const char*) {
  value = node().require<std::string>(key);
  const SensorSpec* found = nullptr;
  std::vector<std::string> names;
  for (const auto& s : scenario_.sensors) {
    names.push_back(s.name);
    if (s.name == value) found = &s;
  }
  if (found == nullptr) {
    node().child(key).fail(
        "no sensor named '" + value + "'" + did_you_mean(value, names) +
        (names.empty() ? "; the scenario has no sensors" : "; sensors: " + joined(names, ", ")));
  }
  for (const auto& kind : needs) {
    if (std::find(found->outputs.begin(), found->outputs.end(), kind) == found->outputs.end()) {
      node().child(key).fail(
          "sensor '" + value + "' (type " + found->type + ") does not publish '" + kind +
          "' output, which this needs; it " +
          "publishes: " + (found->outputs.empty() ? "(nothing)" : joined(found->outputs, ", ")));
    }
  }
}

void ParseVisitor::custom(const char* key, const CustomParam& param) {
  if (node().has(key)) param.read(node().child(key));
}

void ParseVisitor::group(const char* key, const char*, const std::function<void()>& body) {
  const ConfigNode child = node().child_or_null(key);
  child.expect_map();
  nodes_.push_back(child);
  body();
  child.reject_unknown_keys();
  nodes_.pop_back();
}

void ParseVisitor::require(bool ok, const char* key, const std::string& message) {
  node().check(ok, key, message);
}

void ParseVisitor::finish() const {
  nodes_.front().reject_unknown_keys();
}

// ---- EmitVisitor -------------------------------------------------------------------------------

EmitVisitor::EmitVisitor() : nodes_{YAML::Node(YAML::NodeType::Map)} {}

ParamCheck EmitVisitor::number(const char* key, double& value, const char* unit, const char*) {
  nodes_.back()[key] = number_node(value);
  return ParamCheck(nullptr, key, value, unit, false);
}

ParamCheck EmitVisitor::optional_number(const char* key, std::optional<double>& value,
                                        const char* unit, const char*) {
  if (value) nodes_.back()[key] = number_node(*value);
  return ParamCheck(nullptr, key, 0.0, unit, false);
}

ParamCheck EmitVisitor::integer(const char* key, std::int64_t& value, const char* unit,
                                const char*) {
  nodes_.back()[key] = value;
  return ParamCheck(nullptr, key, 0.0, unit, true);
}

void EmitVisitor::flag(const char* key, bool& value, const char*) {
  nodes_.back()[key] = value;
}

void EmitVisitor::text(const char* key, std::string& value, const char*) {
  nodes_.back()[key] = value;
}

void EmitVisitor::vector3(const char* key, Eigen::Vector3d& value, const char*, const char*) {
  nodes_.back()[key] = vector_node(value);
}

void EmitVisitor::choice(const char* key, std::string& value, const std::vector<std::string>&,
                         const char*) {
  nodes_.back()[key] = value;
}

void EmitVisitor::entity(const char* key, std::string& value, const std::vector<std::string>&,
                         const char*, bool) {
  nodes_.back()[key] = value;
}

void EmitVisitor::material(const char* key, std::string& value, const char*) {
  nodes_.back()[key] = value;
}

void EmitVisitor::sensor(const char* key, std::string& value, const std::vector<std::string>&,
                         const char*) {
  nodes_.back()[key] = value;
}

void EmitVisitor::custom(const char* key, const CustomParam& param) {
  nodes_.back()[key] = param.write();
}

void EmitVisitor::group(const char* key, const char*, const std::function<void()>& body) {
  nodes_.push_back(YAML::Node(YAML::NodeType::Map));
  body();
  YAML::Node done = nodes_.back();
  nodes_.pop_back();
  nodes_.back()[key] = done;
}

// ---- DescribeVisitor ---------------------------------------------------------------------------

ParamRow& DescribeVisitor::add(const char* key, std::string type, const char* unit,
                               std::string default_value, const char* doc) {
  rows_.push_back({prefix_ + key, std::move(type), unit, std::move(default_value), "", doc});
  return rows_.back();
}

void DescribeVisitor::bound(const std::string&, double, const ParamBounds& limit,
                            const std::string&, bool) {
  std::string& bounds = rows_.back().bounds;
  bounds += (bounds.empty() ? "" : " and ") + limit.text();
}

ParamCheck DescribeVisitor::number(const char* key, double& value, const char* unit,
                                   const char* doc) {
  add(key, "number", unit, format_number(value), doc);
  return ParamCheck(this, key, value, unit, false);
}

ParamCheck DescribeVisitor::optional_number(const char* key, std::optional<double>& value,
                                            const char* unit, const char* doc) {
  add(key, "number (optional)", unit, value ? format_number(*value) : "", doc);
  return ParamCheck(this, key, 0.0, unit, false);
}

ParamCheck DescribeVisitor::integer(const char* key, std::int64_t& value, const char* unit,
                                    const char* doc) {
  add(key, "integer", unit, std::to_string(value), doc);
  return ParamCheck(this, key, 0.0, unit, true);
}

void DescribeVisitor::flag(const char* key, bool& value, const char* doc) {
  add(key, "bool", "", value ? "true" : "false", doc);
}

void DescribeVisitor::text(const char* key, std::string& value, const char* doc) {
  add(key, "text", "", value, doc);
}

void DescribeVisitor::vector3(const char* key, Eigen::Vector3d& value, const char* unit,
                              const char* doc) {
  add(key, "[x, y, z]", unit, vector_text(value), doc);
}

void DescribeVisitor::choice(const char* key, std::string& value,
                             const std::vector<std::string>& options, const char* doc) {
  add(key, "choice", "", value, doc).bounds = joined(options, ", ");
}

void DescribeVisitor::entity(const char* key, std::string&, const std::vector<std::string>& models,
                             const char* doc, bool allow_part) {
  add(key, allow_part ? "entity or entity/part" : "entity", "", "(required)", doc).bounds =
      models.empty() ? "any entity above" : "model: " + joined(models, " or ");
}

void DescribeVisitor::material(const char* key, std::string& value, const char* doc) {
  add(key, "material", "", value, doc).bounds = "a key of materials";
}

void DescribeVisitor::sensor(const char* key, std::string&, const std::vector<std::string>& needs,
                             const char* doc) {
  add(key, "sensor", "", "(required)", doc).bounds =
      needs.empty() ? "any sensor above" : "publishes " + joined(needs, ", ");
}

void DescribeVisitor::custom(const char* key, const CustomParam& param) {
  add(key, param.type, param.unit, yaml_text(param.write()), param.doc);
}

void DescribeVisitor::group(const char* key, const char* doc, const std::function<void()>& body) {
  add(key, "group", "", "", doc);
  const std::string saved = prefix_;
  prefix_ += std::string(key) + ".";
  body();
  prefix_ = saved;
}

// ---- ParamSet ----------------------------------------------------------------------------------

void ParamSet::wrong_type(const char* wanted) const {
  throw std::logic_error(std::string("internal error: parameters of type ") + type_.name() +
                         " read as " + wanted);
}

}  // namespace vtr
