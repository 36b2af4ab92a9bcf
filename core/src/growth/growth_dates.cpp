// Dates of growth maps: ISO calendar dates typed by the user, and the creation date of a LAS/LAZ header.
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cropcloud/error.h"
#include "cropcloud/growth.h"

namespace cc {
namespace {

bool isLeap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int daysInMonth(int y, int m) {
  static constexpr std::array<int, 12> kDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && isLeap(y) ? 29 : kDays[size_t(m - 1)];
}

std::string formatDate(int y, int m, int d) {
  char buf[40];  // room for any int, so the compiler can see nothing is cut
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", y, m, d);
  return buf;
}

// Reads digits from s[pos..]; false when there are none or more than maxDigits.
bool readNumber(const std::string& s, size_t& pos, int maxDigits, int& value) {
  const size_t start = pos;
  value = 0;
  while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9' && int(pos - start) < maxDigits)
    value = value * 10 + (s[pos++] - '0');
  return pos > start && (pos >= s.size() || s[pos] < '0' || s[pos] > '9');
}

}  // namespace

std::string parseIsoDate(const std::string& textIn, const std::string& what) {
  std::string text = textIn;
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.pop_back();
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.erase(text.begin());
  const size_t t = text.find_first_of("Tt ");
  const std::string date = t == std::string::npos ? text : text.substr(0, t);
  const std::string hint = "write dates as YYYY-MM-DD, e.g. 2024-05-15";
  int y = 0, m = 0, d = 0;
  size_t pos = 0;
  const bool shape = readNumber(date, pos, 4, y) && pos == 4 && pos < date.size() && date[pos++] == '-' &&
                     readNumber(date, pos, 2, m) && pos < date.size() && date[pos++] == '-' &&
                     readNumber(date, pos, 2, d) && pos == date.size();
  if (!shape) throwUsage(what, "'" + textIn + "' is not a date", hint);
  if (y < 1900 || m < 1 || m > 12 || d < 1 || d > daysInMonth(y, m))
    throwUsage(what, "'" + textIn + "' is not a calendar date", hint);
  return formatDate(y, m, d);
}

long daysSinceEpoch(const std::string& isoDate) {
  const std::string d = parseIsoDate(isoDate, "date");
  const int y = std::stoi(d.substr(0, 4)), m = std::stoi(d.substr(5, 2)), day = std::stoi(d.substr(8, 2));
  long days = 0;
  for (int yy = 1970; yy < y; ++yy) days += isLeap(yy) ? 366 : 365;
  for (int yy = y; yy < 1970; ++yy) days -= isLeap(yy) ? 366 : 365;
  for (int mm = 1; mm < m; ++mm) days += daysInMonth(y, mm);
  return days + day - 1;
}

std::string lasCreationDate(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInput(path, "cannot open the map to read its date");
  std::array<char, 94> h{};
  in.read(h.data(), h.size());
  if (in.gcount() < 4 || std::memcmp(h.data(), "LASF", 4) != 0) return {};
  if (in.gcount() < static_cast<std::streamsize>(h.size())) throwInput(path, "the LAS header is truncated");
  uint16_t day = 0, year = 0;
  std::memcpy(&day, h.data() + 90, 2);
  std::memcpy(&year, h.data() + 92, 2);
  if (day == 0 || year == 0) return {};
  if (year < 1900 || day > (isLeap(year) ? 366 : 365))
    throwInput(path, "the LAS header's creation date (day " + std::to_string(day) + " of " + std::to_string(year) +
                         ") is not a date",
               "give the map's date with --dates");
  int m = 1, rest = day;
  while (rest > daysInMonth(year, m)) rest -= daysInMonth(year, m++);
  return formatDate(year, m, rest);
}

}  // namespace cc
