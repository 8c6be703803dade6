#include "walk_arguments.hpp"

#include <pybind11/stl.h>

#include <cstdio>
#include <type_traits>
#include <variant>

#include "legik/error.hpp"
#include "legik/terrain/boards.hpp"

namespace legik::python {

namespace {

std::string typeName(py::handle value) { return py::str(py::type::handle_of(value)); }

bool isPath(py::handle value) { return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"); }
std::string pathText(py::handle value) {
  return py::module_::import("os").attr("fspath")(value).cast<std::string>();
}

// A double as the command line would need to be given it to get the same double back.
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

template <class T>
T cast(const std::string& keyword, py::handle value, const char* wanted) {
  // A bool is an int in Python; a number option given True is a mistake, not a 1.
  if constexpr (!std::is_same_v<T, bool>)
    if (py::isinstance<py::bool_>(value))
      throw py::type_error("walk: setting '" + keyword + "' takes " + wanted + ", not bool");
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error("walk: setting '" + keyword + "' takes " + wanted + ", not " + typeName(value));
  }
}

// (t, vx, vy, wz) → "T:VX,VY,WZ"; (t, fx, fy, duration) → "T,FX,FY,DURATION"; (x, y, yaw) → "X,Y,YAW":
// the command line's text, parsed by the same code.
std::string tupleText(const std::string& keyword, py::handle item, std::size_t count, const char* after_first) {
  const std::vector<double> v = cast<std::vector<double>>(keyword, item, "numbers");
  if (v.size() != count)
    throw InvalidArgument("walk: each '" + keyword + "' is " + std::to_string(count) + " numbers, got " +
                          std::to_string(v.size()));
  std::string text = number(v[0]);
  for (std::size_t k = 1; k < v.size(); ++k) text += (k == 1 ? after_first : ",") + number(v[k]);
  return text;
}

bool isNumberSequence(py::handle value) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) return false;
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
  return seq.size() > 0 && (py::isinstance<py::float_>(seq[0]) || py::isinstance<py::int_>(seq[0]));
}

// A list option's items: one text, one tuple of numbers, or a sequence of either.
std::vector<std::string> texts(const std::string& keyword, py::handle value, std::size_t count, const char* after_first) {
  if (py::isinstance<py::str>(value)) return {value.cast<std::string>()};
  if (isNumberSequence(value)) return {tupleText(keyword, value, count, after_first)};
  if (!py::isinstance<py::sequence>(value))
    throw py::type_error("walk: setting '" + keyword + "' takes a text, a tuple of numbers or a list of them, not " + typeName(value));
  std::vector<std::string> out;
  for (py::handle item : value)
    out.push_back(py::isinstance<py::str>(item) ? item.cast<std::string>() : tupleText(keyword, item, count, after_first));
  return out;
}

// terrain: a board name or file as the command line, or a Board, or a HeightMap (crossed to its
// crossingLength).
void setTerrain(sim::WalkOptions& o, py::handle value) {
  o.terrain.clear();
  o.terrain_board.reset();
  if (value.is_none()) return;
  if (py::isinstance<Board>(value)) {
    o.terrain_board = value.cast<Board>();
  } else if (py::isinstance<HeightMap>(value)) {
    Board b;
    b.name = "map";
    b.map = value.cast<HeightMap>();
    b.length = crossingLength(b.map);
    o.terrain_board = b;
  } else if (isPath(value)) {
    o.terrain = pathText(value);
  } else {
    throw py::type_error("walk: terrain must be a board name, a .terrain.json path, a Board or a HeightMap, not " + typeName(value));
  }
}

// goal: "X,Y,YAW" or (x, y, yaw); a list of poses is a path (as path=).
void setGoal(sim::WalkOptions& o, py::handle value) {
  o.goal.clear();
  o.path_poses.clear();
  if (value.is_none()) return;
  if (py::isinstance<py::str>(value)) o.goal = value.cast<std::string>();
  else if (isNumberSequence(value)) o.goal = tupleText("goal", value, 3, ",");
  else o.path_poses = texts("goal", value, 3, ",");
}

// path: a *.path.json file, or the poses themselves.
void setPath(sim::WalkOptions& o, py::handle value) {
  o.path.clear();
  o.path_poses.clear();
  if (value.is_none()) return;
  if (isPath(value)) o.path = pathText(value);
  else o.path_poses = texts("path", value, 3, ",");
}

void setOption(sim::WalkOptions& o, const sim::WalkOption& row, py::handle value) {
  const std::string& key = row.name;
  if (key == "terrain") return setTerrain(o, value);
  if (key == "goal") return setGoal(o, value);
  if (key == "path") return setPath(o, value);
  if (key == "controller" && py::isinstance<BalanceMethod>(value)) {
    o.controller = toString(value.cast<BalanceMethod>());
    return;
  }
  std::visit(
      [&](auto member) {
        auto& field = o.*member;
        using T = std::remove_reference_t<decltype(field)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (key == "out" && value.is_none()) field.clear();
          else if (isPath(value)) field = pathText(value);
          else throw py::type_error("walk: setting '" + key + "' takes a text, not " + typeName(value));
        } else if constexpr (std::is_same_v<T, std::optional<double>>) {
          if (value.is_none()) field.reset();
          else field = cast<double>(key, value, "a number");
        } else if constexpr (std::is_same_v<T, unsigned>) {
          const long long v = cast<long long>(key, value, "an integer");
          if (v < 0 || v > 0xffffffffLL) throw InvalidArgument("walk: '" + key + "' must be in [0, 2^32), got " + std::to_string(v));
          field = static_cast<unsigned>(v);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          field = py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)
                      ? std::vector<double>{cast<double>(key, value, "a number")}
                      : cast<std::vector<double>>(key, value, "a list of numbers");
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          field = key == "command" ? texts(key, value, 4, ":") : texts(key, value, 4, ",");
        } else if constexpr (std::is_same_v<T, double>) {
          field = cast<double>(key, value, "a number");
        } else if constexpr (std::is_same_v<T, int>) {
          field = cast<int>(key, value, "an integer");
        } else {
          static_assert(std::is_same_v<T, bool>);
          field = cast<bool>(key, value, "True or False");
        }
      },
      row.field);
  sim::markGiven(o, row);
}

const sim::WalkOption* findOption(const std::string& name) {
  for (const sim::WalkOption& row : sim::walkOptions())
    if (row.name == name) return &row;
  return nullptr;
}

std::string known(bool settings_fields, bool video) {
  std::string names;
  for (const sim::WalkOption& row : sim::walkOptions())
    if (row.name != "robot") names += (names.empty() ? "" : ", ") + row.name;
  if (video) names += ", video";
  if (settings_fields) {
    names += "; and the settings";
    for (const SettingField& f : settingFields())
      if (!findOption(f.name)) names += " " + f.name;
  }
  return names;
}

}  // namespace

std::string dataDirectory() {
  static const std::string dir = [] {
    const py::object path = py::module_::import("os.path");
    const std::string module = py::module_::import("legik._legik").attr("__file__").cast<std::string>();
    const py::object installed =
        path.attr("normpath")(path.attr("join")(path.attr("dirname")(module), LEGIK_DATA_DIR_FROM_PACKAGE));
    if (path.attr("isdir")(path.attr("join")(installed, "robots")).cast<bool>()) return installed.cast<std::string>();
    return std::string(LEGIK_SOURCE_DIR);
  }();
  return dir;
}

WalkArguments pythonDefaults() {
  WalkArguments args;
  args.options.cycles = 1;
  args.options.out.clear();
  args.options.figures = false;
  args.options.physics_floor = false;
  return args;
}

void setArgument(WalkArguments& args, const std::string& keyword, py::handle value, bool settings_fields, bool video) {
  std::string name = keyword;
  if (name == "lambda_") name = "lambda";     // the attribute spelling (lambda is a Python keyword)
  if (name == "commands") name = "command";   // the plural of the first Python spelling
  if (name == "cycles" && value.is_none()) {  // None: as if not given
    args.options.cycles = pythonDefaults().options.cycles;
    args.options.cycles_given = false;
    return;
  }
  if (const sim::WalkOption* row = findOption(name); row && name != "robot") return setOption(args.options, *row, value);
  if (video && name == "video") {
    args.video = value.is_none() ? std::string() : pathText(value);
    return;
  }
  if (settings_fields)
    for (const SettingField& f : settingFields())
      if (f.name == name) {
        args.overrides.emplace_back(&f, py::reinterpret_borrow<py::object>(value));
        return;
      }
  throw InvalidArgument("walk: unknown setting '" + keyword + "' (known: " + known(settings_fields, video) + ")");
}

void setArguments(WalkArguments& args, const py::kwargs& kwargs, bool settings_fields, bool video) {
  for (auto [key, value] : kwargs) setArgument(args, py::str(key), value, settings_fields, video);
}

sim::WalkSettings settingsOf(const RobotDescription& robot, const WalkArguments& args) {
  sim::WalkSettings s = sim::makeSettings(robot, args.options, sim::parseMethod(args.options.controller));
  for (const auto& [field, value] : args.overrides) field->set(s, value);
  s.validate();
  return s;
}

RobotDescription robotArgument(py::handle robot) {
  if (py::isinstance<RobotDescription>(robot)) return robot.cast<RobotDescription>();
  if (isPath(robot)) return RobotDescription::load(pathText(robot));
  throw py::type_error("robot must be a RobotDescription or a *.robot.json path, not " + typeName(robot));
}

std::vector<std::string> walkOptionNames(bool per_controller) {
  std::vector<std::string> names;
  for (const sim::WalkOption& row : sim::walkOptions())
    if (per_controller || !row.per_controller) names.push_back(row.name);
  return names;
}

}  // namespace legik::python
