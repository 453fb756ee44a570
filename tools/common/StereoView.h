#pragma once
// camctl-view --stereo (thesis ch. 4): renders a FrameRenderer's scene for two eyes.
//
// Controlled (default): the scene goes under an osgCamCtl::StereoRig whose DepthRangePass
// measures the scene depth range of every frame on the GPU (a depth pre-pass of the centre
// view) and whose CPU controller (camctl::StereoController, Algorithm 1; StereoRig::
// CpuReadback, run between the pre-pass and the eyes of the same frame) moves the
// perceived depth range into the target range at velocity v. Fixed (--fixed-stereo): OSG's own
// stereo (osg::DisplaySettings on the camera, rendered by osgUtil::SceneView in its LEFT_EYE and
// RIGHT_EYE modes, one render per eye, composed into the layout on the CPU like the rig's
// composite) with a constant eye separation and fusion distance. Both start from the same
// calibration: the (b, c_cvg) that map the scene depth range of the first frame exactly onto the
// target range (eq. 22, 29), so they differ only once the scene depth changes.
#include <optional>

#include <osg/DisplaySettings>
#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/ref_ptr>

#include "camctl/stereo/StereoGeometry.h"
#include "camctl/stereo/StereoParameters.h"
#include "common/FrameRenderer.h"
#include "common/StereoOptions.h"
#include "osgCamCtl/StereoRig.h"

namespace camctl::view {

class StereoView {
 public:
  // Renders `firstView` once to calibrate. Throws camctl::Error for --fixed-stereo when the
  // first frame shows nothing (no depth to calibrate from) or its depth range cannot be
  // mapped onto the target range; the controller instead starts when something appears.
  StereoView(FrameRenderer& renderer, osg::Node* scene, const StereoOptions& options,
             const osg::Matrixd& firstView);

  // Renders frame `frame`; returns its wall time in ms (both eyes, composition, read-back).
  double render(const osg::Matrixd& view, int frame);

  // The output frame (for separate: the left eye) and, for separate, the right eye:
  // 8-bit RGBA, bottom-up, of the renderer's size. Valid after render().
  const osg::Image& image() const;
  const osg::Image& rightImage() const;

  // The calibration of the first frame; nullopt when it showed nothing.
  const std::optional<camctl::StereoParameters>& calibration() const { return _calibration; }
  const std::optional<camctl::DepthRange>& calibrationSceneRange() const { return _firstRange; }
  // The stereo geometry (display + the camera's projection) of the calibration frame.
  const std::optional<camctl::StereoGeometry>& geometry() const { return _geometry; }
  // Controlled mode's rig; nullptr with --fixed-stereo.
  osgCamCtl::StereoRig* rig() const { return _rig.get(); }
  // The parameters of the last rendered frame (fixed: the calibration).
  camctl::StereoParameters parameters() const;

 private:
  void setUpFixedStereo(const camctl::StereoParameters& stereo);

  FrameRenderer& _renderer;
  StereoOptions _options;
  osg::ref_ptr<osgCamCtl::StereoRig> _rig;
  osg::ref_ptr<osg::DisplaySettings> _displaySettings;
  // Fixed stereo: OSG's eye images and their composition.
  osg::ref_ptr<osg::Image> _left, _right, _composite;
  std::optional<camctl::StereoParameters> _calibration;
  std::optional<camctl::DepthRange> _firstRange;
  std::optional<camctl::StereoGeometry> _geometry;
};

}  // namespace camctl::view
