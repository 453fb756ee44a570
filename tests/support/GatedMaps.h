#pragma once
// An occlusion-map source behind a gate the test opens and closes (thesis ch. 3 §3.1): a
// closed gate holds the planning thread inside its search, as a slow GPU would, for as
// long as the test needs, so the tests of late paths, holds and shutdown never race the
// thread with real-time sleeps. It forwards to another source and counts the calls.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "camctl/planning/OcclusionMapSource.h"

namespace camctl_test {

class GatedMaps : public camctl::OcclusionMapSource {
 public:
  explicit GatedMaps(camctl::OcclusionMapSource& inner) : _inner(inner) {}
  camctl::OcclusionMap render(const camctl::OcclusionMapView& view) override {
    wait();
    return _inner.render(view);
  }
  std::optional<camctl::OcclusionMap::Pixel> pixel(const camctl::OcclusionMapView& view, int x,
                                                   int y) override {
    wait();
    return _inner.pixel(view, x, y);
  }
  void setOpen(bool open) {
    {
      std::lock_guard lock(_mutex);
      _open = open;
    }
    _changed.notify_all();
  }
  // Whether the planning thread is waiting at the closed gate (within `timeout`).
  bool waiting(std::chrono::milliseconds timeout) {
    std::unique_lock lock(_mutex);
    return _changed.wait_for(lock, timeout, [&] { return _waiting > 0; });
  }
  // Maps and pixels asked for so far.
  int calls() {
    std::lock_guard lock(_mutex);
    return _calls;
  }

 private:
  void wait() {
    std::unique_lock lock(_mutex);
    ++_calls;
    ++_waiting;
    _changed.notify_all();
    _changed.wait(lock, [&] { return _open; });
    --_waiting;
  }
  camctl::OcclusionMapSource& _inner;
  std::mutex _mutex;
  std::condition_variable _changed;
  bool _open = true;
  int _waiting = 0, _calls = 0;
};

}  // namespace camctl_test
