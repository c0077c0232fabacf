#pragma once
// Internal helpers for input checks and their messages.
#include <cmath>
#include <sstream>
#include <string>

#include "snakeplan/types.hpp"

namespace snakeplan::detail {

inline bool finite(const Vec3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

/// Finite and within kMaxMagnitude in every coordinate.
inline bool bounded(const Vec3& p) { return finite(p) && p.cwiseAbs().maxCoeff() <= kMaxMagnitude; }

template <class T>
std::string str(const T& value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

inline std::string str(const Vec3& p) {
  return "(" + str(p.x()) + ", " + str(p.y()) + ", " + str(p.z()) + ")";
}

}  // namespace snakeplan::detail
