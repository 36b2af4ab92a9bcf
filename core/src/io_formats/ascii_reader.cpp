// ASCII point tables (XYZ, TXT, CSV, ASC, PTS): what CloudCompare, Polycam, MATLAB scripts and spreadsheets write.
//
// Layout rules:
// - Separator, sniffed from the first non-comment line: ';' if present, else ',', else tab, else runs of spaces.
//   Spaces around fields are ignored, and so are trailing separators. With ';' separators a ',' in the numbers is
//   a decimal comma (as spreadsheets in many locales write them).
// - Lines that are blank or start with '#' are skipped anywhere. A UTF-8 byte-order mark is skipped. CRLF is fine.
// - A first line holding a single integer (the PTS point count) is skipped; the count is not trusted.
// - If the first line has a non-numeric field it is a header row naming the columns (case-insensitive; "//" and
//   "scalar_" prefixes as CloudCompare writes them are ignored): x y z (or easting northing elevation),
//   intensity/i/int, classification/class/label, r g b / red green blue, gps_time/gpstime/time,
//   return_number, number_of_returns. Any other column is kept in Map::extra under its header name.
// - Without a header the column count decides: 3 = x y z, 4 = x y z intensity, 6 = x y z r g b,
//   7 = x y z intensity r g b; other counts (5, 8 or more) = x y z then extra columns "column_4", "column_5", ...
// - Colour: integers 0-255 are 8-bit and scaled by 257 to 16-bit as in LAS; larger integers up to 65535 are kept;
//   values within 0..1 are normalised. Values that fit no attribute (a fractional intensity, a class of 300) are
//   kept in Map::extra under their column name instead of being rounded.
// - Every row must hold the same number of numbers; rows whose x, y or z is NaN/Inf are dropped and counted.
#include "io_formats/ascii_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string_view>
#include <system_error>
#include <vector>

#include "cropcloud/error.h"
#include "cropcloud/io.h"
#include "io_formats/attribute_columns.h"
#include "common/huge_pages.h"

namespace cc {
namespace formats {
namespace {

struct Lines {
  const char* p;
  const char* end;
  size_t lineNo = 0;

  // The next line without its end-of-line characters; false at the end of the buffer.
  bool next(std::string_view& line) {
    if (p >= end) return false;
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    const char* stop = nl ? nl : end;
    const char* e = stop;
    while (e > p && e[-1] == '\r') --e;
    line = std::string_view(p, static_cast<size_t>(e - p));
    p = nl ? nl + 1 : end;
    ++lineNo;
    return true;
  }
  // The next line that is neither blank nor a '#' comment.
  bool nextSignificant(std::string_view& line) {
    while (next(line)) {
      size_t i = line.find_first_not_of(" \t");
      if (i != std::string_view::npos && line[i] != '#') return true;
    }
    return false;
  }
};

// sep == ' ' means runs of spaces and tabs.
char sniffSeparator(std::string_view line) {
  if (line.find(';') != std::string_view::npos) return ';';
  if (line.find(',') != std::string_view::npos) return ',';
  if (line.find('\t') != std::string_view::npos) return '\t';
  return ' ';
}

bool isBlank(char c, char sep) {
  return c == ' ' || (c == '\t' && sep != '\t');
}

std::string_view trimmed(std::string_view s, char sep) {
  while (!s.empty() && isBlank(s.front(), sep)) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back(), sep)) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  if (sep == ' ') {
    size_t i = 0;
    while (true) {
      i = line.find_first_not_of(" \t", i);
      if (i == std::string_view::npos) break;
      size_t j = line.find_first_of(" \t", i);
      if (j == std::string_view::npos) j = line.size();
      out.push_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }
  size_t i = 0;
  while (true) {
    size_t j = line.find(sep, i);
    out.push_back(trimmed(line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i), sep));
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

// Parses a number starting at q (a leading '+' allowed); returns the end of it or nullptr.
const char* parseNumber(const char* q, const char* e, double& v) {
  const char* start = q;
  if (q < e && *q == '+') ++q;
  auto [ptr, ec] = std::from_chars(q, e, v);
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves v untouched on overflow/underflow; strtod gives the honest +-inf or 0.
    const std::string s(start, ptr);
    v = std::strtod(s.c_str(), nullptr);
    return ptr;
  }
  if (ec != std::errc()) return nullptr;
  return ptr;
}

bool isNumber(std::string_view tok) {
  double v;
  const char* e = tok.data() + tok.size();
  return !tok.empty() && parseNumber(tok.data(), e, v) == e;
}

// A token quoted in a message; control and non-ASCII bytes become '?' so binary garbage prints one clean line.
std::string quoted(std::string_view tok) {
  std::string s(tok.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + "'";
}

std::string unquoted(std::string_view s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) s = s.substr(1, s.size() - 2);
  return std::string(s);
}

[[noreturn]] void failLine(const std::string& name, size_t lineNo, size_t expected, const std::string& found) {
  throwInput(name,
             "line " + std::to_string(lineNo) + ": expected " + std::to_string(expected) + " numbers, found " + found);
}

// Parses one data row of exactly ncols numbers into out; throws naming the line otherwise.
void parseRow(std::string_view line, char sep, size_t ncols, std::vector<double>& out, const std::string& name,
              size_t lineNo) {
  const char* q = line.data();
  const char* e = q + line.size();
  auto skipBlanks = [&] {
    while (q < e && isBlank(*q, sep)) ++q;
  };
  auto fieldCount = [&] { return std::to_string(splitFields(line, sep).size()); };
  for (size_t c = 0; c < ncols; ++c) {
    skipBlanks();
    if (c > 0 && sep != ' ') {
      if (q == e) failLine(name, lineNo, ncols, fieldCount());
      if (*q != sep) break;  // reported below as a bad token
      ++q;
      skipBlanks();
    }
    if (q == e) failLine(name, lineNo, ncols, fieldCount());
    double v;
    const char* end = parseNumber(q, e, v);
    if (end == nullptr || (end < e && !isBlank(*end, sep) && *end != sep && !(sep == ' ' && *end == '\t'))) {
      const char* tokEnd = q;
      while (tokEnd < e && !isBlank(*tokEnd, sep) && *tokEnd != sep && *tokEnd != '\t') ++tokEnd;
      if (tokEnd == q) failLine(name, lineNo, ncols, "an empty field");
      failLine(name, lineNo, ncols, quoted(std::string_view(q, static_cast<size_t>(tokEnd - q))));
    }
    out.push_back(v);
    q = end;
  }
  // Only blanks and trailing separators may follow the last number.
  while (q < e && (isBlank(*q, sep) || *q == '\t' || (sep != ' ' && *q == sep))) ++q;
  if (q != e) failLine(name, lineNo, ncols, fieldCount());
}

std::vector<Role> rolesWithoutHeader(size_t ncols, std::vector<std::string>& names) {
  std::vector<Role> roles = {Role::X, Role::Y, Role::Z};
  names = {"x", "y", "z"};
  if (ncols == 4 || ncols == 7) roles.push_back(Role::Intensity), names.push_back("intensity");
  if (ncols == 6 || ncols == 7)
    for (auto [r, n] : {std::pair{Role::Red, "red"}, {Role::Green, "green"}, {Role::Blue, "blue"}})
      roles.push_back(r), names.push_back(n);
  while (roles.size() < ncols) {
    roles.push_back(Role::Extra);
    names.push_back("column_" + std::to_string(roles.size()));
  }
  return roles;
}

}  // namespace

Map parseAscii(const char* data, size_t size, const std::string& name, const std::string& format, Progress& progress) {
  Lines lines{data, data + size};
  if (size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0) lines.p += 3;

  std::string_view line;
  if (!lines.nextSignificant(line)) throwInput(name, "the file is empty: no points");
  char sep = sniffSeparator(line);
  std::vector<std::string_view> fields = splitFields(line, sep);
  if (fields.size() == 1 && !fields[0].empty() && fields[0].find_first_not_of("0123456789") == std::string_view::npos) {
    if (!lines.nextSignificant(line)) throwInput(name, "holds a point count but no points");
    sep = sniffSeparator(line);
    fields = splitFields(line, sep);
  }

  std::vector<std::string> names;
  std::vector<Role> roles;
  bool header = false;
  for (auto f : fields) header = header || !isNumber(f);
  if (header) {
    const size_t headerLine = lines.lineNo;
    bool has[3] = {false, false, false};
    for (size_t i = 0; i < fields.size(); ++i) {
      std::string n = unquoted(fields[i]);
      if (n.empty()) n = "column_" + std::to_string(i + 1);
      Role r = roleForName(n);
      if (r == Role::X || r == Role::Y || r == Role::Z) {
        bool& seen = has[static_cast<int>(r)];
        if (seen) r = Role::Extra;
        seen = true;
      }
      names.push_back(n);
      roles.push_back(r);
    }
    if (!(has[0] && has[1] && has[2])) {
      // A row of numbers with one bad value is not a header: say which value is bad.
      size_t numeric = 0;
      for (auto f : fields) numeric += isNumber(f);
      if (numeric > 0)
        for (auto f : fields)
          if (!isNumber(f)) failLine(name, headerLine, fields.size(), quoted(f));
      throwInput(name, "the header row has no x, y and z columns", "name the coordinate columns x, y and z");
    }
    if (!lines.nextSignificant(line)) throwInput(name, "has a header row but no points");
  } else {
    if (fields.size() < 3)
      throwInput(name, "line " + std::to_string(lines.lineNo) + ": expected at least 3 numbers (x y z), found " +
                           std::to_string(fields.size()));
    roles = rolesWithoutHeader(fields.size(), names);
  }
  const size_t ncols = roles.size();

  std::vector<double> values;
  detail::reserveHuge(values, ncols * (size / (line.size() + 1) + 16));
  size_t rows = 0;
  // Spreadsheets in many European locales write "1,5;2,5;3,5": with ';' separators a comma can only be a decimal.
  const bool decimalComma = sep == ';' && line.find(',') != std::string_view::npos;
  std::string withPoints;
  do {
    if (values.size() + ncols > values.capacity()) detail::reserveHuge(values, 2 * values.capacity());
    if (decimalComma) {
      withPoints.assign(line);
      std::replace(withPoints.begin(), withPoints.end(), ',', '.');
      line = withPoints;
    }
    parseRow(line, sep, ncols, values, name, lines.lineNo);
    if ((++rows & 0xFFFF) == 0)
      progress.check(static_cast<double>(lines.p - data) / static_cast<double>(size), "reading points");
  } while (lines.nextSignificant(line));

  size_t xyz[3] = {0, 0, 0};
  for (size_t c = 0; c < ncols; ++c)
    if (roles[c] == Role::X || roles[c] == Role::Y || roles[c] == Role::Z) xyz[static_cast<int>(roles[c])] = c;

  Map m;
  m.format = format;
  m.sourcePath = name;
  std::vector<char> keep(rows, 1);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  size_t kept = 0;
  for (size_t r = 0; r < rows; ++r) {
    const double* row = &values[r * ncols];
    const Eigen::Vector3d p(row[xyz[0]], row[xyz[1]], row[xyz[2]]);
    if (!p.allFinite()) {
      keep[r] = 0;
      continue;
    }
    lo = lo.cwiseMin(p);
    ++kept;
  }
  m.droppedInvalid = rows - kept;
  if (kept == 0)
    throwInput(name, "no valid points: all " + std::to_string(rows) + " rows have NaN or infinite coordinates");
  m.offset = chooseOffset(lo);
  detail::reserveHuge(m.points, kept);
  for (size_t r = 0; r < rows; ++r) {
    if (!keep[r]) continue;
    const double* row = &values[r * ncols];
    m.points.emplace_back(static_cast<float>(row[xyz[0]] - m.offset.x()),
                          static_cast<float>(row[xyz[1]] - m.offset.y()),
                          static_cast<float>(row[xyz[2]] - m.offset.z()));
  }

  std::vector<Column> cols;
  for (size_t c = 0; c < ncols; ++c) {
    if (c == xyz[0] || c == xyz[1] || c == xyz[2]) continue;
    Column col{names[c], roles[c], {}, 0};
    detail::reserveHuge(col.values, kept);
    for (size_t r = 0; r < rows; ++r)
      if (keep[r]) col.values.push_back(values[r * ncols + c]);
    cols.push_back(std::move(col));
  }
  std::vector<double>().swap(values);
  storeColumns(m, std::move(cols));
  return m;
}

}  // namespace formats

namespace {

// The file's bytes: mapped when it is a regular file (no copy, no zero-fill), read otherwise (a pipe).
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throwInput(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      size_ = static_cast<size_t>(st.st_size);
      void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, 0);
      if (p != MAP_FAILED) {
        map_ = p;
        data_ = static_cast<const char*>(p);
        return;
      }
    }
    char chunk[1 << 16];
    ssize_t n;
    while ((n = ::read(fd_, chunk, sizeof chunk)) > 0) copy_.append(chunk, static_cast<size_t>(n));
    if (n < 0) {
      ::close(fd_);
      throwInput(path, std::string("read error: ") + std::strerror(errno));
    }
    data_ = copy_.data();
    size_ = copy_.size();
  }
  ~FileBytes() {
    if (map_) ::munmap(map_, size_);
    ::close(fd_);
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  const char* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  int fd_ = -1;
  void* map_ = nullptr;
  const char* data_ = nullptr;
  size_t size_ = 0;
  std::string copy_;
};

}  // namespace

Map readAscii(const std::string& path, Progress& progress) {
  const FileBytes bytes(path);
  const auto slash = path.find_last_of('/');
  const auto dot = path.rfind('.');
  std::string ext =
      (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? path.substr(dot + 1) : "";
  ext = formats::lowerCase(ext);
  const bool known = ext == "xyz" || ext == "txt" || ext == "csv" || ext == "asc" || ext == "pts";
  return formats::parseAscii(bytes.data(), bytes.size(), path, known ? ext : "xyz", progress);
}

}  // namespace cc
