#pragma once
// One name table per enum, read both ways: value -> name for output and name -> value for
// configuration (the Python bindings and C++ config readers use the same tables). Each table
// lives next to its enum (kSamplingNames in bezier.hpp, kStopRuleNames in pso.hpp, ...), except
// kStatusNames, which is here at the end (status.hpp cannot include this file).
#include <array>
#include <cstddef>
#include <string>

#include "snakeplan/status.hpp"

namespace snakeplan {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// The name of `value` in `table`, or "unknown".
template <class E, std::size_t N>
const char* name_of(const std::array<EnumName<E>, N>& table, E value) noexcept {
  for (const EnumName<E>& entry : table)
    if (entry.value == value) return entry.name;
  return "unknown";
}

/// Reads `name` ('-' and '_' read alike) into *out; on failure ErrorInvalidParameter with a message
/// naming `field` and listing the known names. `out` is untouched on error.
template <class E, std::size_t N>
Outcome parse_name(const std::array<EnumName<E>, N>& table, std::string name, const char* field, E* out) {
  const auto normal = [](std::string text) {
    for (char& c : text)
      if (c == '-') c = '_';
    return text;
  };
  name = normal(name);
  std::string known;
  for (const EnumName<E>& entry : table) {
    if (name == normal(entry.name)) {
      *out = entry.value;
      return Outcome::success();
    }
    known += (known.empty() ? "'" : ", '") + std::string(entry.name) + "'";
  }
  return Outcome::error(Status::ErrorInvalidParameter, std::string(field) + " must be one of " + known + " (got '" + name + "')");
}

/// status_name()'s table: a short constant description of every Status.
inline constexpr std::array<EnumName<Status>, 20> kStatusNames = {{
    {Status::Ok, "ok"},
    {Status::Finished, "finished"},
    {Status::ErrorNonFinite, "non-finite value"},
    {Status::ErrorInvalidLinkCount, "invalid number of links"},
    {Status::ErrorInvalidLinkLength, "invalid link length"},
    {Status::ErrorInvalidDiameter, "invalid diameter"},
    {Status::ErrorInvalidThetaMax, "theta_max out of range"},
    {Status::ErrorTooFewControlPoints, "too few control points"},
    {Status::ErrorInvalidPortions, "invalid number of portions"},
    {Status::ErrorInvalidParameter, "invalid parameter"},
    {Status::ErrorDiscontinuousChain, "discontinuous chain"},
    {Status::ErrorInvalidWorkspace, "invalid workspace"},
    {Status::ErrorInvalidObstacle, "invalid obstacle"},
    {Status::ErrorDimensionMismatch, "dimension mismatch"},
    {Status::ErrorDegeneratePath, "degenerate path"},
    {Status::ErrorPathTooShort, "path too short"},
    {Status::ErrorFeedLimitExceeded, "feed limit exceeded"},
    {Status::ErrorCapacityExceeded, "capacity exceeded"},
    {Status::ErrorNotInitialized, "not initialized"},
    {Status::ErrorCallbackFailed, "callback failed"},
}};

}  // namespace snakeplan
