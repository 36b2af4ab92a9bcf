// The one CSV formatting of every table cropcloud writes (the desktop app's exports, `run`, the subcommands):
// fields quoted when they hold a comma, a quote or a line break; numbers with fixed decimals, an empty cell where
// there is no measurement (NaN, Inf).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace cc {

std::string csvField(std::string_view s);
// decimals after the point; NaN/Inf -> "".
std::string csvNumber(double v, int decimals);
// The fields joined by commas, each through csvField, and a '\n'.
std::string csvLine(const std::vector<std::string>& fields);
// A header line, then one line per row.
std::string csvTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

}  // namespace cc
