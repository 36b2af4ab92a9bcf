// Splitting the small text tables of the assembly module (trajectories, 2D scans) into numbers, with the line
// number kept for errors. Separators: ',' ';' tab or runs of spaces; blank and '#' lines are skipped.
#pragma once
#include <string>
#include <vector>

namespace cc::detail {

struct CsvRow {
  size_t line = 0;  // 1-based line in the file
  std::vector<std::string> fields;
};

// Every non-blank, non-comment line of the file split into trimmed fields. Throws Input when it cannot be read.
std::vector<CsvRow> readCsvRows(const std::string& path);
// The field as a number; throws Input naming path, line and column when it is not one. NaN/Inf are returned.
double csvNumber(const std::string& path, const CsvRow& row, size_t column);
// True when no field of the row parses as a number (a header).
bool csvIsHeader(const CsvRow& row);

}  // namespace cc::detail
