// Keyword arguments of legik.walk, walk_settings, robustness and sweep → the CLI's WalkOptions
// (legik/sim/walk_options.hpp, one table for both), then sim::makeSettings as the command line
// does; the WalkSettings fields the command line does not reach (walk_fields.cpp) on top.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "legik/sim/walk_options.hpp"
#include "walk_fields.hpp"

namespace legik::python {

struct WalkArguments {
  sim::WalkOptions options;
  std::vector<std::pair<const SettingField*, py::object>> overrides;  // applied after makeSettings
  std::string video;  // `legik walk --video`: the MP4 to write; empty: none
};

// The Python defaults differ from the command line's in what a script does not want by
// default: no files (out=None), no figures, no physics-floor timing, and cycles None: 1 on the
// flat floor, the cycles that cross a terrain.
WalkArguments pythonDefaults();

// Sets one keyword: a walk option (by its table name; `lambda_` is `lambda`, `commands` is
// `command`), else a WalkSettings field if `settings_fields`, else `video` if `video`.
// InvalidArgument naming the keyword and listing the known ones otherwise.
void setArgument(WalkArguments& args, const std::string& keyword, py::handle value, bool settings_fields, bool video);
void setArguments(WalkArguments& args, const py::kwargs& kwargs, bool settings_fields, bool video);

// The settings of `args` for its controller: makeSettings, then the overrides, validated.
sim::WalkSettings settingsOf(const RobotDescription& robot, const WalkArguments& args);

// A RobotDescription, or a *.robot.json path (str or os.PathLike) loaded.
RobotDescription robotArgument(py::handle robot);

// The folder holding robots/ and scripts/: an installation's share/legik beside the installed
// package, else the source tree the module was built from (as the command line finds its own).
std::string dataDirectory();

// Every walk option's keyword, in the table's order (what legik.walk_option_names() returns).
std::vector<std::string> walkOptionNames(bool per_controller);

}  // namespace legik::python
