#pragma once
// Conversions shared by the bind_*.cpp files: numpy <-> engine types, Outcome -> SnakeplanError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "snakeplan/bezier.hpp"
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"

namespace snakeplan::py_bind {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A failed Outcome on its way to Python, where module.cpp turns it into
/// snakeplan._core.SnakeplanError (a ValueError with .status and .code).
struct OutcomeError : std::runtime_error {
  explicit OutcomeError(const Outcome& o) : std::runtime_error(o.message), status(o.status) {}
  Status status;
};

inline void raise_if_error(const Outcome& outcome) {
  if (!outcome.ok()) throw OutcomeError(outcome);
}

/// (k, 3) array -> points; `what` names the argument in the error message.
inline Points to_points(const Array& array, const char* what) {
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw py::value_error(std::string(what) + " must be an array of shape (k, 3)");
  Points out(array.shape(0));
  auto view = array.unchecked<2>();
  for (py::ssize_t i = 0; i < array.shape(0); ++i) out[i] = Vec3(view(i, 0), view(i, 1), view(i, 2));
  return out;
}

inline Vec3 to_vec3(const Array& array, const char* what) {
  if (array.ndim() != 1 || array.shape(0) != 3) throw py::value_error(std::string(what) + " must have shape (3,)");
  auto view = array.unchecked<1>();
  return Vec3(view(0), view(1), view(2));
}

inline Array from_points(const Points& points) {
  Array out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i)
    for (int c = 0; c < 3; ++c) view(i, c) = points[i][c];
  return out;
}

inline Array from_vec3(const Vec3& p) {
  Array out(py::ssize_t{3});
  for (int c = 0; c < 3; ++c) out.mutable_at(c) = p[c];
  return out;
}

/// A flat vector reshaped to `shape` (copied into a new array).
inline Array from_vector(const std::vector<double>& values, std::vector<py::ssize_t> shape) {
  Array out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

inline std::vector<double> to_vector(const Array& array, const char* what) {
  if (array.ndim() != 1) throw py::value_error(std::string(what) + " must be a 1-D array");
  return std::vector<double>(array.data(), array.data() + array.shape(0));
}

/// One segment (m+1, 3) or a chain (S, m+1, 3) / list of (m_k+1, 3) arrays -> BezierChain.
inline BezierChain to_chain(const py::object& segments) {
  BezierChain chain;
  if (py::isinstance<py::array>(segments) && py::array(segments).ndim() == 3) {
    Array all = segments.cast<Array>();
    for (py::ssize_t s = 0; s < all.shape(0); ++s) {
      BezierCurve curve;
      for (py::ssize_t i = 0; i < all.shape(1); ++i)
        curve.control_points.emplace_back(all.at(s, i, 0), all.at(s, i, 1), all.at(s, i, 2));
      chain.segments.push_back(std::move(curve));
    }
    return chain;
  }
  if (py::isinstance<py::array>(segments)) {
    chain.segments.push_back({to_points(segments.cast<Array>(), "control_points")});
    return chain;
  }
  for (const py::handle& item : segments)
    chain.segments.push_back({to_points(py::reinterpret_borrow<py::object>(item).cast<Array>(), "segment")});
  return chain;
}

/// Name -> enum value through the engine's table (raises SnakeplanError naming `field`).
template <class E, std::size_t N>
E from_name(const std::array<EnumName<E>, N>& table, const std::string& name, const char* field) {
  E value = table.front().value;
  raise_if_error(parse_name(table, name, field, &value));
  return value;
}

inline Sampling to_sampling(const std::string& name) { return from_name(kSamplingNames, name, "sampling"); }

}  // namespace snakeplan::py_bind
