#pragma once

#include <stdexcept>
#include <string>

namespace erp {

// Bad user input (a file, a dimension, a view, an option). The front end prints the message as
// one line and exits with status 2; anything else escaping is a bug.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace erp
