#pragma once
// Which build produced a result: the source tree's commit (`git describe --dirty`, with
// "-dirty-<hash of the diff>" when the tree had uncommitted changes), the build type and the compiler. Written into every
// summary.json and printed by `ballast --version`. Defined in a file the build generates
// (tools/cmake/BuildInfo.cmake).
namespace ballast::coupling {

struct BuildInfo {
  const char* commit;
  const char* buildType;
  const char* compiler;
};

BuildInfo buildInfo();

}  // namespace ballast::coupling
