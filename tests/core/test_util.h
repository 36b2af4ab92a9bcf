// Helpers shared by the tests: scratch folders and the optional third-party data of ../shared.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "cropcloud/error.h"

namespace cc::test {

// A fresh folder under the build tree, removed and recreated on each call with the same name.
std::string scratchDir(const std::string& name);
// The whole file as bytes ("" when it cannot be read).
std::string slurpFile(const std::string& path);
// Runs the real cropcloud-cli with args (a shell fragment), stdout to dir/out.txt (also returned in out) and stderr
// to dir/err.txt; returns the exit code, or -1 when the process did not exit normally.
int runCli(const std::string& dir, const std::string& args, std::string& out);
// Rows of a plain CSV file (no quoted fields), cells split on ','; a trailing ',' gives a last empty cell.
std::vector<std::vector<std::string>> readCsvFile(const std::string& path);
// ../shared/data/<sub> if it exists, else "" (tests then GTEST_SKIP with a message).
std::string sharedData(const std::string& sub);

// The kind of the cc::Error that f throws; a test failure and ErrorKind::Cancelled when it throws none.
ErrorKind errorKindOf(const std::function<void()>& f);
// projectFromJson(json, "p.cropcloud") must refuse json with an Input error naming p.cropcloud.
void expectProjectRejected(const std::string& json);

}  // namespace cc::test

#define CC_REQUIRE_SHARED(var, sub)                                                              \
  const std::string var = ::cc::test::sharedData(sub);                                           \
  if (var.empty()) GTEST_SKIP() << "../shared/data/" << sub << " is not here; skipping real-data test"
