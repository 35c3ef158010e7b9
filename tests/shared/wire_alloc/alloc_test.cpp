// Encoding, decoding, reassembly and the handshake must not touch the heap
// (docs/firmware-rules.md). This folder is its own executable because it replaces the global
// allocation functions.
#include <doctest/doctest.h>

#include "tests/support/counting_new.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <vector>

#include "shared/wire/codec.h"
#include "shared/wire/handshake.h"
#include "shared/wire/session.h"
#include "tests/shared/wire/samples.h"

using couplet::testing::g_allocations;
using couplet::testing::g_counting;

namespace {
// Counting starts inside a Window only.
const bool g_counting_off = (g_counting = false, true);
}  // namespace

// C allocations too (libsodium is C), through glibc's own entry points. AddressSanitizer
// intercepts malloc itself, so there only operator new is counted.
#if !defined(__SANITIZE_ADDRESS__)
namespace {
void note() {
  couplet::testing::note_allocation();
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) noexcept {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) noexcept {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) noexcept {
  note();
  return __libc_realloc(p, n);
}
void free(void* p) noexcept {
  __libc_free(p);
}
void* aligned_alloc(std::size_t a, std::size_t n) noexcept {
  note();
  return __libc_memalign(a, n);
}
void* memalign(std::size_t a, std::size_t n) noexcept {
  note();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) noexcept {
  note();
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
constexpr bool kCountsMalloc = true;
#else
constexpr bool kCountsMalloc = false;
#endif

using namespace couplet;
using namespace couplet::wire;

namespace {

void* volatile g_sink = nullptr;  // keeps the optimiser from removing the probe allocations

struct Window {
  Window() {
    g_allocations = 0;
    g_counting = true;
  }
  ~Window() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

}  // namespace

TEST_CASE("the counting hooks see operator new and malloc") {
  long seen = 0;
  {
    Window w;
    g_sink = ::operator new(64);
    ::operator delete(g_sink);
    seen = w.count();
  }
  CHECK(seen >= 1);
  if (kCountsMalloc) {
    Window w;
    g_sink = std::malloc(32);
    std::free(g_sink);
    seen = w.count();
    CHECK(seen >= 1);
  }
}

// Static like the firmware's: no allocation to set them up during the window either.
PeerSessionBuffer<> g_session;
std::array<std::uint8_t, kMaxFrameSize> g_frame;

TEST_CASE("encode, frame, decode, reassembly and the handshake allocate nothing") {
  REQUIRE(couplet::wire::testing::kWireReady);
  const std::vector<Message> samples = couplet::wire::testing::sample_messages();
  const Key key = couplet::wire::testing::key_of(1);
  Received received;
  std::size_t encoded = 0, decoded = 0, polled = 0, equal = 0;
  bool handshake_done = false;
  g_session.reset(key);
  g_session.set_session_key(key);  // this test is about the codec, not the phases
  FrameEncoder enc(5);
  Handshake initiator, responder;
  // Drawn before the window: key generation is the deploy's and the connection's set-up.
  const KeyPair keys[2] = {generate_keypair(), generate_keypair()};
  const KeyPair ephemerals[2] = {generate_keypair(), generate_keypair()};

  long allocations = 0;
  {
    Window w;
    for (const Message& m : samples) {
      const Result<std::size_t> n = enc.encode(key, 1, m, g_frame);
      if (!n.ok()) continue;
      ++encoded;
      const std::span<const std::uint8_t> f(g_frame.data(), *n);
      const Result<Received> r = decode_frame(key, f);
      if (r.ok()) ++decoded;
      if (g_session.push(f) != f.size()) continue;
      while (g_session.poll(received) == StreamEvent::kFrame) {
        ++polled;
        if (received.message == m) ++equal;
      }
    }
    const Hello hello = initiator.start_initiator(keys[0], 1, 2, keys[1].public_key, ephemerals[0]);
    responder.start_responder(keys[1], 2, ephemerals[1]);
    const Result<HelloAck> ack = responder.on_hello(1, hello, keys[0].public_key);
    if (ack.ok()) {
      const Result<HelloProof> proof = initiator.on_ack(2, *ack);
      handshake_done = proof.ok() && responder.on_proof(1, *proof) == Status::kOk;
    }
    allocations = w.count();
  }
  CHECK(allocations == 0);
  // The window did real work: every sample went all the way through. The session is
  // established, so it refuses the four handshake samples (Hello x2, HelloAck, HelloProof).
  CHECK(encoded == samples.size());
  CHECK(decoded == samples.size());
  CHECK(polled == samples.size() - 4);
  CHECK(g_session.drops().unexpected == 4);
  CHECK(equal == polled);
  CHECK(handshake_done);
}
