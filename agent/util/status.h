// A Status is the result of an operation that can fail in an expected way
// (a malformed file, an unknown word, a missing session). It is OK or carries a
// code and a message; messages for file errors read "path:line: what is wrong".
// Result<T> holds either a value or a non-OK Status. Both are cheap to move and
// are not thread-safe to mutate concurrently. Both are [[nodiscard]]: a caller
// that means to ignore one says so with a comment at the call.
#ifndef GDA_AGENT_UTIL_STATUS_H_
#define GDA_AGENT_UTIL_STATUS_H_

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace gda {

enum class StatusCode { kOk, kInvalidArgument, kNotFound, kCorruption, kIoError, kUnsupported };

class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  static Status InvalidArgument(std::string msg) { return Status(StatusCode::kInvalidArgument, std::move(msg)); }
  static Status NotFound(std::string msg) { return Status(StatusCode::kNotFound, std::move(msg)); }
  static Status Corruption(std::string msg) { return Status(StatusCode::kCorruption, std::move(msg)); }
  static Status IoError(std::string msg) { return Status(StatusCode::kIoError, std::move(msg)); }
  static Status Unsupported(std::string msg) { return Status(StatusCode::kUnsupported, std::move(msg)); }
  // An error located in a text file: "path:line: msg".
  static Status AtLine(const std::string& path, int line, const std::string& msg) {
    return Corruption(path + ":" + std::to_string(line) + ": " + msg);
  }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  std::string ToString() const { return ok() ? "OK" : message_; }

 private:
  Status(StatusCode code, std::string msg) : code_(code), message_(std::move(msg)) {}
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// Either a T or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) { assert(!status_.ok()); }  // NOLINT

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  T& value() & { assert(ok()); return *value_; }
  const T& value() const& { assert(ok()); return *value_; }
  T&& value() && { assert(ok()); return std::move(*value_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace gda

// Returns early from the enclosing function when `expr` yields a non-OK Status.
#define GDA_RETURN_IF_ERROR(expr)            \
  do {                                       \
    ::gda::Status gda_status_ = (expr);      \
    if (!gda_status_.ok()) return gda_status_; \
  } while (0)

// `lhs = *rexpr;` when `rexpr` (a Result) holds a value, else returns its Status.
#define GDA_ASSIGN_OR_RETURN(lhs, rexpr) GDA_ASSIGN_OR_RETURN_IMPL_(GDA_CONCAT_(gda_result_, __LINE__), lhs, rexpr)
#define GDA_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, rexpr) \
  auto tmp = (rexpr);                               \
  if (!tmp.ok()) return tmp.status();               \
  lhs = std::move(*tmp)
#define GDA_CONCAT_(a, b) GDA_CONCAT_INNER_(a, b)
#define GDA_CONCAT_INNER_(a, b) a##b

#endif  // GDA_AGENT_UTIL_STATUS_H_
