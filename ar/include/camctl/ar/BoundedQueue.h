#pragma once
// A small blocking FIFO of bounded capacity between the stages of camctl-ar's frame pipeline
// (decode → locate → compose → encode run in four threads, so that decoding frame k + 2,
// locating the marker in frame k + 1 and encoding frame k − 1 overlap composing frame k). close()
// wakes every waiter: push() then drops its item and returns false, pop() drains what is left and
// then returns nullopt.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

namespace camctl::ar {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : _capacity(capacity < 1 ? 1 : capacity) {}

  // Blocks while full; false when the queue was closed (the item is dropped).
  bool push(T item) {
    std::unique_lock lock(_mutex);
    _notFull.wait(lock, [&] { return _closed || _items.size() < _capacity; });
    if (_closed) return false;
    _items.push_back(std::move(item));
    _notEmpty.notify_one();
    return true;
  }

  // Blocks while empty and open; nullopt once closed and drained.
  std::optional<T> pop() {
    std::unique_lock lock(_mutex);
    _notEmpty.wait(lock, [&] { return _closed || !_items.empty(); });
    if (_items.empty()) return std::nullopt;
    T item = std::move(_items.front());
    _items.pop_front();
    _notFull.notify_one();
    return item;
  }

  void close() {
    std::lock_guard lock(_mutex);
    _closed = true;
    _notFull.notify_all();
    _notEmpty.notify_all();
  }

 private:
  std::size_t _capacity;
  std::mutex _mutex;
  std::condition_variable _notFull, _notEmpty;
  std::deque<T> _items;
  bool _closed = false;
};

}  // namespace camctl::ar
