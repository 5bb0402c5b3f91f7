// CSV writing for analysis tables: header with units, shortest round-trip numbers.
#include "shakebox/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "shakebox/io/atomic_file.hpp"

namespace shakebox::io {
namespace {

// Quotes a text cell only when it would otherwise split or break the row.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void append_row(std::string& out, const std::vector<std::string>& row) {
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) out += ',';
    out += cell(row[i]);
  }
  out += '\n';
}

}  // namespace

std::string csv_number(double value) {
  if (!std::isfinite(value)) return "nan";
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return {buf, result.ptr};
}

void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows) {
  std::string out;
  append_row(out, header);
  for (const auto& row : rows) append_row(out, row);
  write_text_atomic(file, out);
}

void write_csv_columns(const std::filesystem::path& file, const std::vector<std::string>& header,
                       const std::vector<std::vector<double>>& columns) {
  if (columns.size() != header.size()) throw std::invalid_argument(file.string() + ": one header entry per column");
  const std::size_t n = columns.empty() ? 0 : columns.front().size();
  for (const auto& c : columns) {
    if (c.size() != n) throw std::invalid_argument(file.string() + ": columns differ in length");
  }
  std::string out;
  append_row(out, header);
  out.reserve(out.size() + n * columns.size() * 12);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (k > 0) out += ',';
      out += csv_number(columns[k][i]);
    }
    out += '\n';
  }
  write_text_atomic(file, out);
}

}  // namespace shakebox::io
