#pragma once
// The world of Sec. 4.1 (umbrella header): the tank workspace W with its entrance hole in the
// floor (tank.hpp), the obstacles (obstacle.hpp) and the collision world that measures link
// clearances against their envelopes (collision_world.hpp).
#include "snakeplan/collision_world.hpp"
#include "snakeplan/obstacle.hpp"
#include "snakeplan/tank.hpp"
