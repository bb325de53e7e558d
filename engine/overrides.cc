#include "engine/overrides.h"

#include <sstream>

#include "engine/did_you_mean.h"

namespace vtr {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

void apply_overrides(YAML::Node& root, const std::vector<std::string>& settings,
                     ConfigDocument& document) {
  for (const std::string& setting : settings) {
    SourceLocation loc;
    loc.file = document.file;
    loc.origin = "--set " + setting;
    const std::size_t eq = setting.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(loc, "", "expected --set PATH=VALUE, e.g. --set physics.dt_s=0.001");
    }
    const std::string path = setting.substr(0, eq);
    const std::vector<std::string> parts = split_path(path);
    for (const auto& part : parts) {
      if (part.empty()) throw InputError(loc, path, "empty segment in the key path");
    }
    YAML::Node value;
    try {
      value = YAML::Load(setting.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(loc, path, "value is not valid YAML: " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    YAML::Node current;
    current.reset(root);
    std::string walked;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      const bool last = i + 1 == parts.size();
      walked += (walked.empty() ? "" : ".") + part;
      if (current.IsSequence()) {
        YAML::Node found;
        bool have_item = false;
        std::size_t found_index = 0;
        std::vector<std::string> names;
        // A number segment is an index; one too large for any list matches no item.
        const bool numeric = is_index(part);
        const bool index_fits = numeric && part.size() <= 18;  // < 10^18: no overflow below
        const std::size_t index = index_fits ? static_cast<std::size_t>(std::stoull(part)) : 0;
        for (std::size_t k = 0; k < current.size(); ++k) {
          YAML::Node item = current[k];
          const bool named = item.IsMap() && item["name"] && item["name"].IsScalar();
          if (named) names.push_back(item["name"].Scalar());
          if ((named && item["name"].Scalar() == part) || (index_fits && index == k)) {
            found.reset(item);
            have_item = true;
            found_index = k;
            break;
          }
        }
        if (!have_item && numeric && names.empty()) {
          throw InputError(loc, walked,
                           "index " + part + " is past the end of a list of " +
                               std::to_string(current.size()) + " items");
        }
        if (!have_item) {
          throw InputError(loc, walked,
                           "no list item named '" + part + "'" + did_you_mean(part, names));
        }
        if (last && is_index(part) && !found.IsMap() && !found.IsSequence()) {
          // One number of a vector ("pose.xyz_m.2=1.5"): the whole vector now comes from --set.
          current[found_index] = value;
          document.origins[walked.substr(0, walked.rfind('.'))] = loc.origin;
          break;
        }
        if (last) {
          throw InputError(loc, walked, "cannot replace a whole list item; set its keys instead");
        }
        current.reset(found);
        continue;
      }
      if (!current.IsMap()) {
        if (current.IsNull()) {
          current = YAML::Node(YAML::NodeType::Map);
        } else {
          throw InputError(
              loc, walked,
              "cannot descend into a " + std::string(current.IsScalar() ? "scalar" : "value"));
        }
      }
      if (last) {
        current[part] = value;
      } else {
        YAML::Node next = current[part];
        if (!next.IsDefined() || next.IsNull()) {
          current[part] = YAML::Node(YAML::NodeType::Map);
          next.reset(current[part]);
        }
        current.reset(next);
      }
    }
    document.origins[path] = loc.origin;
  }
}

}  // namespace vtr
