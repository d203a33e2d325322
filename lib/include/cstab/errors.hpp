// The two kinds of failure every cstab command distinguishes (DESIGN section 7):
// bad input (exit code 2) and numerical failure (exit code 3).
#pragma once

#include <stdexcept>
#include <string>

namespace cstab {

// Bad input: the message names the file, the line where there is one, and the expected form.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A computation that could not be completed or certified; the message says what and where.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cstab
