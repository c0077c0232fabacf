#include "snakeplan/obstacle.hpp"

namespace snakeplan {

std::vector<Obstacle> paper_obstacles() {
  // Sec. 5: rows "Obstacle 1" .. "Obstacle 6" at (x, z); each row has y = -30, -20, ..., 30.
  constexpr double kRows[6][2] = {{30, 10}, {-30, 10}, {0, 10}, {50, 20}, {-50, 20}, {0, 20}};
  std::vector<Obstacle> out;
  out.reserve(42);
  for (const auto& row : kRows)
    for (int k = 0; k < 7; ++k)
      out.push_back(Obstacle::sphere(static_cast<int>(out.size()), Vec3(row[0], -30.0 + 10.0 * k, row[1]), 1.0));
  return out;
}

}  // namespace snakeplan
