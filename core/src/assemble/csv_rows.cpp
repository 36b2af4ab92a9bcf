#include "assemble/csv_rows.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>

#include "cropcloud/error.h"

namespace cc::detail {

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool parse(const std::string& s, double& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

std::vector<CsvRow> readCsvRows(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the file", "check the path");
  std::vector<CsvRow> rows;
  std::string line;
  size_t no = 0;
  char sep = 0;
  while (std::getline(in, line)) {
    ++no;
    if (no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!sep) sep = t.find(';') != std::string::npos ? ';' : t.find(',') != std::string::npos ? ',' : t.find('\t') != std::string::npos ? '\t' : ' ';
    CsvRow row{no, {}};
    if (sep == ' ') {
      size_t i = 0;
      while (i < t.size()) {
        const size_t j = t.find_first_of(" \t", i);
        row.fields.push_back(t.substr(i, j - i));
        if (j == std::string::npos) break;
        i = t.find_first_not_of(" \t", j);
      }
    } else {
      size_t i = 0;
      for (;;) {
        const size_t j = t.find(sep, i);
        row.fields.push_back(trim(t.substr(i, j == std::string::npos ? std::string::npos : j - i)));
        if (j == std::string::npos) break;
        i = j + 1;
      }
      while (!row.fields.empty() && row.fields.back().empty()) row.fields.pop_back();
    }
    rows.push_back(std::move(row));
  }
  if (in.bad()) throwInput(path, "reading the file failed");
  return rows;
}

double csvNumber(const std::string& path, const CsvRow& row, size_t column) {
  double v = 0;
  if (column >= row.fields.size())
    throwInput(path, "line " + std::to_string(row.line) + " has " + std::to_string(row.fields.size()) +
                         " fields; column " + std::to_string(column + 1) + " is missing");
  if (!parse(row.fields[column], v))
    throwInput(path, "line " + std::to_string(row.line) + ", column " + std::to_string(column + 1) + ": '" +
                         row.fields[column] + "' is not a number");
  return v;
}

bool csvIsHeader(const CsvRow& row) {
  double v;
  for (const auto& f : row.fields)
    if (parse(f, v)) return false;
  return !row.fields.empty();
}

}  // namespace cc::detail
