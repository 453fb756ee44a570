#pragma once
// Real input and screenshots on an X display for the windowed camctl-viewer tests: key,
// pointer and button events through the XTEST extension (as if from the keyboard and the
// mouse, to whatever window the pointer is over), and the screen read back with XGetImage.
// Xlib's macros (None, Status, Bool, ...) stay inside XTestInput.cpp.
#include <opencv2/core.hpp>

#include <chrono>
#include <string>

namespace camctl_test {

class XTestInput {
 public:
  // Throws std::runtime_error when the display cannot be opened or lacks XTEST.
  explicit XTestInput(const std::string& display);
  ~XTestInput();
  XTestInput(const XTestInput&) = delete;
  XTestInput& operator=(const XTestInput&) = delete;

  void move(int x, int y);
  // Button 1 left, 2 middle, 3 right.
  void button(unsigned button, bool press);
  // Keys by their X key symbol names: "Escape", "h", "1", "Shift_L", "F2".
  void keyDown(const std::string& key) { fakeKey(key, true); }
  void keyUp(const std::string& key) { fakeKey(key, false); }
  void key(const std::string& key) {
    keyDown(key);
    keyUp(key);
  }
  // Left button from (x0, y0) to (x1, y1) in `steps` motions, `pause` apart.
  void drag(int x0, int y0, int x1, int y1, int steps = 10,
            std::chrono::milliseconds pause = std::chrono::milliseconds(20));

  // The screen's size and its pixels in [x, x + width) × [y, y + height), 8-bit BGR.
  cv::Size screenSize() const;
  cv::Mat screenshot(int x, int y, int width, int height) const;

 private:
  void fakeKey(const std::string& key, bool press);
  void sync() const;

  void* _display;  // Display*
};

}  // namespace camctl_test
