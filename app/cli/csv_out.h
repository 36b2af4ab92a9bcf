// Small helpers the table-writing subcommands share: numbers formatted for CSV (NaN -> empty cell), rows written
// through writeAtomically, and parsing of comma-separated number lists given on the command line.
#pragma once
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cropcloud/csv_format.h"
#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "cropcloud/plots.h"

namespace cc::cli {

// decimals: 3 for coordinates (mm), more for small quantities. NaN/Inf -> "" (no measurement): csv_format.h.
inline std::string num(double v, int decimals = 4) { return csvNumber(v, decimals); }

inline void writeCsvRows(const std::string& path, const std::vector<std::string>& header,
                         const std::vector<std::vector<std::string>>& rows) {
  writeTextFile(path, csvTable(header, rows));
}

// "50,90,99.5" -> {50, 90, 99.5}; throws Usage naming the option on anything else.
inline std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    char* stop = nullptr;
    const double v = std::strtod(item.c_str(), &stop);
    if (item.empty() || *stop != '\0' || !std::isfinite(v)) throwUsage(option, "'" + item + "' is not a number");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

}  // namespace cc::cli
