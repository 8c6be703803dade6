#include "legik/urdf/terrain_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"

namespace legik {

namespace {

using nlohmann::json;

std::string num(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace

Board loadBoard(const std::string& name_or_path, unsigned seed) {
  for (const std::string& known : boardNames())
    if (name_or_path == known) return makeBoard(name_or_path, seed);
  if (!std::filesystem::exists(name_or_path))
    return makeBoard(name_or_path, seed);  // not a file either: the unknown-board error lists the boards
  TerrainFile file = loadTerrainFile(name_or_path);
  Board b;
  b.name = name_or_path;
  b.map = std::move(file.map);
  b.length = crossingLength(b.map);
  b.friction = file.friction;
  return b;
}

TerrainFile loadTerrainFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open the terrain file");
  std::stringstream text;
  text << in.rdbuf();
  return parseTerrainFile(text.str(), path);
}

TerrainFile parseTerrainFile(const std::string& text, const std::string& path, double max_heights) {
  auto fail = [&](const std::string& what) -> void { throw ModelError(path + ": " + what); };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw ModelError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) fail("a terrain file is a JSON object with 'resolution', 'origin' and 'heights'");
  for (const char* key : {"resolution", "origin", "heights"})
    if (!j.contains(key)) fail(std::string("missing field '") + key + "'");
  const json& res = j.at("resolution");
  if (!res.is_number()) fail("field 'resolution' must be a number");
  const double resolution = res.get<double>();
  if (!std::isfinite(resolution) || resolution <= 0) fail("field 'resolution' must be a finite number > 0, got " + num(resolution));
  if (resolution > bounds::max_length) fail("field 'resolution' " + num(resolution) + " m is beyond " + num(bounds::max_length) + " m");
  const json& o = j.at("origin");
  if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number()) fail("field 'origin' must be [x0, y0]");
  const Eigen::Vector2d origin(o[0].get<double>(), o[1].get<double>());
  if (!origin.allFinite() || origin.cwiseAbs().maxCoeff() > bounds::max_length)
    fail("field 'origin' must be finite and within " + num(bounds::max_length) + " m, got [" + num(origin.x()) + ", " +
         num(origin.y()) + "]");
  const json& rows = j.at("heights");
  if (!rows.is_array() || rows.size() < 2) fail("field 'heights' must be a list of at least two rows");
  if (!rows[0].is_array() || rows[0].size() < 2) fail("heights row 0 must be a list of at least two numbers");
  const size_t cols = rows[0].size();
  // Refused before anything is allocated for it.
  if (static_cast<double>(rows.size()) * static_cast<double>(cols) > max_heights)
    fail("a grid of " + std::to_string(rows.size()) + " x " + std::to_string(cols) + " heights is beyond the " +
         num(max_heights) + " a terrain may hold");
  std::vector<double> heights;
  heights.reserve(rows.size() * cols);
  for (size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    if (!row.is_array()) fail("heights row " + std::to_string(i) + " must be a list of numbers");
    if (row.size() != cols)
      fail("ragged heights: row " + std::to_string(i) + " has " + std::to_string(row.size()) + " values, row 0 has " +
           std::to_string(cols));
    for (size_t c = 0; c < cols; ++c) {
      // nlohmann reads NaN and Infinity as null (JSON has no such numbers).
      if (!row[c].is_number()) fail("heights[" + std::to_string(i) + "][" + std::to_string(c) + "] must be a finite number");
      const double z = row[c].get<double>();
      if (!std::isfinite(z) || std::abs(z) > bounds::max_length)
        fail("heights[" + std::to_string(i) + "][" + std::to_string(c) + "] = " + num(z) + " must be finite and within " +
             num(bounds::max_length) + " m");
      heights.push_back(z);
    }
  }
  TerrainFile t;
  if (j.contains("friction")) {
    const json& f = j.at("friction");
    if (!f.is_number() || !std::isfinite(f.get<double>()) || f.get<double>() <= 0 || f.get<double>() > 10)
      fail("field 'friction' must be a number in (0, 10]");
    t.friction = f.get<double>();
  }
  t.map = HeightMap(resolution, origin, static_cast<int>(rows.size()), static_cast<int>(cols), std::move(heights));
  return t;
}

std::string terrainFileText(const HeightMap& map, double friction) {
  std::ostringstream out;
  out << "{\"resolution\": " << num(map.resolution()) << ", \"origin\": [" << num(map.origin().x()) << ", "
      << num(map.origin().y()) << "],";
  if (friction > 0) out << " \"friction\": " << num(friction) << ",";
  out << "\n \"heights\": [\n";
  for (int i = 0; i < map.rows(); ++i) {
    out << "  [";
    for (int c = 0; c < map.cols(); ++c) out << (c ? ", " : "") << num(map.at(i, c));
    out << "]" << (i + 1 < map.rows() ? "," : "") << "\n";
  }
  out << " ]}\n";
  return out.str();
}

}  // namespace legik
