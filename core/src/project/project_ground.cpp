// The one ground policy of a project's tables (project_tables.h): the z-ref when set, else the field ground.
#include <filesystem>

#include "cropcloud/error.h"
#include "cropcloud/ground_quality.h"
#include "cropcloud/project_tables.h"

namespace cc {

std::string resolveProjectPath(const std::string& mapPath, const std::string& projectFile) {
  namespace fs = std::filesystem;
  const fs::path p(mapPath);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path base = projectFile.empty() ? fs::current_path() : fs::absolute(fs::path(projectFile)).parent_path();
  return (base / p).lexically_normal().string();
}

std::vector<std::string> projectMapPaths(const Project& project, const std::string& projectFile) {
  std::vector<std::string> out;
  for (const std::string& m : project.mapPaths) out.push_back(resolveProjectPath(m, projectFile));
  return out;
}

std::string projectGroundMethod(const Project& project) {
  switch (project.zref.mode) {
    case ZRef::Mode::Level:
    case ZRef::Mode::Points: return "";
    case ZRef::Mode::Ground:
      if (!project.zref.groundMethod.empty()) return project.zref.groundMethod;
      break;
    case ZRef::Mode::None: break;
  }
  return project.fieldGround.empty() ? Project{}.fieldGround : project.fieldGround;
}

ProjectGround groundFromZRef(const ZRef& zref, const std::string& fallbackMethod, const Map& map,
                             const std::string& context, Progress& progress) {
  ProjectGround g;
  g.userLevel = zref.mode == ZRef::Mode::Level || zref.mode == ZRef::Mode::Points;
  g.model = groundForHeights(map, allIndices(map), zref, fallbackMethod, context, &g.notes, progress);
  if (zref.mode == ZRef::Mode::Level) g.name = "z-ref level";
  else if (zref.mode == ZRef::Mode::Points) g.name = "z-ref points";
  else g.name = zref.mode == ZRef::Mode::Ground && !zref.groundMethod.empty() ? zref.groundMethod : fallbackMethod;
  return g;
}

ProjectGround projectGround(const Project& project, const Map& map, Progress& progress) {
  const std::string method = projectGroundMethod(project);
  const char* context = project.zref.mode == ZRef::Mode::None ? "the project's field ground" : "the project's z-ref";
  return groundFromZRef(project.zref, method.empty() ? Project{}.fieldGround : method, map, context, progress);
}

}  // namespace cc
