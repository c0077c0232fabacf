#pragma once
#include <Eigen/Core>
#include <vector>

namespace snakeplan {

using Vec3 = Eigen::Vector3d;  // 24 bytes, not over-aligned: safe in std::vector
using Mat3 = Eigen::Matrix3d;
using Points = std::vector<Vec3>;

constexpr double kPi = 3.14159265358979323846;
/// Largest |coordinate| or size accepted in a tank or an obstacle (cm): beyond it squared distances
/// overflow and the collision library fails; validation refuses larger values, naming the field.
constexpr double kMaxMagnitude = 1e12;
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace snakeplan
