#include "walk_options.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <type_traits>
#include <variant>

#include "commands.hpp"

namespace legik::cli {

void addWalkOptions(CLI::App& cmd, WalkOptions& o, bool with_controller) {
  o.robot = defaultRobotPath();
  for (const sim::WalkOption& row : sim::walkOptions()) {
    if (row.per_controller && !with_controller) continue;
    const std::string flag = sim::commandLineName(row);
    std::visit(
        [&](auto member) {
          auto& field = o.*member;
          using T = std::remove_reference_t<decltype(field)>;
          if constexpr (std::is_same_v<T, bool>) {
            cmd.add_flag("!" + flag, field, row.help);
          } else {
            CLI::Option* option = cmd.add_option(flag, field, row.help);
            if (row.shows_default) option->capture_default_str();
            if (row.existing_file) option->check(CLI::ExistingFile);
            if constexpr (std::is_same_v<T, std::vector<double>>) option->delimiter(',');
            if constexpr (std::is_same_v<T, std::vector<std::string>>) option->take_all();
            option->each([&o, &row](const std::string&) { sim::markGiven(o, row); });
          }
        },
        row.field);
  }
}

void plotFigures(const std::string& out, const std::string& name) {
  const std::string script = plotScriptPath(name);
  if (!std::filesystem::exists(script) || std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0) {
    std::cerr << "legik: figures skipped (needs /usr/bin/python3 with matplotlib and " << script << ")\n";
    return;
  }
  std::cout.flush();
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "legik: plotting failed: " << cmd << "\n";
}

}  // namespace legik::cli
