#pragma once
// The filmed scene of the sample video, rendered with OSG through osgCamCtl::HeadlessContext:
// the marker card as a textured quad in the card frame's z = 0 plane (unlit, trilinear and
// anisotropic filtering, so distance and obliqueness soften it as a lens would) lying on a
// large table top with a procedural (seeded) texture. The camera's view and projection
// come from an OpenCV pose and intrinsics. The result is the scene's linear radiance,
// supersampled `supersample`² times (llvmpipe has no MSAA, DESIGN.md) and box-filtered.
#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>
#include <osg/Group>
#include <osg/ref_ptr>

#include "ClipScript.h"
#include "common/MarkerCard.h"

namespace osgCamCtl {
class HeadlessContext;
}

namespace camctl::samplevideo {

class CardScene {
 public:
  // Throws camctl::Error for an unreadable card image or no EGL context.
  CardScene(const common::MarkerCard& card, const common::CameraIntrinsics& intrinsics,
            double illumination, int supersample, std::uint32_t seed);
  ~CardScene();
  CardScene(const CardScene&) = delete;
  CardScene& operator=(const CardScene&) = delete;

  // Linear RGB, width × height × 3 floats, top row first: the mean over `poses` (the
  // shutter interval) of the rendered scene, plus the specular highlight on the card.
  std::vector<float> render(const std::vector<CameraPose>& poses, const Highlight& highlight);

 private:
  void renderOne(const CameraPose& pose, const Highlight& highlight, std::vector<float>& sum);

  common::MarkerCard _card;
  common::CameraIntrinsics _intrinsics;
  double _illumination;
  int _supersample;
  std::unique_ptr<osgCamCtl::HeadlessContext> _context;
  osg::ref_ptr<osg::Group> _root;
  float _linear[256];
};

}  // namespace camctl::samplevideo
