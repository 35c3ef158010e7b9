// A fixed-capacity indexed binary min-heap of ids 0..n-1 with decrease-key, over caller-owned
// arrays (IndexedMinHeap) or an owning buffer (IndexedHeapBuffer<N>). Dijkstra's frontier.
//
// The key array is indexed by id, not by heap slot, so a search can use its distance array as
// the keys. Order is (key, id): equal keys pop in ascending id, so every search is deterministic.
// Memory: sizeof(Key) + 8 bytes per id (key, heap slot, position).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/status.h"

namespace couplet::planner {

template <class Key = double>
class IndexedMinHeap {
 public:
  using Id = std::uint32_t;
  static constexpr std::uint32_t kUnseen = 0xFFFFFFFFu;  // never pushed since reset()
  static constexpr std::uint32_t kPopped = 0xFFFFFFFEu;  // pushed, then popped

  // keys and positions are indexed by id; slots hold the heap. The spans must outlive the heap.
  IndexedMinHeap(std::span<Key> keys, std::span<Id> slots, std::span<std::uint32_t> positions)
      : keys_(keys), slots_(slots), pos_(positions) {}

  // Ids the spans can hold.
  [[nodiscard]] std::size_t capacity() const {
    std::size_t c = keys_.size();
    if (slots_.size() < c) c = slots_.size();
    if (pos_.size() < c) c = pos_.size();
    return c < kPopped ? c : kPopped;
  }

  // Empties the heap and marks ids 0..id_count-1 unseen; their keys are left as they are.
  // kCapacityExceeded when id_count > capacity(). O(id_count).
  [[nodiscard]] Status reset(std::size_t id_count) {
    if (id_count > capacity()) return Status::kCapacityExceeded;
    id_count_ = static_cast<std::uint32_t>(id_count);
    size_ = 0;
    for (std::uint32_t i = 0; i < id_count_; ++i) pos_[i] = kUnseen;
    return Status::kOk;
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] std::uint32_t id_count() const { return id_count_; }
  [[nodiscard]] bool contains(Id id) const { return pos_[id] < kPopped; }
  [[nodiscard]] bool popped(Id id) const { return pos_[id] == kPopped; }
  [[nodiscard]] bool seen(Id id) const { return pos_[id] != kUnseen; }
  [[nodiscard]] const Key& key(Id id) const { return keys_[id]; }

  // The least (key, id) in the heap. Requires !empty().
  [[nodiscard]] Id top() const { return slots_[0]; }

  // kOutOfRange for an id ≥ id_count(); kInvalidArgument when it is already queued or popped.
  [[nodiscard]] Status push(Id id, const Key& key) {
    if (id >= id_count_) return Status::kOutOfRange;
    if (pos_[id] != kUnseen) return Status::kInvalidArgument;
    insert(id, key);
    return Status::kOk;
  }

  // Lowers the key of a queued id. kInvalidArgument when it is not queued or the key would rise.
  [[nodiscard]] Status decrease(Id id, const Key& key) {
    if (id >= id_count_) return Status::kOutOfRange;
    if (!contains(id) || keys_[id] < key) return Status::kInvalidArgument;
    keys_[id] = key;
    sift_up(pos_[id]);
    return Status::kOk;
  }

  // Pushes an unseen id or lowers a queued one; true when the key was stored. A popped id, or a
  // key not below the queued one, is left alone. The id must be < id_count() (not checked:
  // this is the search's inner loop).
  bool push_or_decrease(Id id, const Key& key) {
    const std::uint32_t p = pos_[id];
    if (p == kUnseen) {
      insert(id, key);
      return true;
    }
    if (p == kPopped || !(key < keys_[id])) return false;
    keys_[id] = key;
    sift_up(p);
    return true;
  }

  // Removes and returns the least (key, id); the id becomes popped(). Requires !empty().
  Id pop() {
    const Id top_id = slots_[0];
    pos_[top_id] = kPopped;
    --size_;
    if (size_ > 0) {
      const Id last = slots_[size_];
      slots_[0] = last;
      pos_[last] = 0;
      sift_down(0);
    }
    return top_id;
  }

 private:
  [[nodiscard]] bool less(Id a, Id b) const {
    return keys_[a] < keys_[b] || (!(keys_[b] < keys_[a]) && a < b);
  }
  void insert(Id id, const Key& key) {
    keys_[id] = key;
    slots_[size_] = id;
    pos_[id] = size_;
    ++size_;
    sift_up(size_ - 1);
  }
  void sift_up(std::uint32_t i) {
    const Id id = slots_[i];
    while (i > 0) {
      const std::uint32_t parent = (i - 1) / 2;
      const Id p = slots_[parent];
      if (!less(id, p)) break;
      slots_[i] = p;
      pos_[p] = i;
      i = parent;
    }
    slots_[i] = id;
    pos_[id] = i;
  }
  void sift_down(std::uint32_t i) {
    const Id id = slots_[i];
    for (;;) {
      std::uint32_t child = 2 * i + 1;
      if (child >= size_) break;
      if (child + 1 < size_ && less(slots_[child + 1], slots_[child])) ++child;
      const Id c = slots_[child];
      if (!less(c, id)) break;
      slots_[i] = c;
      pos_[c] = i;
      i = child;
    }
    slots_[i] = id;
    pos_[id] = i;
  }

  std::span<Key> keys_;
  std::span<Id> slots_;
  std::span<std::uint32_t> pos_;
  std::uint32_t id_count_ = 0;
  std::uint32_t size_ = 0;
};

// Owns the arrays for ids 0..kN-1. heap() hands out a view; the buffer must outlive it.
template <std::size_t kN, class Key = double>
class IndexedHeapBuffer {
 public:
  static_assert(kN > 0 && kN < IndexedMinHeap<Key>::kPopped, "heap capacity out of range");
  [[nodiscard]] static constexpr std::size_t capacity() { return kN; }
  [[nodiscard]] IndexedMinHeap<Key> heap() { return {keys_, slots_, pos_}; }

 private:
  Key keys_[kN];
  std::uint32_t slots_[kN];
  std::uint32_t pos_[kN];
};

}  // namespace couplet::planner
