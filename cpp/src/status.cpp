#include "snakeplan/status.hpp"

namespace snakeplan {

const char* status_name(Status status) noexcept {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::Finished: return "finished";
    case Status::ErrorNonFinite: return "non-finite value";
    case Status::ErrorInvalidLinkCount: return "invalid number of links";
    case Status::ErrorInvalidLinkLength: return "invalid link length";
    case Status::ErrorInvalidDiameter: return "invalid diameter";
    case Status::ErrorInvalidThetaMax: return "theta_max out of range";
    case Status::ErrorTooFewControlPoints: return "too few control points";
    case Status::ErrorInvalidPortions: return "invalid number of portions";
    case Status::ErrorInvalidParameter: return "invalid parameter";
    case Status::ErrorDiscontinuousChain: return "discontinuous chain";
    case Status::ErrorInvalidWorkspace: return "invalid workspace";
    case Status::ErrorInvalidObstacle: return "invalid obstacle";
    case Status::ErrorDimensionMismatch: return "dimension mismatch";
    case Status::ErrorDegeneratePath: return "degenerate path";
    case Status::ErrorPathTooShort: return "path too short";
    case Status::ErrorFeedLimitExceeded: return "feed limit exceeded";
    case Status::ErrorCapacityExceeded: return "capacity exceeded";
    case Status::ErrorNotInitialized: return "not initialized";
    case Status::ErrorCallbackFailed: return "callback failed";
  }
  return "unknown status";
}

}  // namespace snakeplan
