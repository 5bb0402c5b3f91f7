// The closing sections that every report.md of the analysis commands shares (`shakebox
// analyze`, `shakebox image-profile`): notes, warnings, the figures inline, the data
// files, and how long the analysis took.
#pragma once

#include <string>
#include <vector>

namespace shakebox::analysis {

struct ReportTail {
  const std::vector<std::string>& notes;
  const std::vector<std::string>& warnings;
  const std::vector<std::string>& figures;     // PNG files, relative to the report
  const std::vector<std::string>& data_files;  // relative to the report
  double elapsed_s = 0.0;
  std::string keys_doc;  // where the keys of the command's JSON are described
};

[[nodiscard]] std::string report_tail(const ReportTail& tail);

}  // namespace shakebox::analysis
