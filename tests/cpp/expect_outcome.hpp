#pragma once
// Asserts that a setup-time call failed with `status` and a message naming `fragment`.
#include <gtest/gtest.h>

#include <string>

#include "snakeplan/status.hpp"

namespace snakeplan::test_support {

inline void expect_error(const Outcome& outcome, Status status, const std::string& fragment) {
  EXPECT_EQ(outcome.status, status) << outcome.message;
  EXPECT_NE(outcome.message.find(fragment), std::string::npos)
      << "message '" << outcome.message << "' lacks '" << fragment << "'";
}

}  // namespace snakeplan::test_support
