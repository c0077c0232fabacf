#include "snakeplan/target_chain_map.hpp"

#include "validation.hpp"

namespace snakeplan {

Outcome target_chain_map(const Vec3& entrance, const std::vector<ChainTarget>& targets, const TargetChainOptions& o,
                         AffineMap* out) {
  ChainSpec spec;
  spec.entrance = entrance;
  spec.order = o.order;
  spec.lower = o.box_min;
  spec.upper = o.box_max;
  spec.tangent_entry = o.tangent_entry;
  spec.rail_direction = o.rail_direction;
  spec.min_approach_length = o.min_approach_length;
  for (size_t k = 0; k < targets.size(); ++k) {
    if (!detail::finite(targets[k].at))
      return Outcome::error(Status::ErrorNonFinite, "targets[" + detail::str(k) + "].at is not finite");
    spec.targets.push_back(targets[k].at);
    spec.approaches.push_back(targets[k].how());
  }
  return chain_map(spec, out);
}

}  // namespace snakeplan
