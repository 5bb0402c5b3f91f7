// CSV tables for the analysis outputs: one header row naming each column with its SI unit
// (e.g. time_s, x_m, D_m2), numbers in the shortest form that reads back to the same
// double, non-finite values as "nan"; written atomically like every other output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shakebox::io {

[[nodiscard]] std::string csv_number(double value);

// Rows of already formatted cells (numbers via csv_number, or text).
void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);

// Equal-length numeric columns, one per header entry.
void write_csv_columns(const std::filesystem::path& file, const std::vector<std::string>& header,
                       const std::vector<std::vector<double>>& columns);

}  // namespace shakebox::io
