// The outlier options `plants` and `filter` share: "--outliers K,SIGMA" (statistical outlier removal, seed 001)
// and "--radius-outliers R,N" (radius outlier removal, seed 004), parsed with messages naming the option.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/csv_out.h"
#include "cropcloud/error.h"
#include "cropcloud/filters.h"

namespace cc::cli {

// "20,2" -> k 20, multiplier 2 (seed 001's mean + 2 sd); "3,4x" -> k 3, dropped above 4 x the median spacing
// (StatisticalOutlierParams::spacingMultiple); "none" or "0" -> k = 0 (the step off).
inline StatisticalOutlierParams parseOutlierOption(const std::string& text, const std::string& option) {
  if (text == "none" || text == "0") return {0, 0.0};
  std::string numbers = text;
  const bool spacing = !numbers.empty() && (numbers.back() == 'x' || numbers.back() == 'X');
  if (spacing) numbers.pop_back();
  const std::vector<double> v = parseNumberList(numbers, option);
  if (v.size() != 2)
    throwUsage(option, "'" + text + "' is not K,SIGMA nor K,Mx",
               "give the neighbour count and the sd multiplier, e.g. 20,2, or the multiple of the median spacing, "
               "e.g. 3,4x");
  if (!(v[0] >= 1 && v[0] <= 1e6 && v[0] == std::floor(v[0])))
    throwUsage(option, "K = " + text.substr(0, text.find(',')) + " is not a whole number of neighbours >= 1");
  if (spacing) {
    if (!(v[1] > 0)) throwUsage(option, "M must be a number > 0 (a multiple of the median spacing)");
    return {int(v[0]), 0.0, v[1]};
  }
  if (!(v[1] >= 0)) throwUsage(option, "SIGMA must be a number >= 0 (a multiple of the standard deviation)");
  return {int(v[0]), v[1]};
}

// The text parseOutlierOption reads back into p: "3,4x", "6,1.5" or "none".
inline std::string formatOutlierOption(const StatisticalOutlierParams& p) {
  if (p.k == 0) return "none";
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  return std::to_string(p.k) + "," + (p.spacingMultiple > 0 ? num(p.spacingMultiple) + "x" : num(p.stdMultiplier));
}

// "0.04,15" -> radius 0.04, at least 15 neighbours.
inline RadiusOutlierParams parseRadiusOutlierOption(const std::string& text, const std::string& option) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() != 2)
    throwUsage(option, "'" + text + "' is not R,N",
               "give the radius in map units and the neighbour count, e.g. 0.04,15");
  if (!(v[0] > 0)) throwUsage(option, "the radius R must be > 0");
  if (!(v[1] >= 0 && v[1] <= 1e9 && v[1] == std::floor(v[1])))
    throwUsage(option, "N must be a whole number of neighbours >= 0");
  return {v[0], int(v[1])};
}

}  // namespace cc::cli
