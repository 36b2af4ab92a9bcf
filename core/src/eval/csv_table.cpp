#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/eval.h"

namespace cc {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
  return s.substr(a, b - a);
}
}  // namespace

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& h : header)
    if (h == name || lower(h) == lower(name)) return true;
  return false;
}

size_t CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  for (size_t i = 0; i < header.size(); ++i)
    if (lower(header[i]) == lower(name)) return i;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ",") + h;
  throwInput(path, "no column '" + name + "'", "columns are: " + have);
}

CsvTable parseCsvText(const std::string& textIn, const std::string& path) {
  std::string text = textIn;
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  CsvTable t;
  t.path = path;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, fieldWasQuoted = false, any = false;
  size_t line = 1;
  auto endField = [&] {
    row.push_back(fieldWasQuoted ? field : trim(field));
    field.clear();
    fieldWasQuoted = false;
  };
  auto endRow = [&] {
    endField();
    const bool blank = row.size() == 1 && row[0].empty();
    if (!blank) {
      if (t.header.empty()) {
        t.header = row;
      } else {
        if (row.size() != t.header.size())
          throwInput(path, "line " + std::to_string(line) + " has " + std::to_string(row.size()) + " fields, the header " +
                               std::to_string(t.header.size()));
        t.rows.push_back(row);
      }
    }
    row.clear();
    any = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && trim(field).empty()) {
      quoted = fieldWasQuoted = true;
      field.clear();
    } else if (c == ',') {
      endField();
    } else if (c == '\n') {
      endRow();
      ++line;
    } else if (c == '\r') {
      continue;
    } else if (c == '\0') {
      throwInput(path, "line " + std::to_string(line) + " holds a NUL byte: not a text CSV file");
    } else {
      field += c;
      any = true;
    }
  }
  if (quoted) throwInput(path, "a quoted field is not closed before the end of the file");
  if (any || !field.empty() || !row.empty()) endRow();
  if (t.header.empty()) throwInput(path, "the CSV file is empty (no header row)");
  return t;
}

CsvTable readCsvTable(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the CSV file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseCsvText(s.str(), path);
}

bool parseNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  value = v;
  return true;
}

}  // namespace cc
