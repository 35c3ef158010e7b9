// Per-connection receive state: a stream reassembler over a fixed ring (bytes in, candidate
// frames out), replay protection, and drop counters by reason. A PeerSession puts them together
// with the handshake's key switch; nothing here allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "shared/core/status.h"
#include "shared/wire/codec.h"
#include "shared/wire/frame.h"

namespace couplet::wire {

// Frames (and bytes) a connection refused, by reason. Counters saturate instead of wrapping.
struct DropCounters {
  std::uint32_t truncated = 0;        // the stream ended inside a frame
  std::uint32_t oversized = 0;        // a header announced more than kMaxPayload (closes)
  std::uint32_t bad_magic = 0;        // runs of garbage skipped to find the next header
  std::uint32_t bad_version = 0;      // a header of another protocol version (skipped)
  std::uint32_t unauthenticated = 0;  // tag mismatch: wrong key, changed bytes, false header
  std::uint32_t unknown_type = 0;     // authenticated, but a type this build does not know
  std::uint32_t corrupt = 0;          // authenticated, but the payload is malformed
  std::uint32_t replay = 0;           // sequence not above the highest seen
  std::uint32_t wrong_sender = 0;     // sender differs from the connection's peer
  std::uint32_t unexpected = 0;       // a handshake message after it, or another type before it
  std::uint32_t skipped_bytes = 0;    // bytes discarded while resynchronising

  // Adds one to the counter of a decoding error (kTruncated ... kReplay); others to `corrupt`.
  void count(Status s);
  // All refused frames and garbage runs (everything but skipped_bytes).
  [[nodiscard]] std::uint64_t frames() const;
};

// The highest sequence number seen from one sender: anything not above it is a replay.
class ReplayWindow {
 public:
  // kOk (and remembers `sequence`) or kReplay.
  [[nodiscard]] Status accept(std::uint32_t sequence);
  void reset() { highest_.reset(); }
  [[nodiscard]] std::optional<std::uint32_t> highest() const { return highest_; }

 private:
  std::optional<std::uint32_t> highest_;
};

enum class StreamEvent : std::uint8_t {
  kFrame,     // a frame is ready
  kNeedMore,  // feed more bytes
  kClose,     // the stream cannot continue (oversized length): close the connection
};

// Bytes in, candidate frames out, over caller-owned storage of at least kMaxFrameSize bytes.
// A candidate has a valid header and all its bytes; authenticating it is the caller's job, and a
// candidate that fails is rejected, which resumes the search one byte later, so a false header in
// garbage cannot swallow the real frames behind it. Bytes that cannot start a header are skipped.
// (A false header still holds back the frames behind it until its announced length has arrived;
// garbage only appears on a broken or hostile connection, never on a healthy TCP stream.)
class StreamReassembler {
 public:
  // A ring smaller than kMaxFrameSize could never hold a frame: the reassembler reports kClose.
  explicit StreamReassembler(std::span<std::uint8_t> ring);
  StreamReassembler(const StreamReassembler&) = delete;
  StreamReassembler& operator=(const StreamReassembler&) = delete;

  // Copies as many bytes as fit and returns how many; take frames out, then push the rest.
  [[nodiscard]] std::size_t push(std::span<const std::uint8_t> bytes);
  // Contiguous free space to read a socket into directly, then commit(n) what was written.
  [[nodiscard]] std::span<std::uint8_t> writable();
  void commit(std::size_t n);

  // The next candidate frame; `frame` points into the ring and stays valid until the next call
  // to next(), consume(), reject() or reset(). Skipped garbage and an oversized header are
  // counted in `drops`. After kClose the reassembler stays closed until reset().
  [[nodiscard]] StreamEvent next(std::span<const std::uint8_t>& frame, DropCounters& drops);
  // The candidate is done with (accepted, or authentic but refused): drop its bytes.
  void consume();
  // The candidate failed authentication: drop its first byte only and resynchronise.
  void reject(DropCounters& drops);
  // The peer closed: a partial frame left in the ring counts as truncated.
  void end_of_stream(DropCounters& drops);
  void reset();

  [[nodiscard]] std::size_t buffered() const { return size_; }
  [[nodiscard]] std::size_t capacity() const { return ring_.size(); }
  [[nodiscard]] bool closed() const { return closed_; }

 private:
  [[nodiscard]] std::uint8_t at(std::size_t i) const;
  void drop(std::size_t n);
  void skip(DropCounters& drops, bool version_mismatch);

  std::span<std::uint8_t> ring_;
  std::size_t start_ = 0;    // ring index of the first buffered byte
  std::size_t size_ = 0;     // buffered bytes
  std::size_t pending_ = 0;  // size of the candidate handed out by next(), 0 if none
  bool resyncing_ = false;   // inside a run of skipped bytes (counted once per run)
  bool closed_ = false;
};

// Owns the ring of a StreamReassembler.
template <std::size_t N>
struct RingStorage {
  static_assert(N >= kMaxFrameSize, "a ring must hold the largest frame");
  std::array<std::uint8_t, N> ring_storage_{};
};

// The receive side of one connection. Until set_session_key() it accepts only handshake
// messages tagged with the key given to reset() (the public handshake frame key); afterwards only
// non-handshake messages tagged with the session key. The sender of the first authenticated frame
// becomes the connection's peer.
class PeerSession {
 public:
  explicit PeerSession(std::span<std::uint8_t> ring) : reassembler_(ring) {}

  // A new connection on this slot: clears buffers, peer, sequence window and key state. The drop
  // counters are kept (they describe the slot); clear them with reset_drops().
  void reset(const Key& handshake_key);
  void set_session_key(const Key& session_key);
  void reset_drops() { drops_ = DropCounters{}; }

  [[nodiscard]] std::size_t push(std::span<const std::uint8_t> bytes) {
    return reassembler_.push(bytes);
  }
  [[nodiscard]] std::span<std::uint8_t> writable() { return reassembler_.writable(); }
  void commit(std::size_t n) { reassembler_.commit(n); }

  // The next authenticated, fresh, well-formed message; every other frame is dropped and
  // counted on the way. kClose: close the connection (then reset() before reusing the slot).
  [[nodiscard]] StreamEvent poll(Received& out);
  void end_of_stream() { reassembler_.end_of_stream(drops_); }

  [[nodiscard]] const DropCounters& drops() const { return drops_; }
  [[nodiscard]] std::optional<std::uint16_t> peer() const { return peer_; }
  [[nodiscard]] bool established() const { return established_; }
  [[nodiscard]] std::optional<std::uint32_t> highest_sequence() const { return window_.highest(); }

 private:
  StreamReassembler reassembler_;
  Key key_;
  ReplayWindow window_;
  DropCounters drops_;
  std::optional<std::uint16_t> peer_;
  bool established_ = false;
};

// A PeerSession with its own ring of N bytes (default: room for a largest frame and a half).
template <std::size_t N = 2048>
class PeerSessionBuffer : private RingStorage<N>, public PeerSession {
 public:
  PeerSessionBuffer() : PeerSession(std::span<std::uint8_t>(this->ring_storage_)) {}
  PeerSessionBuffer(const PeerSessionBuffer&) = delete;
  PeerSessionBuffer& operator=(const PeerSessionBuffer&) = delete;
};

// A StreamReassembler with its own ring of N bytes.
template <std::size_t N = 2048>
class StreamReassemblerBuffer : private RingStorage<N>, public StreamReassembler {
 public:
  StreamReassemblerBuffer() : StreamReassembler(std::span<std::uint8_t>(this->ring_storage_)) {}
};

}  // namespace couplet::wire
