#pragma once

#include <string>
#include <utility>

namespace llama_description {

/// Outcome of loading or validating parameters: empty error means success.
struct Status {
  std::string error;  //!< one-line description of the problem, empty on success
  bool ok() const { return error.empty(); }
  static Status success() { return {}; }
  static Status failure(std::string message) { return {std::move(message)}; }
};

}  // namespace llama_description

/// Returns the Status of @p expr from the enclosing function when it is a failure.
#define LLAMA_RETURN_IF_ERROR(expr)                     \
  do {                                                  \
    const ::llama_description::Status _status = (expr); \
    if (!_status.ok()) return _status;                  \
  } while (0)
