#include "cropcloud/csv_format.h"

#include <cmath>
#include <cstdio>

namespace cc {

std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csvNumber(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t c = 0; c < fields.size(); ++c) {
    if (c) line += ',';
    line += csvField(fields[c]);
  }
  return line + '\n';
}

std::string csvTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string text = csvLine(header);
  for (const auto& r : rows) text += csvLine(r);
  return text;
}

}  // namespace cc
