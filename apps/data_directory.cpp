// Where the legik command finds its data (robots/, scripts/): relative to its own executable
// when installed (P/bin/legik → P/share/legik), else the source tree it was built from, so the
// installed command works from any folder and after the source tree is gone.
#include <filesystem>
#include <system_error>

#include "commands.hpp"

namespace legik::cli {

const std::filesystem::path& dataDirectory() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
      const std::filesystem::path installed = (exe.parent_path() / LEGIK_DATA_DIR_FROM_BIN).lexically_normal();
      if (std::filesystem::is_directory(installed / "robots", ec)) return installed;
    }
    return std::filesystem::path(LEGIK_SOURCE_DIR);
  }();
  return dir;
}

std::string defaultRobotPath() { return (dataDirectory() / "robots/littledog/littledog.robot.json").string(); }

std::string plotScriptPath(const std::string& name) { return (dataDirectory() / "scripts" / name).string(); }

}  // namespace legik::cli
