#pragma once
// The pixel size of a rendered frame (camctl-view's --size, shared by the rendering tools).
namespace camctl::view {

struct ImageSize {
  int width = 1280;
  int height = 720;
};

}  // namespace camctl::view
