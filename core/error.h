#pragma once
// One error type for the whole project, and the checks that throw it.

#include <sstream>
#include <stdexcept>
#include <string>

namespace mjnav {

/// Every error a user can cause. The message names the file, the field and the problem;
/// `main` prints it on one line and exits non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A file that could not be written (a full disk, no permission): the machine's problem, not
/// the input's, so callers that retry on bad input (the house generator) stop at once.
class WriteError : public Error {
 public:
  explicit WriteError(const std::string& message) : Error(message) {}
};

namespace internal {
[[noreturn]] void ThrowError(const std::string& message);
}  // namespace internal

}  // namespace mjnav

/// Throws mjnav::Error with a streamed message: MJNAV_FAIL("scene.json: rooms[2]: " << why).
#define MJNAV_FAIL(stream_expr)                                  \
  do {                                                           \
    std::ostringstream mjnav_fail_stream_;                       \
    mjnav_fail_stream_ << stream_expr;                           \
    ::mjnav::internal::ThrowError(mjnav_fail_stream_.str());     \
  } while (false)

/// Throws mjnav::Error with the streamed message when `cond` is false.
#define MJNAV_CHECK(cond, stream_expr) \
  do {                                 \
    if (!(cond)) MJNAV_FAIL(stream_expr); \
  } while (false)
