// `vtr describe [TYPE] [--markdown]`: the keys of every model, sensor and pipeline type, from
// their parameter declarations (engine/params.h), as plain text or as docs/reference.md.
#pragma once

#include <stdexcept>
#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Options of `vtr describe`.
struct DescribeCommand {
  std::string type;       ///< model, sensor or pipeline type name; empty = list every type
  bool markdown = false;  ///< print the whole reference as Markdown (docs/reference.md)
};

/// `vtr describe`: prints on stdout; an unknown type prints
/// "vtr: error: unknown type 'X' (did you mean 'Y'?); types: ..." on stderr and returns 2.
int describe_command(const DescribeCommand& command);

/// A type name that no registry holds; what() is "unknown type 'X' (did you mean 'Y'?); types:
/// a, b, ...".
class UnknownTypeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Every type under the headings "models", "sensors" and "pipelines", one line each: the name
/// and its one-line description, names aligned.
std::string type_list_text(const Extensions& extensions);

/// One type (a model, sensor or pipeline name): its description, the output kinds (sensors), and
/// every key as an aligned plain-text table (key, type, unit, default, bounds, doc). Throws
/// UnknownTypeError for a name no registry holds.
std::string describe_type_text(const Extensions& extensions, const std::string& type);

/// The whole reference (docs/reference.md): a header explaining the columns, then one Markdown
/// table per type.
std::string reference_markdown(const Extensions& extensions);

}  // namespace vtr
