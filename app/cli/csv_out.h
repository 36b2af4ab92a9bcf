// Small helpers the table-writing subcommands share: numbers formatted for CSV (NaN -> empty cell), rows written
// through writeAtomically, and parsing of comma-separated number lists given on the command line.
#pragma once
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"

namespace cc::cli {

// decimals: 3 for coordinates (mm), more for small quantities. NaN/Inf -> "" (no measurement).
inline std::string num(double v, int decimals = 4) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

inline std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

inline void writeCsvRows(const std::string& path, const std::vector<std::string>& header,
                         const std::vector<std::vector<std::string>>& rows) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throwInput(path, "cannot create the table file");
    for (size_t c = 0; c < header.size(); ++c) out << (c ? "," : "") << csvField(header[c]);
    out << "\n";
    for (const auto& r : rows) {
      for (size_t c = 0; c < r.size(); ++c) out << (c ? "," : "") << csvField(r[c]);
      out << "\n";
    }
    out.flush();
    if (!out) throwInput(path, "writing the table failed (disk full?)");
  });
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
