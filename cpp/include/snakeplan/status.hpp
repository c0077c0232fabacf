#pragma once
// One status enum for the whole engine (after Ruckig's Result): 0 and 1 are normal states,
// negative values are errors grouped by hundreds. Setup-time functions return an Outcome
// (status plus a message naming the field); the real-time tracker returns a bare Status.
#include <string>

namespace snakeplan {

enum class Status : int {
  Ok = 0,        ///< Success; for the tracker: working, more ticks to go.
  Finished = 1,  ///< Tracker: the tip has reached the end of the plan.

  // -1xx: invalid input (the message names the field)
  ErrorNonFinite = -100,             ///< A coordinate or parameter is NaN or infinite.
  ErrorInvalidLinkCount = -101,      ///< Number of links < 1 (or above a capacity).
  ErrorInvalidLinkLength = -102,     ///< Link length <= 0.
  ErrorInvalidDiameter = -103,       ///< Link diameter <= 0.
  ErrorInvalidThetaMax = -104,       ///< theta_max outside (0, pi).
  ErrorTooFewControlPoints = -105,   ///< A Bezier curve needs at least 2 control points.
  ErrorInvalidPortions = -106,       ///< Portions (samples) per segment < 1.
  ErrorInvalidParameter = -107,      ///< Any other out-of-range option (message names it).
  ErrorDiscontinuousChain = -108,    ///< Consecutive chain segments do not meet.
  ErrorInvalidWorkspace = -109,      ///< Tank box empty or inverted, entrance off the floor.
  ErrorInvalidObstacle = -110,       ///< Obstacle with a bad size or mesh.
  ErrorDimensionMismatch = -111,     ///< Array sizes do not agree (e.g. affine map vs bounds).

  // -2xx: geometry that cannot be placed
  ErrorDegeneratePath = -200,        ///< The path has zero length (all control points coincide).
  ErrorPathTooShort = -201,          ///< The polyline behind the tip is shorter than the arm.
  ErrorFeedLimitExceeded = -202,     ///< Tracker: the base would rise above the feed limit.

  // -3xx: capacity (real-time code with buffers sized at setup)
  ErrorCapacityExceeded = -300,      ///< More data than the buffers reserved at setup.
  ErrorNotInitialized = -301,        ///< Used before a successful setup.

  // -4xx: failures reported by caller-supplied code
  ErrorCallbackFailed = -400,        ///< An objective or callback handed to the engine threw.
};

/// A short constant description of a status (no allocation).
const char* status_name(Status status) noexcept;

/// Result of a setup-time call: a status and, on error, a message naming the field and problem.
struct Outcome {
  Status status = Status::Ok;
  std::string message;

  bool ok() const noexcept { return status == Status::Ok; }
  static Outcome success() { return {}; }
  static Outcome error(Status s, std::string msg) { return {s, std::move(msg)}; }
};

}  // namespace snakeplan
