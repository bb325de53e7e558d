// Reading and writing the CSV files of run and sweep directories (RFC 4180 quoting).
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// A CSV file held in memory: a header row and data rows of text cells.
struct CsvTable {
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< each as long as the header

  /// Index of a column, or -1 when absent.
  int column_index(const std::string& name) const;
  /// True when the column exists.
  bool has(const std::string& name) const { return column_index(name) >= 0; }
  /// A column as numbers: NaN where a cell is empty or not a number. Throws std::runtime_error
  /// when the column does not exist.
  std::vector<double> numbers(const std::string& name) const;
  /// A column as text. Throws std::runtime_error when the column does not exist.
  std::vector<std::string> text(const std::string& name) const;
};

/// Parses CSV text. Throws std::runtime_error naming `label` and the line of a malformed row.
CsvTable parse_csv(const std::string& text, const std::string& label);
/// Reads and parses a CSV file. Throws std::runtime_error when it cannot be read.
CsvTable read_csv_file(const std::string& path);
/// A cell as CSV text: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& value);
/// The table as CSV text (header, then rows, "\n" line ends).
std::string csv_text(const CsvTable& table);

}  // namespace vtr
