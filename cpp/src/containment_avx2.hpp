#pragma once
// Four links' containment at once, for the common case of an evaluation: a link crossing the
// floor through the entrance, plainly inside (link_containment_excess's fast path, the same
// expressions in the same order, so a lane it settles is one link_containment_excess returns
// {0, 0} for). The other lanes go to link_containment_excess.
#include "snakeplan/tank.hpp"

namespace snakeplan::detail {

/// Bit k set where link a[k]-b[k] crosses the floor and link_containment_excess's square-root-free
/// test finds it inside (both excesses exactly 0). 0 when the CPU has no AVX2.
int plainly_contained_crossings4(const ContainmentLimits& limits, const Vec3* const a[4], const Vec3* const b[4]) noexcept;

}  // namespace snakeplan::detail
