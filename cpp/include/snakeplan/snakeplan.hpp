#pragma once
// Umbrella header of the snakeplan engine.
#include "snakeplan/status.hpp"
#include "snakeplan/types.hpp"
#include "snakeplan/manipulator.hpp"
#include "snakeplan/bezier.hpp"
#include "snakeplan/guide_path.hpp"
#include "snakeplan/placement.hpp"
#include "snakeplan/joint_commands.hpp"
#include "snakeplan/kinematics.hpp"
#include "snakeplan/motion.hpp"
