// Checks on YAML input that yaml-cpp does not make: the bytes are UTF-8, the file holds one
// document, no node carries a tag, every quoted scalar is closed, and aliases do not expand the
// document past a node budget. parse_yaml_text (engine/config_node.h) runs them all.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace vtr {

/// Most nodes a document may expand to when walked, aliases counted at every use: 200k
/// entities take about 3M; an alias bomb is refused instead of walked.
inline constexpr std::size_t kMaxYamlNodes = 20'000'000;

/// Throws InputError at the file:line:column (column in bytes, as yaml-cpp counts) of the first
/// byte that is not part of valid UTF-8 (overlong forms, surrogates and code points past
/// U+10FFFF are invalid too), or that is a control character other than tab, CR and LF.
void check_utf8(const std::string& text, const std::string& file);

/// Throws InputError at the alias that makes `text` expand past `max_nodes` nodes, each alias
/// counted as the whole node it repeats. Counts the parser's events, so an alias bomb is refused
/// after one pass over the text, not after walking millions of nodes. Text that does not parse
/// is left to the loader to report.
void check_alias_expansion(const std::string& text, const std::string& file,
                           std::size_t max_nodes = kMaxYamlNodes);

/// Throws InputError if `root` (parsed from `text`) uses a tag, holds a quoted scalar whose
/// closing quote is missing (yaml-cpp reads such a string to the end of the file), or expands
/// to more than `max_nodes` nodes.
void check_yaml_tree(const YAML::Node& root, const std::string& text, const std::string& file,
                     std::size_t max_nodes = kMaxYamlNodes);

}  // namespace vtr
