#include "engine/report/html_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vtr {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the figure");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

const char* const kStyle = R"(
body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.9em;color:#555}
.strip{display:flex;flex-wrap:wrap;gap:6px}.strip figure{margin:0}
.strip img{width:256px;image-rendering:pixelated}
table{border-collapse:collapse;font-size:.8em;display:block;overflow-x:auto}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right;white-space:nowrap}
th{background:#f0f0f0;position:sticky;top:0}th.sortable{cursor:pointer}
#image-check{color:#a00}
)";

// Sorts a table by a clicked header (numbers numerically, text alphabetically, toggling the
// order), and reports images that failed to load. No network, no libraries.
const char* const kScript = R"(
function vtrSort(th){
  const table=th.closest('table'),body=table.tBodies[0],col=th.cellIndex;
  const up=th.dataset.order!=='asc';th.dataset.order=up?'asc':'desc';
  const key=r=>{const t=r.cells[col].textContent,n=parseFloat(t);return isNaN(n)||!isFinite(t)?t:n;};
  const rows=Array.from(body.rows).sort((a,b)=>{const x=key(a),y=key(b);
    const c=(typeof x===typeof y)?(x<y?-1:x>y?1:0):(typeof x==='number'?-1:1);return up?c:-c;});
  rows.forEach(r=>body.appendChild(r));
}
window.addEventListener('load',()=>{
  const images=Array.from(document.images);
  const shown=images.filter(i=>i.complete&&i.naturalWidth>0).length;
  document.body.dataset.imagesTotal=images.length;document.body.dataset.imagesShown=shown;
  if(shown<images.length)document.getElementById('image-check').textContent=
    (images.length-shown)+' of '+images.length+' figures failed to load';
});
)";

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64_encode(const std::string& bytes) {
  static const char* const alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? alphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::heading(const std::string& text) {
  body_ += "<h2>" + html_escape(text) + "</h2>\n";
}

void HtmlReport::paragraph(const std::string& text) {
  body_ += "<p>" + html_escape(text) + "</p>\n";
}

void HtmlReport::figure(const std::string& png_path, const std::string& caption,
                        const std::string& svg_path) {
  body_ += "<figure><img alt=\"" + html_escape(caption) + "\" src=\"data:image/png;base64," +
           base64_encode(read_bytes(png_path)) + "\"><figcaption>" + html_escape(caption);
  if (!svg_path.empty()) {
    const std::string name = std::filesystem::path(svg_path).filename().string();
    body_ += " (<a download=\"" + html_escape(name) + "\" href=\"data:image/svg+xml;base64," +
             base64_encode(read_bytes(svg_path)) + "\">SVG</a>)";
  }
  body_ += "</figcaption></figure>\n";
}

void HtmlReport::image_strip(const std::vector<std::string>& png_paths,
                             const std::vector<std::string>& captions) {
  body_ += "<div class=\"strip\">\n";
  for (std::size_t i = 0; i < png_paths.size(); ++i) {
    const std::string caption = i < captions.size() ? captions[i] : "";
    body_ += "<figure><img alt=\"" + html_escape(caption) + "\" src=\"data:image/png;base64," +
             base64_encode(read_bytes(png_paths[i])) + "\"><figcaption>" + html_escape(caption) +
             "</figcaption></figure>\n";
  }
  body_ += "</div>\n";
}

void HtmlReport::table(const CsvTable& table, bool sortable) {
  body_ += "<table><thead><tr>";
  for (const std::string& name : table.header) {
    body_ += sortable ? "<th class=\"sortable\" onclick=\"vtrSort(this)\" title=\"sort\">" : "<th>";
    body_ += html_escape(name) + "</th>";
  }
  body_ += "</tr></thead><tbody>\n";
  for (const auto& row : table.rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + html_escape(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody></table>\n";
}

std::string HtmlReport::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         html_escape(title_) + "</title><style>" + kStyle + "</style></head>\n<body>\n<h1>" +
         html_escape(title_) + "</h1>\n<p id=\"image-check\"></p>\n" + body_ + "<script>" +
         kScript + "</script>\n</body></html>\n";
}

}  // namespace vtr
