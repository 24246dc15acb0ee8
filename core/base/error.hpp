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

// Runs `step` and returns what it returns; an Error it throws comes out as file_error(file, …):
// for a step that reads nothing itself but whose failure is that file's (a photo's measurement,
// a project's plan).
template <class Step>
decltype(auto) naming_file(const std::string& file, Step&& step) {
  try {
    return step();
  } catch (const Error& e) {
    throw file_error(file, e.what());
  }
}

}  // namespace suiboku
