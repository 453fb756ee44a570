#include "XTestInput.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>

#include <stdexcept>
#include <thread>

namespace camctl_test {

namespace {

Display* display(void* handle) {
  return static_cast<Display*>(handle);
}

}  // namespace

XTestInput::XTestInput(const std::string& name) : _display(XOpenDisplay(name.c_str())) {
  if (!_display) throw std::runtime_error("cannot open X display " + name);
  int event, error, major, minor;
  if (!XTestQueryExtension(display(_display), &event, &error, &major, &minor)) {
    XCloseDisplay(display(_display));
    throw std::runtime_error("X display " + name + " has no XTEST extension");
  }
}

XTestInput::~XTestInput() {
  XCloseDisplay(display(_display));
}

void XTestInput::move(int x, int y) {
  XTestFakeMotionEvent(display(_display), -1, x, y, CurrentTime);
  sync();
}

void XTestInput::button(unsigned button, bool press) {
  XTestFakeButtonEvent(display(_display), button, press, CurrentTime);
  sync();
}

void XTestInput::drag(int x0, int y0, int x1, int y1, int steps, std::chrono::milliseconds pause) {
  move(x0, y0);
  button(1, true);
  for (int i = 1; i <= steps; ++i) {
    std::this_thread::sleep_for(pause);
    move(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps);
  }
  std::this_thread::sleep_for(pause);
  button(1, false);
}

cv::Size XTestInput::screenSize() const {
  return {DisplayWidth(display(_display), 0), DisplayHeight(display(_display), 0)};
}

cv::Mat XTestInput::screenshot(int x, int y, int width, int height) const {
  Display* d = display(_display);
  XImage* image = XGetImage(d, DefaultRootWindow(d), x, y, width, height, AllPlanes, ZPixmap);
  if (!image) throw std::runtime_error("XGetImage failed");
  cv::Mat bgr(height, width, CV_8UC3);
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const unsigned long pixel = XGetPixel(image, col, row);  // 24-bit TrueColor: 0xRRGGBB
      bgr.at<cv::Vec3b>(row, col) =
          cv::Vec3b(pixel & 0xff, (pixel >> 8) & 0xff, (pixel >> 16) & 0xff);
    }
  XDestroyImage(image);
  return bgr;
}

void XTestInput::fakeKey(const std::string& key, bool press) {
  const KeySym symbol = XStringToKeysym(key.c_str());
  const KeyCode code = symbol == NoSymbol ? 0 : XKeysymToKeycode(display(_display), symbol);
  if (code == 0) throw std::runtime_error("no key code for key '" + key + "'");
  XTestFakeKeyEvent(display(_display), code, press, CurrentTime);
  sync();
}

void XTestInput::sync() const {
  XSync(display(_display), False);
}

}  // namespace camctl_test
