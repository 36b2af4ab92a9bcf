// Trial design join: rows of a design CSV matched to plots by key (plot_id, or row and col), never by order.
#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "cropcloud/error.h"
#include "cropcloud/plots.h"

namespace cc {
namespace {

std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// One CSV record with RFC 4180 quoting; false at the end of the text.
bool nextRecord(const std::string& text, size_t& pos, std::vector<std::string>& out, int& line,
                const std::string& source) {
  out.clear();
  if (pos >= text.size()) return false;
  std::string field;
  bool quoted = false, any = false;
  const int startLine = line;
  while (pos < text.size()) {
    const char ch = text[pos++];
    any = true;
    if (quoted) {
      if (ch == '"') {
        if (pos < text.size() && text[pos] == '"') field += '"', ++pos;
        else quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.push_back(trim(field));
      field.clear();
    } else if (ch == '\n') {
      ++line;
      break;
    } else if (ch != '\r') {
      field += ch;
    }
  }
  if (quoted) throwInput(source, "unterminated quote in the record starting on line " + std::to_string(startLine));
  if (any) out.push_back(trim(field));
  return any;
}

int parseIndex(const std::string& s, const std::string& what, int line, const std::string& source) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used != s.size() || v < 1)
    throwInput(source, "line " + std::to_string(line) + ": " + what + " '" + s + "' is not a positive integer");
  return v;
}

std::string rowColKey(int r, int c) { return std::to_string(r) + "," + std::to_string(c); }

}  // namespace

TrialDesign parseTrialDesign(const std::string& text, const std::string& source) {
  size_t pos = 0;
  int line = 1;
  std::vector<std::string> rec;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // spreadsheet UTF-8 byte-order mark
  if (!nextRecord(text, pos, rec, line, source)) throwInput(source, "the design file is empty");
  int idCol = -1, rowCol = -1, colCol = -1;
  TrialDesign d;
  std::vector<int> valueCols;
  for (size_t i = 0; i < rec.size(); ++i) {
    const std::string h = lower(rec[i]);
    if (h == "plot_id" || h == "plotid") idCol = int(i);
    else if (h == "row") rowCol = int(i);
    else if (h == "col" || h == "column") colCol = int(i);
    else valueCols.push_back(int(i)), d.columns.push_back(rec[i]);
  }
  if (idCol < 0 && (rowCol < 0 || colCol < 0))
    throwInput(source, "the design has neither a plot_id column nor row and col columns",
               "add a header row naming plot_id, or row and col");
  d.keyedByPlotId = idCol >= 0;
  if (d.keyedByPlotId) {  // row/col are then ordinary values
    if (rowCol >= 0) valueCols.push_back(rowCol), d.columns.push_back(rec[rowCol]);
    if (colCol >= 0) valueCols.push_back(colCol), d.columns.push_back(rec[colCol]);
  }
  const size_t width = rec.size();
  while (true) {
    const int here = line;
    if (!nextRecord(text, pos, rec, line, source)) break;
    if (rec.size() == 1 && rec[0].empty()) continue;  // blank line
    if (rec.size() != width)
      throwInput(source, "line " + std::to_string(here) + " has " + std::to_string(rec.size()) + " fields, the header " +
                             std::to_string(width));
    TrialDesign::Row r;
    r.line = here;
    if (d.keyedByPlotId) {
      r.plotId = rec[idCol];
      if (r.plotId.empty()) throwInput(source, "line " + std::to_string(here) + ": empty plot_id");
    } else {
      r.row = parseIndex(rec[rowCol], "row", here, source);
      r.col = parseIndex(rec[colCol], "col", here, source);
    }
    for (int c : valueCols) r.values.push_back(rec[c]);
    d.rows.push_back(std::move(r));
  }
  return d;
}

TrialDesign readTrialDesign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the design file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseTrialDesign(ss.str(), path);
}

DesignJoinReport joinDesign(PlotTable& table, const TrialDesign& design) {
  std::map<std::string, size_t> byKey;
  auto keyOfRow = [&](const TrialDesign::Row& r) {
    return design.keyedByPlotId ? lower(r.plotId) : rowColKey(r.row, r.col);
  };
  for (size_t i = 0; i < design.rows.size(); ++i) {
    const auto [it, fresh] = byKey.emplace(keyOfRow(design.rows[i]), i);
    if (!fresh)
      throwInput("trial design", "line " + std::to_string(design.rows[i].line) + " repeats the key of line " +
                                     std::to_string(design.rows[it->second].line));
  }
  DesignJoinReport rep;
  const size_t base = table.designColumns.size();
  table.designColumns.insert(table.designColumns.end(), design.columns.begin(), design.columns.end());
  std::vector<uint8_t> used(design.rows.size(), 0);
  for (PlotMeasurement& m : table.plots) {
    const std::string key = design.keyedByPlotId ? lower(m.cell.id) : rowColKey(m.cell.row, m.cell.col);
    m.design.resize(base + design.columns.size());
    const auto it = byKey.find(key);
    if (it == byKey.end()) {
      rep.plotsWithoutDesign.push_back(m.cell.id);
      continue;
    }
    used[it->second] = 1;
    ++rep.matched;
    std::copy(design.rows[it->second].values.begin(), design.rows[it->second].values.end(), m.design.begin() + long(base));
  }
  for (size_t i = 0; i < design.rows.size(); ++i)
    if (!used[i])
      rep.unmatchedDesignKeys.push_back(design.keyedByPlotId ? design.rows[i].plotId
                                                             : "row " + std::to_string(design.rows[i].row) + " col " +
                                                                   std::to_string(design.rows[i].col));
  return rep;
}

}  // namespace cc
