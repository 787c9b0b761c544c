// Errors are values at the core boundary: every function that reads a file or validates user
// input returns Result<T>, never throws, never aborts. The message is formatted the way compilers
// report errors, `FILE:LINE: message`, so the UI and the CLI can show it as it is.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace kosei {

struct Error {
  std::string file;  // path as given by the caller; may be empty for in-memory input
  int line = 0;      // 1-based; 0 when the error has no line (e.g. "file not found")
  std::string message;

  // "FILE:LINE: message", "FILE: message" when line is 0, or just the message without a file.
  // Built by appends only: GCC 12 at -O3 warns falsely (-Wrestrict, GCC PR 105329) on
  // `"literal" + std::string` once inlined.
  std::string what() const {
    std::string out;
    if (!file.empty()) {
      out.append(file);
      if (line > 0) out.append(":").append(std::to_string(line));
      out.append(": ");
    } else if (line > 0) {
      out.append("line ").append(std::to_string(line)).append(": ");
    }
    return out.append(message);
  }
};

// A value or an Error. Deliberately small: ok(), value(), error(), and moving the value out.
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  // Precondition: ok().
  T& value() & { return std::get<0>(data_); }
  const T& value() const& { return std::get<0>(data_); }
  T&& value() && { return std::get<0>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  // Precondition: !ok().
  const Error& error() const { return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

// Result of an operation that produces nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

// Validation (validate_motion(), validate_ratios(), ...) returns a Status like every other check:
// Ok, or an Error with no file and no line whose message names the first problem. These two
// convert from and to the problem's text.
inline Status status_from_problem(std::string problem) {
  if (problem.empty()) return Ok{};
  return Error{"", 0, std::move(problem)};
}
// The error's message, empty for Ok (tests compare it with "", callers prefix it).
inline std::string problem_of(const Status& status) {
  return status.ok() ? std::string() : status.error().what();
}

}  // namespace kosei
