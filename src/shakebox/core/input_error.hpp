// Bad input from the user (a config key, a file, a flag): reported with what and where,
// before any work starts. The command line turns it into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace shakebox::core {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace shakebox::core
