// Result<T>: a value or a one-line error message, the project's substitute for
// std::expected (C++23). Libraries return it instead of throwing; apps print error()
// and exit non-zero. Not used on the real-time query path (queries return a Status).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace csef {

/// A one-line, human-readable error that names the file, key or value at fault.
struct Error {
  std::string message;
};

/// Either a T or an Error. Access value() only when ok().
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const noexcept { return state_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return std::get<0>(state_); }
  const T& operator*() const& { return std::get<0>(state_); }
  T* operator->() { return &std::get<0>(state_); }
  const T* operator->() const { return &std::get<0>(state_); }

  /// The error message; empty when ok().
  const std::string& error() const noexcept {
    static const std::string none;
    return ok() ? none : std::get<1>(state_).message;
  }

 private:
  std::variant<T, Error> state_;
};

/// Result of an operation with no value.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error.message)), failed_(true) {}  // NOLINT

  bool ok() const noexcept { return !failed_; }
  explicit operator bool() const noexcept { return ok(); }
  const std::string& error() const noexcept { return error_; }

 private:
  std::string error_;
  bool failed_ = false;
};

/// Convenience: return make_error("file.h5: not an HDF5 file");
inline Error make_error(std::string message) { return Error{std::move(message)}; }

/// The error of a failed result with "context: " in front, for passing a callee's one line
/// up with what the caller was doing: `if (!r) return with_context(path, r);`.
template <class T>
Error with_context(const std::string& context, const Result<T>& failed) {
  return make_error(context.empty() ? failed.error() : context + ": " + failed.error());
}

}  // namespace csef
