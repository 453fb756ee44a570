#pragma once
// The one error type of camctl's fallible calls: bad user input (a file, a parameter,
// a video, a correspondence set) throws camctl::Error with a message that names the
// input and what is wrong with it.
#include <stdexcept>
#include <string>

namespace camctl {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace camctl
