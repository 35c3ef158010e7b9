#include "shared/wire/session.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

namespace couplet::wire {
namespace {

void bump(std::uint32_t& c) {
  if (c != std::numeric_limits<std::uint32_t>::max()) ++c;
}

bool is_handshake(std::uint8_t type) {
  return type == static_cast<std::uint8_t>(MessageType::kHello) ||
         type == static_cast<std::uint8_t>(MessageType::kHelloAck) ||
         type == static_cast<std::uint8_t>(MessageType::kHelloProof);
}

constexpr std::uint8_t kMagicLow = kMagic & 0xFFu;
constexpr std::uint8_t kMagicHigh = kMagic >> 8;

}  // namespace

void DropCounters::count(Status s) {
  switch (s) {
    case Status::kTruncated:
      bump(truncated);
      return;
    case Status::kOversized:
      bump(oversized);
      return;
    case Status::kBadMagic:
      bump(bad_magic);
      return;
    case Status::kBadVersion:
      bump(bad_version);
      return;
    case Status::kUnauthenticated:
      bump(unauthenticated);
      return;
    case Status::kUnknownType:
      bump(unknown_type);
      return;
    case Status::kReplay:
      bump(replay);
      return;
    default:
      bump(corrupt);
      return;
  }
}

std::uint64_t DropCounters::frames() const {
  return std::uint64_t{truncated} + oversized + bad_magic + bad_version + unauthenticated +
         unknown_type + corrupt + replay + wrong_sender + unexpected;
}

Status ReplayWindow::accept(std::uint32_t sequence) {
  if (highest_ && sequence <= *highest_) return Status::kReplay;
  highest_ = sequence;
  return Status::kOk;
}

StreamReassembler::StreamReassembler(std::span<std::uint8_t> ring) : ring_(ring) {
  closed_ = ring_.size() < kMaxFrameSize;
}

std::uint8_t StreamReassembler::at(std::size_t i) const {
  std::size_t k = start_ + i;
  if (k >= ring_.size()) k -= ring_.size();
  return ring_[k];
}

void StreamReassembler::drop(std::size_t n) {
  n = std::min(n, size_);
  size_ -= n;
  start_ = size_ == 0 ? 0 : (start_ + n) % ring_.size();
}

std::size_t StreamReassembler::push(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const std::span<std::uint8_t> space = writable();
    if (space.empty()) break;
    const std::size_t n = std::min(space.size(), bytes.size() - done);
    std::memcpy(space.data(), bytes.data() + done, n);
    commit(n);
    done += n;
  }
  return done;
}

std::span<std::uint8_t> StreamReassembler::writable() {
  if (closed_ || size_ == ring_.size()) return {};
  std::size_t tail = start_ + size_;
  if (tail >= ring_.size()) tail -= ring_.size();
  const std::size_t contiguous = tail >= start_ ? ring_.size() - tail : start_ - tail;
  return ring_.subspan(tail, contiguous);
}

void StreamReassembler::commit(std::size_t n) {
  size_ += std::min(n, ring_.size() - size_);
}

void StreamReassembler::skip(DropCounters& drops, bool version_mismatch) {
  if (!resyncing_) {
    resyncing_ = true;
    drops.count(version_mismatch ? Status::kBadVersion : Status::kBadMagic);
  }
  bump(drops.skipped_bytes);
  drop(1);
}

StreamEvent StreamReassembler::next(std::span<const std::uint8_t>& frame, DropCounters& drops) {
  if (pending_ != 0) consume();
  frame = {};
  if (closed_) return StreamEvent::kClose;
  for (;;) {
    // Look for magic and version byte by byte: a byte that cannot start a header is garbage.
    if (size_ < 1) return StreamEvent::kNeedMore;
    if (at(0) != kMagicLow) {
      skip(drops, false);
      continue;
    }
    if (size_ < 2) return StreamEvent::kNeedMore;
    if (at(1) != kMagicHigh) {
      skip(drops, false);
      continue;
    }
    if (size_ < 3) return StreamEvent::kNeedMore;
    if (at(2) != kVersion) {
      skip(drops, true);
      continue;
    }
    if (size_ < kHeaderSize) return StreamEvent::kNeedMore;
    const std::size_t length = std::size_t{at(4)} | (std::size_t{at(5)} << 8);
    if (length > kMaxPayload) {
      // Skipping would leave us reading attacker-chosen bytes as frames; the peer is broken.
      drops.count(Status::kOversized);
      closed_ = true;
      return StreamEvent::kClose;
    }
    const std::size_t total = kHeaderSize + length + kTagSize;
    if (size_ < total) return StreamEvent::kNeedMore;
    if (start_ + total > ring_.size()) {
      // The frame wraps: make the buffered bytes contiguous in place (no copy buffer needed).
      std::rotate(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(start_), ring_.end());
      start_ = 0;
    }
    frame = ring_.subspan(start_, total);
    pending_ = total;
    resyncing_ = false;
    return StreamEvent::kFrame;
  }
}

void StreamReassembler::consume() {
  drop(pending_);
  pending_ = 0;
}

void StreamReassembler::reject(DropCounters& drops) {
  if (pending_ == 0) return;
  pending_ = 0;
  resyncing_ = true;  // the rejected frame was counted by the caller; its bytes are one run
  bump(drops.skipped_bytes);
  drop(1);
}

void StreamReassembler::end_of_stream(DropCounters& drops) {
  if (pending_ != 0) consume();
  if (size_ > 0) drops.count(Status::kTruncated);
  size_ = 0;
  start_ = 0;
}

void StreamReassembler::reset() {
  start_ = 0;
  size_ = 0;
  pending_ = 0;
  resyncing_ = false;
  closed_ = ring_.size() < kMaxFrameSize;
}

void PeerSession::reset(const Key& handshake_key) {
  reassembler_.reset();
  key_ = handshake_key;
  window_.reset();
  peer_.reset();
  established_ = false;
}

void PeerSession::set_session_key(const Key& session_key) {
  key_ = session_key;
  established_ = true;
}

StreamEvent PeerSession::poll(Received& out) {
  for (;;) {
    std::span<const std::uint8_t> frame;
    const StreamEvent ev = reassembler_.next(frame, drops_);
    if (ev != StreamEvent::kFrame) return ev;
    const Result<FrameView> f = open_frame(key_, frame);
    if (!f.ok()) {
      drops_.count(f.status());
      reassembler_.reject(drops_);
      continue;
    }
    const Header h = f->header;
    if (peer_ && h.sender != *peer_) {
      bump(drops_.wrong_sender);
      reassembler_.consume();
      continue;
    }
    if (window_.accept(h.sequence) != Status::kOk) {
      drops_.count(Status::kReplay);
      reassembler_.consume();
      continue;
    }
    if (!peer_) peer_ = h.sender;
    if (is_known_type(h.type) && is_handshake(h.type) == established_) {
      bump(drops_.unexpected);
      reassembler_.consume();
      continue;
    }
    Result<Message> m = decode(h.type, f->payload);
    reassembler_.consume();
    if (!m.ok()) {
      drops_.count(m.status());
      continue;
    }
    out.header = h;
    out.message = std::move(*m);
    return StreamEvent::kFrame;
  }
}

}  // namespace couplet::wire
