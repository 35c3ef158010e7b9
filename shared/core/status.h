// Errors as values for shared and firmware code: a Status code and a Result<T> that holds either
// a value or a non-ok Status. No exceptions, no heap.
#pragma once

#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

namespace couplet {

enum class Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument,   // a parameter outside its documented domain
  kOutOfRange,        // an index or offset past the end of its table
  kCapacityExceeded,  // a fixed-capacity container or buffer is full
  kNotFound,          // no such element, no path, no plan
  kTruncated,         // the input ended before the structure it announces
  kBadMagic,          // the input does not start with the expected magic number
  kBadVersion,        // a format version this build does not read
  kBadChecksum,       // CRC mismatch: the bytes were changed
  kCorrupt,           // structurally invalid contents (bad counts, unsorted offsets, ...)
  kUnauthenticated,   // a MAC did not verify
  kReplay,            // a sequence number already seen
  kUnknownType,       // a message or record type this build does not know
  kOversized,         // a length field above the format's bound
  kUnavailable,       // a resource (peer, socket) is not there right now
  kInternal,          // an invariant the code relies on does not hold
};

[[nodiscard]] constexpr const char* to_string(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kInvalidArgument:
      return "invalid argument";
    case Status::kOutOfRange:
      return "out of range";
    case Status::kCapacityExceeded:
      return "capacity exceeded";
    case Status::kNotFound:
      return "not found";
    case Status::kTruncated:
      return "truncated";
    case Status::kBadMagic:
      return "bad magic";
    case Status::kBadVersion:
      return "unsupported version";
    case Status::kBadChecksum:
      return "checksum mismatch";
    case Status::kCorrupt:
      return "corrupt";
    case Status::kUnauthenticated:
      return "authentication failed";
    case Status::kReplay:
      return "replayed sequence number";
    case Status::kUnknownType:
      return "unknown type";
    case Status::kOversized:
      return "oversized";
    case Status::kUnavailable:
      return "unavailable";
    case Status::kInternal:
      return "internal error";
  }
  return "unknown status";
}

// Either a T or a non-ok Status. T must be nothrow-destructible; no allocation happens here.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(const T& value) : ok_(true) { new (&storage_) T(value); }        // NOLINT
  Result(T&& value) : ok_(true) { new (&storage_) T(std::move(value)); }  // NOLINT
  Result(Status status) : ok_(false), status_(status) {}                  // NOLINT
  Result(const Result& o) : ok_(o.ok_), status_(o.status_) {
    if (ok_) new (&storage_) T(*o.ptr());
  }
  Result(Result&& o) noexcept : ok_(o.ok_), status_(o.status_) {
    if (ok_) new (&storage_) T(std::move(*o.ptr()));
  }
  Result& operator=(const Result& o) {
    if (this != &o) {
      reset();
      ok_ = o.ok_;
      status_ = o.status_;
      if (ok_) new (&storage_) T(*o.ptr());
    }
    return *this;
  }
  Result& operator=(Result&& o) noexcept {
    if (this != &o) {
      reset();
      ok_ = o.ok_;
      status_ = o.status_;
      if (ok_) new (&storage_) T(std::move(*o.ptr()));
    }
    return *this;
  }
  ~Result() { reset(); }

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] Status status() const { return ok_ ? Status::kOk : status_; }
  [[nodiscard]] T& value() & { return *ptr(); }
  [[nodiscard]] const T& value() const& { return *ptr(); }
  [[nodiscard]] T&& value() && { return std::move(*ptr()); }
  T* operator->() { return ptr(); }
  const T* operator->() const { return ptr(); }
  T& operator*() { return *ptr(); }
  const T& operator*() const { return *ptr(); }

 private:
  T* ptr() { return std::launder(reinterpret_cast<T*>(&storage_)); }
  const T* ptr() const { return std::launder(reinterpret_cast<const T*>(&storage_)); }
  void reset() {
    if (ok_) ptr()->~T();
    ok_ = false;
  }

  alignas(T) unsigned char storage_[sizeof(T)];
  bool ok_;
  Status status_ = Status::kOk;
};

}  // namespace couplet

namespace couplet::internal {
[[nodiscard]] constexpr Status status_of(Status s) {
  return s;
}
template <class T>
[[nodiscard]] Status status_of(const Result<T>& r) {
  return r.status();
}
}  // namespace couplet::internal

#define COUPLET_CONCAT_INNER_(a, b) a##b
#define COUPLET_CONCAT_(a, b) COUPLET_CONCAT_INNER_(a, b)

// Returns the Status of an expression (a Status or a Result) from the enclosing function when it
// is not ok.
#define COUPLET_TRY(expr)                                                               \
  do {                                                                                  \
    const ::couplet::Status couplet_try_status_ = ::couplet::internal::status_of(expr); \
    if (couplet_try_status_ != ::couplet::Status::kOk) return couplet_try_status_;      \
  } while (false)

// Evaluates a Result: returns its Status from the enclosing function when it is not ok, else
// moves its value into `lhs`, a new variable (`const Header h`) or an existing one.
//   COUPLET_TRY_ASSIGN(const Header h, parse_header(bytes));
#define COUPLET_TRY_ASSIGN(lhs, expr) \
  COUPLET_TRY_ASSIGN_IMPL_(COUPLET_CONCAT_(couplet_try_result_, __LINE__), lhs, expr)
#define COUPLET_TRY_ASSIGN_IMPL_(result, lhs, expr) \
  auto result = (expr);                             \
  if (!result.ok()) return result.status();         \
  lhs = std::move(result).value()
