#include "core/test_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cropcloud/project.h"
#include "test_paths.h"

namespace cc::test {

std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(CC_BUILD_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string slurpFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int runCli(const std::string& dir, const std::string& args, std::string& out) {
  const std::string cmd =
      std::string(CC_BIN_DIR "/cropcloud-cli ") + args + " >" + dir + "/out.txt 2>" + dir + "/err.txt";
  const int status = std::system(cmd.c_str());
  out = slurpFile(dir + "/out.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

ErrorKind errorKindOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no cc::Error thrown";
  return ErrorKind::Cancelled;
}

void expectProjectRejected(const std::string& json) {
  try {
    projectFromJson(json, "p.cropcloud");
    ADD_FAILURE() << "accepted " << json;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << json;
    EXPECT_EQ(e.file(), "p.cropcloud") << json;
  }
}

std::string sharedData(const std::string& sub) {
  const auto dir = std::filesystem::path(CC_SHARED_DIR) / "data" / sub;
  std::error_code ec;
  return std::filesystem::exists(dir, ec) ? dir.string() : std::string();
}

std::vector<std::vector<std::string>> readCsvFile(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurpFile(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace cc::test
