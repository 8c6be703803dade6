// Terrain (legik/terrain/): height maps and the built-in boards.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <vector>

#include "bindings.hpp"
#include "legik/terrain/boards.hpp"
#include "legik/terrain/height_map.hpp"

namespace legik::python {

namespace {

// heights[i, j]: the ground at x = x0 + j·resolution, y = y0 + i·resolution (the file's layout).
HeightMap heightMapFromArray(const Eigen::MatrixXd& heights, double resolution, const Eigen::Vector2d& origin) {
  std::vector<double> row_major(static_cast<size_t>(heights.size()));
  for (Eigen::Index i = 0; i < heights.rows(); ++i)
    for (Eigen::Index j = 0; j < heights.cols(); ++j) row_major[i * heights.cols() + j] = heights(i, j);
  return HeightMap(resolution, origin, static_cast<int>(heights.rows()), static_cast<int>(heights.cols()),
                   std::move(row_major));
}

Eigen::MatrixXd heightArray(const HeightMap& map) {
  Eigen::MatrixXd out(map.rows(), map.cols());
  for (int i = 0; i < map.rows(); ++i)
    for (int j = 0; j < map.cols(); ++j) out(i, j) = map.at(i, j);
  return out;
}

}  // namespace

void bindTerrain(py::module_& m) {
  py::class_<HeightMap>(m, "HeightMap",
                        "the ground as a grid: heights[i, j] at x = x0 + j*resolution, y = y0 + i*resolution (m); "
                        "bilinear between grid points, z = 0 outside; HeightMap() is the flat floor")
      .def(py::init<>())
      .def(py::init(&heightMapFromArray), py::arg("heights"), py::arg("resolution"), py::arg("origin"),
           "raises InvalidArgument for a resolution <= 0, a non-finite origin or height")
      .def_property_readonly("empty", &HeightMap::empty)
      .def_property_readonly("resolution", &HeightMap::resolution)
      .def_property_readonly("origin", &HeightMap::origin)
      .def_property_readonly("heights", &heightArray, "a copy, shape (rows, cols)")
      .def("height", py::overload_cast<double, double>(&HeightMap::height, py::const_), py::arg("x"), py::arg("y"))
      .def("normal", [](const HeightMap& h, double x, double y) { return h.normal(Eigen::Vector2d(x, y)); },
           py::arg("x"), py::arg("y"), "upward unit normal of the surface")
      .def("__repr__", [](const HeightMap& h) {
        return h.empty() ? std::string("<legik.HeightMap flat>")
                         : "<legik.HeightMap " + std::to_string(h.rows()) + " x " + std::to_string(h.cols()) + " at " +
                               std::to_string(h.resolution()) + " m>";
      });
  py::class_<Board>(m, "Board", "a terrain to cross: its map, the forward length that crosses it, its friction")
      .def(py::init<>())
      .def_readwrite("name", &Board::name)
      .def_readwrite("map", &Board::map)
      .def_readwrite("length", &Board::length, "m of forward walk that crosses the board")
      .def_readwrite("friction", &Board::friction, "the ground's friction coefficient; < 0: the robot's")
      .def("__repr__", [](const Board& b) { return "<legik.Board '" + b.name + "', " + std::to_string(b.length) + " m>"; });
  m.def("board_names", &boardNames, "the built-in boards");
  m.def("board", &makeBoard, py::arg("name"), py::arg("seed") = 1,
        "a built-in board (seed: the rocks'); raises InvalidArgument listing the boards for an unknown name");
  m.def("crossing_length", &crossingLength, py::arg("map"),
        "the forward length that crosses a map: its last non-zero height's x (at least 0.12 m) plus 0.2 m");
  m.def("crossing_cycles", &crossingCycles, py::arg("board"), py::arg("stride"), "gait cycles of `stride` that cross it");
}

}  // namespace legik::python
