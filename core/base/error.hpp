// Error: the one exception type Suiboku throws for bad input or failed I/O. Its message is meant
// for the user and names the file (and the field, where there is one) that caused it.
#pragma once

#include <stdexcept>
#include <string>

namespace suiboku {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE: MESSAGE", or "FILE: FIELD: MESSAGE" when a field is given.
[[nodiscard]] inline Error file_error(const std::string& file, const std::string& message) {
  return Error(file + ": " + message);
}
[[nodiscard]] inline Error field_error(const std::string& file, const std::string& field,
                                       const std::string& message) {
  return Error(file + ": " + field + ": " + message);
}

}  // namespace suiboku
