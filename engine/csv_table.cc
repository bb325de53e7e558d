#include "engine/csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vtr {

int CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> CsvTable::text(const std::string& name) const {
  const int c = column_index(name);
  if (c < 0) throw std::runtime_error("CSV has no column '" + name + "'");
  std::vector<std::string> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[static_cast<std::size_t>(c)]);
  return out;
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  std::vector<double> out;
  for (const std::string& cell : text(name)) {
    char* end = nullptr;
    errno = 0;
    const double v = cell.empty() ? NAN : std::strtod(cell.c_str(), &end);
    out.push_back(!cell.empty() && end != nullptr && *end == '\0' && errno == 0 ? v : NAN);
  }
  return out;
}

CsvTable parse_csv(const std::string& text, const std::string& label) {
  CsvTable table;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1, row_line = 1;
  auto end_row = [&]() {
    row.push_back(cell);
    cell.clear();
    if (table.header.empty()) {
      table.header = row;
    } else if (row.size() != table.header.size()) {
      throw std::runtime_error(label + ":" + std::to_string(row_line) + ": row has " +
                               std::to_string(row.size()) + " cells, the header " +
                               std::to_string(table.header.size()));
    } else {
      table.rows.push_back(row);
    }
    row.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (!any) row_line = line;
    any = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      end_row();
      ++line;
    } else if (c != '\r') {
      cell += c;
    }
  }
  if (quoted) throw std::runtime_error(label + ":" + std::to_string(row_line) + ": open quote");
  if (any) end_row();
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_csv(buffer.str(), path);
}

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_text(const CsvTable& table) {
  std::string out;
  auto append = [&out](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csv_field(row[i]);
    out += '\n';
  };
  append(table.header);
  for (const auto& row : table.rows) append(row);
  return out;
}

}  // namespace vtr
