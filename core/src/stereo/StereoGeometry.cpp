#include "camctl/stereo/StereoGeometry.h"

#include <limits>

namespace camctl {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

StereoGeometry::StereoGeometry(const Display& display, const VirtualCamera& camera)
    : _display(display), _camera(camera) {
  _display.validate();
  _camera.validate();
  _imageWidth = _camera.imageWidth();
  _divergenceDisparity = _display.eyeSeparation * _imageWidth / _display.screenWidth;
}

double StereoGeometry::parallaxForDisparity(double disparity) const {
  return disparity * _display.screenWidth / _imageWidth;
}

double StereoGeometry::disparityForParallax(double parallax) const {
  return parallax * _imageWidth / _display.screenWidth;
}

double StereoGeometry::depthForDisparity(double disparity) const {
  // ch. 4 eq. 5 with d_e w_i / w_s precomputed; its pole is the divergence disparity.
  if (disparity >= _divergenceDisparity) return kInfinity;
  return _display.viewerDistance * disparity / (_divergenceDisparity - disparity);
}

double StereoGeometry::disparityForDepth(double perceivedDepth) const {
  return disparityForParallax(_display.parallaxForDepth(perceivedDepth));
}

double StereoGeometry::disparity(const StereoParameters& stereo, double sceneDepth) const {
  const double fb = _camera.focalLength * stereo.interaxial;
  return fb * (1.0 / stereo.convergence - 1.0 / sceneDepth);  // ch. 4 eq. 10
}

double StereoGeometry::parallax(const StereoParameters& stereo, double sceneDepth) const {
  return parallaxForDisparity(disparity(stereo, sceneDepth));
}

double StereoGeometry::perceivedDepth(const StereoParameters& stereo, double sceneDepth) const {
  return depthForDisparity(disparity(stereo, sceneDepth));  // ch. 4 eq. 11
}

DepthRange StereoGeometry::perceivedRange(const StereoParameters& stereo,
                                          const DepthRange& scene) const {
  // eq. 11 increases with c, so the ends map to the ends.
  return {perceivedDepth(stereo, scene.near), perceivedDepth(stereo, scene.far)};
}

double StereoGeometry::perceivedDepthAtInfinity(const StereoParameters& stereo) const {
  return depthForDisparity(_camera.focalLength * stereo.interaxial / stereo.convergence);
}

bool StereoGeometry::diverges(const StereoParameters& stereo) const {
  return _camera.focalLength * stereo.interaxial / stereo.convergence >= _divergenceDisparity;
}

double StereoGeometry::sceneDepth(const StereoParameters& stereo, double perceivedDepth) const {
  const double fb = _camera.focalLength * stereo.interaxial;
  const double denominator = fb / stereo.convergence - disparityForDepth(perceivedDepth);
  if (denominator <= 0.0) return kInfinity;  // beyond S∞ (eq. 18): behind the camera
  return fb / denominator;                   // ch. 4 eq. 15
}

DepthRange StereoGeometry::sceneRange(const StereoParameters& stereo,
                                      const DepthRange& perceived) const {
  return {sceneDepth(stereo, perceived.near), sceneDepth(stereo, perceived.far)};
}

double StereoGeometry::convergenceOffset(const StereoParameters& stereo,
                                         double perceivedDepth) const {
  const double fb = _camera.focalLength * stereo.interaxial;
  const double twiceShift = fb / stereo.convergence;  // 2h, eq. 16
  return fb * (1.0 / (twiceShift - disparityForDepth(perceivedDepth)) - 1.0 / twiceShift);
}

double StereoGeometry::infinityLineInteraxial(double convergence, double perceivedDepth) const {
  return disparityForDepth(perceivedDepth) * convergence / _camera.focalLength;  // eq. 18
}

bool StereoGeometry::reaches(const StereoParameters& stereo, double perceivedDepth) const {
  return _camera.focalLength * stereo.interaxial / stereo.convergence >
         disparityForDepth(perceivedDepth);
}

}  // namespace camctl
