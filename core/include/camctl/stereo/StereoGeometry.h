#pragma once
// The geometric pipeline of stereoscopy (thesis ch. 4 §2, Fig. 2) for one display and
// camera: the viewer-centric model maps a scene depth c through image disparity d and
// screen parallax p to the perceived depth z (eq. 1–11); the scene-centric model maps
// z back to c (eq. 12–15). Depth-only conversions (z <-> p <-> d) do not depend on the
// stereo parameters; everything involving c does.
#include "camctl/stereo/DepthRange.h"
#include "camctl/stereo/Display.h"
#include "camctl/stereo/StereoParameters.h"
#include "camctl/stereo/VirtualCamera.h"

namespace camctl {

class StereoGeometry {
 public:
  // Throws camctl::Error if the display or the camera is invalid.
  StereoGeometry(const Display& display, const VirtualCamera& camera);

  const Display& display() const { return _display; }
  const VirtualCamera& camera() const { return _camera; }
  double imageWidth() const { return _imageWidth; }  // w_i, ch. 4 eq. 3
  // d_e w_i / w_s: the disparity whose parallax equals the eye separation, i.e. the
  // disparity of a point perceived at infinity; larger disparities make the eyes diverge.
  double divergenceDisparity() const { return _divergenceDisparity; }

  // --- depth-only conversions --------------------------------------------------------
  double parallaxForDisparity(double disparity) const;  // eq. 4
  double disparityForParallax(double parallax) const;   // eq. 4 solved for d
  // eq. 5; +infinity at or beyond the divergence disparity.
  double depthForDisparity(double disparity) const;
  // eq. 5 solved for d (eq. 14 then eq. 4): the disparity perceived at depth z.
  double disparityForDepth(double perceivedDepth) const;
  StereoParameters parameters(double interaxial, double convergence) const {
    return StereoParameters::forCamera(_camera, interaxial, convergence);
  }

  // --- viewer-centric model (ch. 4 §2.1) ---------------------------------------------
  // eq. 10: d = f b (1/c_cvg - 1/c).
  double disparity(const StereoParameters& stereo, double sceneDepth) const;
  double parallax(const StereoParameters& stereo, double sceneDepth) const;  // eq. 4 ∘ 10
  // eq. 11; +infinity when the point's parallax reaches d_e (beyond S∞ for z = ∞).
  double perceivedDepth(const StereoParameters& stereo, double sceneDepth) const;
  DepthRange perceivedRange(const StereoParameters& stereo, const DepthRange& scene) const;
  // eq. 11 at c -> infinity: the farthest depth any scene point can appear at.
  double perceivedDepthAtInfinity(const StereoParameters& stereo) const;
  // True when far scene content gets a parallax beyond d_e (2h ≥ divergence
  // disparity): the configuration lies beyond S∞ of eq. 18 for z = ∞ and is invalid.
  bool diverges(const StereoParameters& stereo) const;

  // --- scene-centric model (ch. 4 §2.2) ----------------------------------------------
  // eq. 15: the scene depth perceived at z. +infinity when no scene point appears at z
  // because (b, c_cvg) lies beyond S∞ for z (eq. 18: 2h ≤ d(z), z maps behind the
  // camera); NaN for z ≤ -d_v.
  double sceneDepth(const StereoParameters& stereo, double perceivedDepth) const;
  DepthRange sceneRange(const StereoParameters& stereo, const DepthRange& perceived) const;
  // eq. 17: c_Δ = c - c_cvg = f b (1/(2h - d) - 1/(2h)), unclamped: negative beyond
  // S∞ (Fig. 6 plots this landscape).
  double convergenceOffset(const StereoParameters& stereo, double perceivedDepth) const;
  // eq. 18: the interaxial b on S∞ for convergence c_cvg and perceived depth z. With a
  // smaller b, z is unreachable (everything appears in front of it).
  double infinityLineInteraxial(double convergence, double perceivedDepth) const;
  // True when some scene point appears at z (the configuration is before S∞ for z).
  bool reaches(const StereoParameters& stereo, double perceivedDepth) const;

 private:
  Display _display;
  VirtualCamera _camera;
  double _imageWidth;
  double _divergenceDisparity;
};

}  // namespace camctl
