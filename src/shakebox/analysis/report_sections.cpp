#include "shakebox/analysis/report_sections.hpp"

#include <cstdio>

namespace shakebox::analysis {

std::string report_tail(const ReportTail& t) {
  std::string md;
  for (const auto& n : t.notes) md += "Note: " + n + ".\n\n";
  for (const auto& w : t.warnings) md += "**Warning:** " + w + ".\n\n";
  md += "## Figures\n\n";
  for (const auto& f : t.figures) md += "### " + f + "\n\n![" + f + "](" + f + ")\n\n";
  md += "## Files\n\n";
  for (const auto& f : t.data_files) md += "- `" + f + "`\n";
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.2f", t.elapsed_s);
  md += std::string("\nAnalysed in ") + elapsed + " s. Keys of " + t.keys_doc + ".\n";
  return md;
}

}  // namespace shakebox::analysis
