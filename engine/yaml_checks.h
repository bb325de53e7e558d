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

/// What one pass over the parser's events of a text found.
struct YamlDocuments {
  int count = 0;            ///< documents that hold a node, counted up to 2
  YAML::Mark second_start;  ///< where the parser started the second one (its '---', if any)
  YAML::Mark second_root;   ///< where the second one's first node is (when count == 2)
  bool stalled = false;     ///< the parser stopped making progress at `stall` (see below)
  YAML::Mark stall;         ///< where a document started again at the previous one's place
};

/// One pass over the parser's events of `text` (no tree is built). Throws InputError at the
/// alias that makes the text expand past `max_nodes` nodes, each alias counted as the whole node
/// it repeats, so an alias bomb is refused without walking millions of nodes. Counts the
/// documents up to the second, and stops at a document that starts where the one before did
/// (`stalled`): yaml-cpp 0.7 repeats an empty document forever after a stray ',' (YAML::LoadAll
/// never returns on ",1"). Lets the parser's YAML::Exception (a syntax error) through.
YamlDocuments scan_yaml_events(const std::string& text, const std::string& file,
                               std::size_t max_nodes = kMaxYamlNodes);

/// Throws InputError if `root` (parsed from `text`) uses a tag, holds a quoted scalar whose
/// closing quote is missing (yaml-cpp reads such a string to the end of the file), or expands
/// to more than `max_nodes` nodes.
void check_yaml_tree(const YAML::Node& root, const std::string& text, const std::string& file,
                     std::size_t max_nodes = kMaxYamlNodes);

}  // namespace vtr
