#include "apps/describe_command.h"

#include <algorithm>
#include <cctype>
#include <iostream>

#include "apps/scenario_source.h"
#include "engine/did_you_mean.h"

namespace vtr {
namespace {

/// One registered type, whichever registry holds it.
struct TypeEntry {
  const char* kind;  ///< "model", "sensor" or "pipeline"
  std::string name;
  std::string description;
  std::vector<ParamRow> rows;
  const std::vector<std::string>* outputs;  ///< sensors only, else null
};

std::vector<TypeEntry> models_of(const Extensions& extensions) {
  std::vector<TypeEntry> out;
  for (const auto& name : extensions.models.names()) {
    const ModelType* type = extensions.models.find(name);
    out.push_back({"model", name, type->description,
                   type->describe ? type->describe() : std::vector<ParamRow>{}, nullptr});
  }
  return out;
}

std::vector<TypeEntry> components_of(const TypeRegistry<ComponentType>& registry, const char* kind,
                                     bool with_outputs) {
  std::vector<TypeEntry> out;
  for (const auto& name : registry.names()) {
    const ComponentType* type = registry.find(name);
    out.push_back({kind, name, type->description,
                   type->describe ? type->describe() : std::vector<ParamRow>{},
                   with_outputs ? &type->outputs : nullptr});
  }
  return out;
}

struct Section {
  const char* heading;  ///< "models", "sensors", "pipelines"
  std::vector<TypeEntry> types;
};

std::vector<Section> sections_of(const Extensions& extensions) {
  return {{"models", models_of(extensions)},
          {"sensors", components_of(extensions.sensors, "sensor", true)},
          {"pipelines", components_of(extensions.pipelines, "pipeline", false)}};
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

std::string without_trailing_spaces(std::string line) {
  line.erase(line.find_last_not_of(' ') + 1);
  return line;
}

/// Plain-text table: columns aligned, empty cells shown as "-", the last column unpadded.
std::string aligned_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], std::max<std::size_t>(row[c].size(), 1));
    }
  }
  std::string out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const std::string cell = rows[r][c].empty() ? "-" : rows[r][c];
      line += c + 1 < rows[r].size() ? padded(cell, widths[c] + 2) : cell;
    }
    out += without_trailing_spaces(line) + "\n";
    if (r == 0) {
      std::string rule;
      for (std::size_t c = 0; c < widths.size(); ++c) {
        rule += std::string(widths[c], '-') + (c + 1 < widths.size() ? "  " : "");
      }
      out += rule + "\n";
    }
  }
  return out;
}

std::string type_text(const TypeEntry& type) {
  std::string out = type.name + " (" + type.kind + "): " + type.description + "\n";
  if (type.outputs != nullptr) {
    out += "outputs: " + (type.outputs->empty() ? "(none)" : joined(*type.outputs, ", ")) + "\n";
  }
  out += std::string("keys (") +
         (std::string(type.kind) == "model" ? "under the entity's params:"
                                            : "on the list item, besides name and type") +
         "):\n\n";
  if (type.rows.empty()) return out + "(none)\n";
  std::vector<std::vector<std::string>> table = {
      {"key", "type", "unit", "default", "bounds", "doc"}};
  for (const auto& row : type.rows) {
    table.push_back({row.key, row.type, row.unit, row.default_value, row.bounds, row.doc});
  }
  return out + aligned_table(table);
}

/// A Markdown table cell: no line breaks, '|' escaped, no accidental HTML or emphasis.
std::string markdown_cell(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : ' ';
    if (c == '|') {
      out += "\\|";
    } else if (c == '<' &&
               (std::isalpha(static_cast<unsigned char>(next)) || next == '/' || next == '!')) {
      out += "&lt;";  // would open an HTML tag ("frames/<sensor>/"); "<= 1" stays as it is
    } else if (c == '*') {
      out += "\\*";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

/// Inline code (the text has no backticks in practice; a '|' is still escaped for tables).
std::string markdown_code(const std::string& text) {
  if (text.empty()) return "";
  if (text == "(required)") return text;  // not a value
  std::string out = "`";
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out + "`";
}

std::string type_markdown(const TypeEntry& type) {
  std::string out = "### `" + type.name + "`\n\n" + markdown_cell(type.description) + "\n\n";
  if (type.outputs != nullptr) {
    std::vector<std::string> kinds;
    for (const auto& kind : *type.outputs) kinds.push_back(markdown_code(kind));
    out += "Outputs: " + (kinds.empty() ? std::string("none") : joined(kinds, ", ")) + ".\n\n";
  }
  if (type.rows.empty()) return out + "No keys.\n\n";
  out += "| key | type | unit | default | bounds | doc |\n";
  out += "| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& row : type.rows) {
    out += "| " + markdown_code(row.key) + " | " + markdown_cell(row.type) + " | " +
           markdown_cell(row.unit) + " | " + markdown_code(row.default_value) + " | " +
           markdown_cell(row.bounds) + " | " + markdown_cell(row.doc) + " |\n";
  }
  return out + "\n";
}

std::vector<std::string> all_type_names(const std::vector<Section>& sections) {
  std::vector<std::string> names;
  for (const auto& section : sections) {
    for (const auto& type : section.types) names.push_back(type.name);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

}  // namespace

std::string type_list_text(const Extensions& extensions) {
  const std::vector<Section> sections = sections_of(extensions);
  std::size_t width = 0;
  for (const auto& section : sections) {
    for (const auto& type : section.types) width = std::max(width, type.name.size());
  }
  std::string out;
  for (const auto& section : sections) {
    out += std::string(out.empty() ? "" : "\n") + section.heading + ":\n";
    for (const auto& type : section.types) {
      out += without_trailing_spaces("  " + padded(type.name, width + 2) + type.description) + "\n";
    }
  }
  return out + "\n`vtr describe TYPE` lists the keys of one type.\n";
}

std::string describe_type_text(const Extensions& extensions, const std::string& type) {
  const std::vector<Section> sections = sections_of(extensions);
  std::string out;
  for (const auto& section : sections) {
    for (const auto& entry : section.types) {
      if (entry.name == type) out += (out.empty() ? "" : "\n") + type_text(entry);
    }
  }
  if (out.empty()) {
    const std::vector<std::string> names = all_type_names(sections);
    throw UnknownTypeError("unknown type '" + type + "'" + did_you_mean(type, names) +
                           "; types: " + joined(names, ", "));
  }
  return out;
}

std::string reference_markdown(const Extensions& extensions) {
  std::string out =
      "# Reference of every key\n"
      "\n"
      "<!-- Generated by `vtr describe --markdown`; do not edit by hand. -->\n"
      "\n"
      "This file is generated by `vtr describe --markdown` from the parameter declarations of "
      "every model, sensor and pipeline type (each type's `visit_params`, see `engine/params.h`), "
      "so it always matches what the loader accepts. Do not edit it by hand: after changing a "
      "declaration, regenerate it from the repository root with\n"
      "\n"
      "```\n"
      "build/release/apps/vtr describe --markdown > docs/reference.md\n"
      "```\n"
      "\n"
      "(the `docs_reference` test fails while it is out of date). `vtr describe` lists the types "
      "and `vtr describe TYPE` prints one of them as plain text.\n"
      "\n"
      "Where the keys go: a model's keys go under the entity's `params:`; a sensor's or "
      "pipeline's keys go on its `sensors:` / `pipelines:` list item, next to `name` and `type`. "
      "A dotted key is a nested mapping: `noise.range_sigma_m` is written "
      "`noise: {range_sigma_m: ...}`; a row of type `group` is such a mapping itself. Every key "
      "may be left out unless its default says `(required)`.\n"
      "\n"
      "Columns:\n"
      "\n"
      "- **key**: the key path below the model's `params:` or the list item;\n"
      "- **type**: `number` (a finite real), `integer` (a whole number), `bool`, `text`, "
      "`[x, y, z]` (three numbers), `choice` (one of the bounds), `entity` / `sensor` / "
      "`material` (the name of one defined in the scenario), `group` (a mapping of the keys "
      "below it), or the forms a key accepts;\n"
      "- **unit**: the SI unit of the value (empty: none);\n"
      "- **default**: the value used when the key is left out, as YAML (empty: none; "
      "`(required)`: must be given);\n"
      "- **bounds**: the values allowed: `> 0`, `>= 0`, `[0, 1]` (closed) or `(0, 1]` (open at "
      "0), the options of a choice, or what a name must refer to; a value outside fails "
      "validation at its FILE:LINE:COL;\n"
      "- **doc**: what the key does.\n"
      "\n";
  for (const auto& section : sections_of(extensions)) {
    std::string heading = section.heading;
    heading[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(heading[0])));
    out += "## " + heading + "\n\n";
    for (const auto& type : section.types) out += type_markdown(type);
  }
  out.erase(out.find_last_not_of('\n') + 1);
  return out + "\n";
}

int describe_command(const DescribeCommand& command) {
  const Extensions extensions = builtin_extensions();
  if (command.markdown) {
    if (!command.type.empty()) {
      std::cerr << "vtr: error: describe: give either TYPE or --markdown (the whole reference)"
                << std::endl;
      return 2;
    }
    std::cout << reference_markdown(extensions);
    return 0;
  }
  if (command.type.empty()) {
    std::cout << type_list_text(extensions);
    return 0;
  }
  try {
    std::cout << describe_type_text(extensions, command.type);
  } catch (const UnknownTypeError& e) {
    std::cerr << "vtr: error: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}

}  // namespace vtr
