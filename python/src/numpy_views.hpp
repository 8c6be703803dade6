// NumPy views of C++ memory, and NumPy output arrays C++ writes into.
//
// Data keeps per-body and per-frame results in std::vector<Eigen::Vector3d> and
// std::vector<Eigen::Matrix3d>: each is one contiguous block of doubles (Vector3d is 3 doubles,
// Matrix3d 9 in column-major order, neither padded), so an (N, 3) or (N, 3, 3) NumPy array can
// view it without copying, with strides that read the column-major 3×3 blocks as R[k, i, j] =
// R_k(i, j). The vectors are sized once by Data's constructor and never resized, so a view stays
// valid for the lifetime of its owner, which it keeps alive.
#pragma once

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <string>
#include <vector>

#include "legik/error.hpp"

namespace legik::python {

namespace py = pybind11;

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Vector3d must be unpadded for the views");
static_assert(sizeof(Eigen::Matrix3d) == 9 * sizeof(double), "Matrix3d must be unpadded for the views");

// Read-only (N, 3) view of a vector of points, kept valid by `owner`.
inline py::array pointsView(const std::vector<Eigen::Vector3d>& v, py::handle owner) {
  constexpr py::ssize_t d = sizeof(double);
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{3}}, {3 * d, d},
              v.empty() ? nullptr : v.front().data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// Read-only (N, 3, 3) view of a vector of rotations: element [k, i, j] is R_k(i, j).
inline py::array rotationsView(const std::vector<Eigen::Matrix3d>& v, py::handle owner) {
  constexpr py::ssize_t d = sizeof(double);
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{3}, py::ssize_t{3}},
              {9 * d, d, 3 * d}, v.empty() ? nullptr : v.front().data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// A caller-provided output array as an Eigen map: it must be float64, rows × cols, writable and
// Fortran-ordered (column-major, as Eigen's matrices), e.g. numpy.zeros((3, nv), order="F"); C
// code then writes the caller's buffer directly. Anything else is refused rather than copied,
// because a copy would silently leave the caller's array unchanged.
template <int Rows>
Eigen::Map<Eigen::Matrix<double, Rows, Eigen::Dynamic>> outputMatrix(const py::object& out, py::ssize_t rows,
                                                                     py::ssize_t cols) {
  const std::string expected = "out must be a writable float64 array of shape (" + std::to_string(rows) + ", " +
                               std::to_string(cols) + ") in Fortran order (numpy.zeros((" + std::to_string(rows) +
                               ", " + std::to_string(cols) + "), order='F'))";
  if (!py::isinstance<py::array_t<double>>(out)) throw InvalidArgument(expected);
  auto a = py::reinterpret_borrow<py::array>(out);
  const bool fortran = (a.flags() & py::array::f_style) != 0;
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols || !a.writeable() || !fortran)
    throw InvalidArgument(expected);
  return {static_cast<double*>(a.mutable_data()), rows, cols};
}

}  // namespace legik::python
