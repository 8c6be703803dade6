#include <filesystem>

#include "commands.hpp"

namespace legik::cli {

std::string defaultRobotPath() {
  const std::filesystem::path source = std::filesystem::path(LEGIK_SOURCE_DIR) / "robots/littledog/littledog.robot.json";
  return source.string();
}

}  // namespace legik::cli
