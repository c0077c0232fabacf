#pragma once
// Every TimedMotion that reaches C++ from Python (an argument, or self of a method or property)
// is a constructed one. The class has no constructor (timed_motion() makes them), but Python
// can still allocate a bare instance (pybind11_object.__new__(TimedMotion)), whose C++ storage
// pybind11 allocates on first use without constructing it: reading it is undefined (the tracker
// raised bad_array_new_length). This caster refuses such an instance with a SnakeplanError.
// Include it (instead of common.hpp) in every file that binds or takes a TimedMotion.
#include "common.hpp"
#include "snakeplan/timing.hpp"

namespace pybind11::detail {

template <>
class type_caster<snakeplan::TimedMotion> : public type_caster_base<snakeplan::TimedMotion> {
 public:
  bool load(handle src, bool convert) {
    if (!type_caster_base<snakeplan::TimedMotion>::load(src, convert)) return false;
    if (src.is_none()) return true;  // a None pointer: pybind11's own rules
    auto* inst = reinterpret_cast<instance*>(src.ptr());
    const value_and_holder v_h = inst->get_value_and_holder(get_type_info(typeid(snakeplan::TimedMotion)));
    if (!v_h || !v_h.holder_constructed())
      throw snakeplan::py_bind::OutcomeError(snakeplan::Outcome::error(
          snakeplan::Status::ErrorNotInitialized,
          "this TimedMotion is empty (allocated by __new__ without a constructor): get one from timed_motion()"));
    return true;
  }
};

}  // namespace pybind11::detail
