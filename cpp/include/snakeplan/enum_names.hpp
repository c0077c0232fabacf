#pragma once
// One name table per enum, read both ways: value -> name for output and name -> value for
// configuration (the Python bindings and C++ config readers use the same tables). Each table
// lives next to its enum (kSamplingNames in bezier.hpp, kStopRuleNames in pso.hpp, ...).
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

/// Reads `name` ('-' accepted for '_') into *out; on failure ErrorInvalidParameter with a message
/// naming `field` and listing the known names. `out` is untouched on error.
template <class E, std::size_t N>
Outcome parse_name(const std::array<EnumName<E>, N>& table, std::string name, const char* field, E* out) {
  for (char& c : name)
    if (c == '-') c = '_';
  std::string known;
  for (const EnumName<E>& entry : table) {
    if (name == entry.name) {
      *out = entry.value;
      return Outcome::success();
    }
    known += (known.empty() ? "'" : ", '") + std::string(entry.name) + "'";
  }
  return Outcome::error(Status::ErrorInvalidParameter, std::string(field) + " must be one of " + known + " (got '" + name + "')");
}

}  // namespace snakeplan
