// The exit-code contract of the command-line tools (DESIGN §7) in one place: the body's
// return value on success; bad input (InputError) -> 2 with "name: error: ..."; a numerical
// failure or any other exception -> 3 with "name: numerical failure: ...". Never a crash.
#pragma once

#include "cstab/errors.hpp"

#include <exception>
#include <iostream>

namespace cstab {

template <class Body> int runCommand(const char* name, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // NumericalError and anything unexpected
    std::cerr << name << ": numerical failure: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace cstab
