#include "engine/yaml_checks.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "engine/input_error.h"

namespace vtr {
namespace {

[[noreturn]] void fail_at(const std::string& file, int line, int column,
                          const std::string& message) {
  SourceLocation loc;
  loc.file = file;
  loc.line = line;
  loc.column = column;
  throw InputError(loc, "", message);
}

// Length of the UTF-8 sequence starting at text[i], or 0 if it is not a valid one.
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned int code = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF)
    n = 2, code = b0 & 0x1Fu;
  else if (b0 >= 0xE0 && b0 <= 0xEF)
    n = 3, code = b0 & 0x0Fu;
  else if (b0 >= 0xF0 && b0 <= 0xF4)
    n = 4, code = b0 & 0x07u;
  else
    return 0;  // a continuation byte, or a lead byte of an overlong or too-large form
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (byte(i + k) & 0x3Fu);
  }
  if ((n == 3 && code < 0x800) || (n == 4 && (code < 0x10000 || code > 0x10FFFF))) return 0;
  if (code >= 0xD800 && code <= 0xDFFF) return 0;  // UTF-16 surrogates
  return n;
}

// Byte offset of a 0-based line and column (yaml-cpp counts columns in bytes), or npos.
std::size_t offset_of(const std::vector<std::size_t>& line_starts, int line0, int column0) {
  if (line0 < 0 || column0 < 0 || static_cast<std::size_t>(line0) >= line_starts.size())
    return std::string::npos;
  return line_starts[static_cast<std::size_t>(line0)] + static_cast<std::size_t>(column0);
}

// True if the quoted scalar opening at text[open] (a ' or ") is closed before the end.
bool quoted_scalar_is_closed(const std::string& text, std::size_t open) {
  const char quote = text[open];
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escaped character, whatever it is
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
        ++i;  // '' is a quote inside a single-quoted scalar
      } else {
        return true;
      }
    }
  }
  return false;
}

// Expanded node counts from the parser's events: a node counts 1, an alias the expanded size
// of its anchor's node; the running total is the size of the expanded document so far.
class ExpansionCounter final : public YAML::EventHandler {
 public:
  ExpansionCounter(const std::string& file, std::size_t max_nodes)
      : file_(file), max_nodes_(max_nodes) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_started_ > 0 && mark.pos <= document_start_.pos) {
      documents_.stalled = true;  // no progress since the last document: ignore its events
      documents_.stall = mark;
    }
    ++documents_started_;
    if (documents_.count == 1) documents_.second_start = mark;
    document_start_ = mark;
    document_has_node_ = false;
  }
  void OnDocumentEnd() override {
    if (!documents_.stalled && document_has_node_ && documents_.count < 2) ++documents_.count;
  }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (documents_.stalled) return;
    // yaml-cpp lets an alias name the collection it is inside (a: &a [*a]) and builds a cyclic
    // tree, which expands without end.
    if (open_anchors_.count(anchor) > 0) {
      fail_at(file_, mark.line + 1, mark.column + 1,
              "an alias inside the node it repeats (the document would expand without end)");
    }
    const auto found = sizes_.find(anchor);
    add(mark, found == sizes_.end() ? 1 : found->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    start(mark, anchor);
  }
  void OnMapEnd() override { end(); }

  /// The documents seen so far.
  const YamlDocuments& documents() const { return documents_; }

 private:
  struct Open {
    std::size_t size;  // expanded nodes of this collection so far, itself included
    YAML::anchor_t anchor;
  };
  // Adds n expanded nodes to the document and to every open collection; the first node of a
  // document is where it is said to start.
  void add(const YAML::Mark& mark, std::size_t n) {
    if (documents_.stalled) return;
    if (!document_has_node_) {
      document_has_node_ = true;
      if (documents_.count == 1) documents_.second_root = mark;
    }
    total_ = std::min(total_ + n, max_nodes_ + 1);
    if (!open_.empty()) open_.back().size = std::min(open_.back().size + n, max_nodes_ + 1);
    if (total_ > max_nodes_) {
      fail_at(file_, mark.line + 1, mark.column + 1,
              "the document expands to more than " + std::to_string(max_nodes_) +
                  " nodes (aliases of aliases?)");
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void start(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    open_.push_back({0, anchor});  // its own 1 is counted in the parent's size below
    if (anchor != YAML::NullAnchor) open_anchors_.insert(anchor);
  }
  void end() {
    if (open_.empty()) return;
    const Open done = open_.back();
    open_.pop_back();
    open_anchors_.erase(done.anchor);
    const std::size_t size = std::min(done.size + 1, max_nodes_ + 1);
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = size;
    if (!open_.empty()) open_.back().size = std::min(open_.back().size + done.size, max_nodes_ + 1);
  }

  const std::string& file_;
  std::size_t max_nodes_;
  std::size_t total_ = 0;
  std::vector<Open> open_;
  std::unordered_map<YAML::anchor_t, std::size_t> sizes_;
  std::unordered_set<YAML::anchor_t> open_anchors_;
  YamlDocuments documents_;
  YAML::Mark document_start_ = YAML::Mark::null_mark();
  int documents_started_ = 0;
  bool document_has_node_ = false;
};

}  // namespace

YamlDocuments scan_yaml_events(const std::string& text, const std::string& file,
                               std::size_t max_nodes) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  ExpansionCounter counter(file, max_nodes);
  while (counter.documents().count < 2 && !counter.documents().stalled &&
         parser.HandleNextDocument(counter)) {
  }
  return counter.documents();
}

void check_utf8(const std::string& text, const std::string& file) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    // YAML 1.2 Sec. 5.1: printable text, no control characters but tab and line breaks
    // (yaml-cpp passes them into names and values, or turns a NUL into a broken sequence).
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
      fail_at(file, line, column,
              std::string("control character 0x") + "0123456789abcdef"[c >> 4] +
                  "0123456789abcdef"[c & 15] + " (YAML files are printable UTF-8 text)");
    }
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      fail_at(file, line, column,
              "the file is not UTF-8 text (byte 0x" +
                  std::string(1, "0123456789abcdef"[static_cast<unsigned char>(text[i]) >> 4]) +
                  std::string(1, "0123456789abcdef"[static_cast<unsigned char>(text[i]) & 15]) +
                  " at offset " + std::to_string(i) + ")");
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      column += static_cast<int>(n);  // columns count bytes, as yaml-cpp's do
    }
    i += n;
  }
}

void check_yaml_tree(const YAML::Node& root, const std::string& text, const std::string& file,
                     std::size_t max_nodes) {
  std::vector<std::size_t> line_starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(i + 1);

  std::size_t visited = 0;
  std::unordered_set<std::size_t> quotes_checked;  // an alias brings the same scalar again
  std::vector<YAML::Node> stack{root};
  while (!stack.empty()) {
    const YAML::Node node = stack.back();
    stack.pop_back();
    if (!node.IsDefined()) continue;
    const YAML::Mark mark = node.Mark();
    if (++visited > max_nodes) {
      fail_at(file, mark.line + 1, mark.column + 1,
              "the document expands to more than " + std::to_string(max_nodes) +
                  " nodes (aliases of aliases?)");
    }
    // "?" is a plain scalar or a block collection, "!" a quoted scalar; anything else was
    // written as a tag (!foo, !!str), which vtr does not read.
    const std::string& tag = node.Tag();
    if (!tag.empty() && tag != "?" && tag != "!") {
      fail_at(file, mark.line + 1, mark.column + 1,
              "YAML tag '" + tag + "' is not supported: vtr reads plain YAML without tags");
    }
    if (node.IsScalar() && tag == "!") {
      const std::size_t open = offset_of(line_starts, mark.line, mark.column);
      if (open < text.size() && (text[open] == '"' || text[open] == '\'') &&
          quotes_checked.insert(open).second && !quoted_scalar_is_closed(text, open)) {
        fail_at(file, mark.line + 1, mark.column + 1,
                std::string("unterminated quoted string: the closing ") +
                    (text[open] == '"' ? "\"" : "'") + " is missing");
      }
    }
    // Children go on the stack last first, so the first fault in file order is the one reported.
    // (Never assign a YAML::Node, as std::reverse would: assignment rebinds the node it refers
    // to and rewrites the document.)
    std::vector<YAML::Node> children;
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) children.push_back(item);
    } else if (node.IsMap()) {
      for (const auto& entry : node) {
        children.push_back(entry.first);
        children.push_back(entry.second);
      }
    }
    for (auto child = children.rbegin(); child != children.rend(); ++child) stack.push_back(*child);
  }
}

}  // namespace vtr
