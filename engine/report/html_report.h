// A self-contained HTML report: every figure is embedded as a data: URI, the table sorter is
// inline script, nothing is fetched, so the file opens offline and can be mailed on its own.
#pragma once

#include <string>
#include <vector>

#include "engine/csv_table.h"

namespace vtr {

/// Builds report.html piece by piece, in the order the pieces are added.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title);
  /// A section heading.
  void heading(const std::string& text);
  /// A paragraph of plain text (escaped).
  void paragraph(const std::string& text);
  /// A figure from a PNG file, with a caption and, when `svg_path` is given, a link that saves
  /// its SVG twin: the SVG is embedded (a data: URI with a download name), so the link works in
  /// a report.html sent on its own. Throws std::runtime_error when a file cannot be read.
  void figure(const std::string& png_path, const std::string& caption,
              const std::string& svg_path = "");
  /// A row of PNG images (e.g. LiDAR overlay frames), each with a short caption.
  void image_strip(const std::vector<std::string>& png_paths,
                   const std::vector<std::string>& captions);
  /// A table; `sortable` adds click-to-sort headers (numbers sort numerically).
  void table(const CsvTable& table, bool sortable);
  /// The complete document.
  std::string html() const;

 private:
  std::string title_;
  std::string body_;
};

/// Text with &, <, >, " escaped for HTML.
std::string html_escape(const std::string& text);
/// Standard base64 (RFC 4648) of bytes.
std::string base64_encode(const std::string& bytes);

}  // namespace vtr
