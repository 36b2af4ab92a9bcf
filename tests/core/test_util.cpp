#include "core/test_util.h"

#include <filesystem>

#include "test_paths.h"

namespace cc::test {

std::string scratchDir(const std::string& name) {
  const auto dir = std::filesystem::path(CC_BUILD_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string sharedData(const std::string& sub) {
  const auto dir = std::filesystem::path(CC_SHARED_DIR) / "data" / sub;
  std::error_code ec;
  return std::filesystem::exists(dir, ec) ? dir.string() : std::string();
}

}  // namespace cc::test
