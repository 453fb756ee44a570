#pragma once
// A monotone priority queue (Ahuja, Mehlhorn, Orlin & Tarjan's radix heap) for Dijkstra and
// A* with a consistent heuristic, whose popped keys never decrease. Keys are non-negative
// doubles, compared through their bit patterns (monotone for non-negative IEEE values):
// bucket b holds the entries whose key first differs from the last popped key in bit b − 1,
// so a push is O(1) and each entry moves at most 64 times. A key below the last popped one
// (rounding in f = g + h) is queued as the last popped key.
#include <array>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace camctl {

template <typename Value>
class RadixHeap {
 public:
  bool empty() const { return _size == 0; }
  std::size_t size() const { return _size; }

  void push(double key, Value value) {
    const std::uint64_t bits = std::max(std::bit_cast<std::uint64_t>(key < 0.0 ? 0.0 : key), _last);
    _buckets[bucketOf(bits)].push_back({bits, std::move(value)});
    ++_size;
  }

  // The entry with the smallest key (ties in any order); the heap must not be empty.
  std::pair<double, Value> pop() {
    if (_buckets[0].empty()) refill();
    auto [bits, value] = std::move(_buckets[0].back());
    _buckets[0].pop_back();
    --_size;
    return {std::bit_cast<double>(bits), std::move(value)};
  }

  void clear() {
    for (auto& bucket : _buckets) bucket.clear();
    _size = 0;
    _last = 0;
  }

 private:
  using Entry = std::pair<std::uint64_t, Value>;

  std::size_t bucketOf(std::uint64_t bits) const {
    return bits == _last ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(bits ^ _last));
  }

  // The first non-empty bucket's minimum becomes the last key; its entries all move to
  // lower buckets (they share the bits above b − 1 with it).
  void refill() {
    std::size_t b = 1;
    while (_buckets[b].empty()) ++b;
    std::uint64_t least = _buckets[b].front().first;
    for (const Entry& e : _buckets[b]) least = std::min(least, e.first);
    _last = least;
    for (Entry& e : _buckets[b]) _buckets[bucketOf(e.first)].push_back(std::move(e));
    _buckets[b].clear();
  }

  std::array<std::vector<Entry>, 65> _buckets;
  std::uint64_t _last = 0;
  std::size_t _size = 0;
};

}  // namespace camctl
