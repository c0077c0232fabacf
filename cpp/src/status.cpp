#include "snakeplan/status.hpp"

#include <cstring>

#include "snakeplan/enum_names.hpp"

namespace snakeplan {

const char* status_name(Status status) noexcept {
  const char* name = name_of(kStatusNames, status);
  return std::strcmp(name, "unknown") == 0 ? "unknown status" : name;
}

}  // namespace snakeplan
