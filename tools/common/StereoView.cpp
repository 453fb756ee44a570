#include "common/StereoView.h"

#include <osgUtil/SceneView>

#include <chrono>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "camctl/Error.h"
#include "camctl/stereo/SolveStereo.h"

namespace camctl::view {

namespace {

osgCamCtl::StereoRig::Output rigOutput(StereoOptions::Layout layout) {
  switch (layout) {
    case StereoOptions::Layout::Anaglyph:
      return osgCamCtl::StereoRig::Anaglyph;
    case StereoOptions::Layout::SideBySide:
      return osgCamCtl::StereoRig::SideBySide;
    case StereoOptions::Layout::TopBottom:
      return osgCamCtl::StereoRig::TopBottom;
    case StereoOptions::Layout::Separate:
      break;
  }
  return osgCamCtl::StereoRig::Separate;
}

// Linear sample of channel c of an RGBA8 image at continuous pixel coordinates (x, y).
double sample(const osg::Image& image, double x, double y, int c) {
  x = std::clamp(x, 0.0, image.s() - 1.0);
  y = std::clamp(y, 0.0, image.t() - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, image.s() - 1), y1 = std::min(y0 + 1, image.t() - 1);
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int px, int py) { return double(image.data(px, py)[c]); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
         fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

// The rig's composite (shaders/stereo_composite.frag) on the CPU for OSG's two eye images:
// anaglyph (left red, right green and blue), or each eye squeezed into its half.
void compose(const osg::Image& left, const osg::Image& right, StereoOptions::Layout layout,
             osg::Image& out) {
  const int width = left.s(), height = left.t();
  const int halfWidth = std::max(1, width / 2), halfHeight = std::max(1, height / 2);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      unsigned char* pixel = out.data(x, y);
      for (int c = 0; c < 3; ++c) {
        double value = 0.0;
        switch (layout) {
          case StereoOptions::Layout::Anaglyph:
            value = (c == 0 ? left : right).data(x, y)[c];
            break;
          case StereoOptions::Layout::SideBySide: {  // left eye in the left half
            const bool isLeft = x < halfWidth;
            const int local = isLeft ? x : x - halfWidth,
                      size = isLeft ? halfWidth : width - halfWidth;
            value = sample(isLeft ? left : right, (local + 0.5) * width / size - 0.5, y, c);
            break;
          }
          case StereoOptions::Layout::TopBottom: {  // left eye on top; rows run bottom-up
            const bool isLeft = y >= halfHeight;
            const int local = isLeft ? y - halfHeight : y,
                      size = isLeft ? height - halfHeight : halfHeight;
            value = sample(isLeft ? left : right, x, (local + 0.5) * height / size - 0.5, c);
            break;
          }
          case StereoOptions::Layout::Separate:
            value = left.data(x, y)[c];
            break;
        }
        pixel[c] = static_cast<unsigned char>(std::lround(std::clamp(value, 0.0, 255.0)));
      }
      pixel[3] = 255;
    }
  }
}

std::string describe(const camctl::DepthRange& range) {
  std::ostringstream out;
  out << '[' << range.near << ", " << range.far << ']';
  return out.str();
}

}  // namespace

StereoView::StereoView(FrameRenderer& renderer, osg::Node* scene, const StereoOptions& options,
                       const osg::Matrixd& firstView)
    : _renderer(renderer), _options(options) {
  // The rig measures and calibrates in both modes; with --fixed-stereo it is removed after.
  _rig = new osgCamCtl::StereoRig(options.display, options.targetRange);
  _rig->setComputation(osgCamCtl::StereoRig::CpuReadback);  // works with any scene state
  _rig->setOutput(rigOutput(options.layout));
  _rig->setVelocity(options.velocity);
  _rig->setReadBackEyes(options.layout == StereoOptions::Layout::Separate && !options.fixed);
  _rig->addChild(scene);
  _renderer.context().setSceneData(_rig.get());

  // Calibration: the first frame's depth range (read back from the rig's DepthRangePass
  // after one render) mapped onto the target range.
  _renderer.render(firstView, 0);
  _firstRange = _rig->getDepthRangePass()->sceneRange();
  _geometry = _rig->getGeometry();
  std::optional<camctl::StereoSolution> solution;
  if (_firstRange && _geometry)
    solution = camctl::trySolveStereo(*_geometry, *_firstRange, options.targetRange);
  if (solution && solution->valid()) _calibration = solution->parameters;

  if (!options.fixed) {
    // The controller starts from the calibration (no jump at frame 0) and then follows
    // the scene; without one it snaps once something is in view.
    if (_calibration)
      _rig->setInitialParameters(_calibration->interaxial, _calibration->convergence);
    else
      _rig->resetController();
    return;
  }
  if (!_firstRange || !_geometry)
    throw camctl::Error(
        "option '--fixed-stereo': the first frame shows nothing to calibrate the stereo from");
  if (!_calibration)
    throw camctl::Error(std::string("option '--fixed-stereo': the first frame's scene depth range ")
                            .append(describe(*_firstRange))
                            .append(" cannot be shown in the target range ")
                            .append(describe(options.targetRange))
                            .append(" (")
                            .append(camctl::describe(solution->validity))
                            .append(")"));
  _rig = nullptr;
  _renderer.context().setSceneData(scene);
  setUpFixedStereo(*_calibration);
}

void StereoView::setUpFixedStereo(const camctl::StereoParameters& stereo) {
  // osgUtil::SceneView's off-axis eyes: each eye moves by es = iod/2 * fusion / screen
  // distance and its frustum is sheared by iod / (2 * screen distance), so with screen
  // distance = fusion distance = c_cvg and eye separation = b the eyes are b apart and
  // converge at c_cvg: the image shift h = f b / (2 c_cvg) of ch. 4 eq. 9, never toe-in.
  _displaySettings = new osg::DisplaySettings(*osg::DisplaySettings::instance());
  _displaySettings->setStereo(true);
  _displaySettings->setDisplayType(osg::DisplaySettings::MONITOR);
  _displaySettings->setEyeSeparation(static_cast<float>(stereo.interaxial));
  _displaySettings->setScreenDistance(static_cast<float>(stereo.convergence));
  _displaySettings->setUseSceneViewForStereoHint(true);
  // One eye per render (LEFT_EYE, RIGHT_EYE): SceneView's other modes draw through cloned
  // render stages that do not bind the camera's FBO (GL "invalid framebuffer operation",
  // nothing drawn) on this headless path, so the layouts are composed as the rig does.
  _displaySettings->setStereoMode(osg::DisplaySettings::LEFT_EYE);
  _renderer.context().camera()->setDisplaySettings(_displaySettings.get());
  _renderer.context().viewer().setFusionDistance(osgUtil::SceneView::USE_FUSION_DISTANCE_VALUE,
                                                 stereo.convergence);
}

double StereoView::render(const osg::Matrixd& view, int frame) {
  if (!_displaySettings) return _renderer.render(view, frame);
  // OSG renders one eye per pass in its LEFT_EYE / RIGHT_EYE modes: two passes per frame.
  _displaySettings->setStereoMode(osg::DisplaySettings::LEFT_EYE);
  double milliseconds = _renderer.render(view, frame);
  _left = new osg::Image(_renderer.color(), osg::CopyOp::DEEP_COPY_ALL);
  _displaySettings->setStereoMode(osg::DisplaySettings::RIGHT_EYE);
  milliseconds += _renderer.render(view, frame);
  const auto start = std::chrono::steady_clock::now();
  if (_options.layout == StereoOptions::Layout::Separate) {
    _right = new osg::Image(_renderer.color(), osg::CopyOp::DEEP_COPY_ALL);
  } else {
    if (!_composite) _composite = new osg::Image(*_left, osg::CopyOp::DEEP_COPY_ALL);
    compose(*_left, _renderer.color(), _options.layout, *_composite);
  }
  return milliseconds +
         std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
             .count();
}

const osg::Image& StereoView::image() const {
  if (_rig)
    return _options.layout == StereoOptions::Layout::Separate
               ? *_rig->getEyeImage(osgCamCtl::StereoRig::Left)
               : _renderer.color();
  if (_options.layout == StereoOptions::Layout::Separate) return *_left;
  return *_composite;
}

const osg::Image& StereoView::rightImage() const {
  if (_rig) return *_rig->getEyeImage(osgCamCtl::StereoRig::Right);
  return *_right;
}

camctl::StereoParameters StereoView::parameters() const {
  if (_rig) return _rig->getParameters();
  return _calibration.value_or(camctl::StereoParameters{});
}

}  // namespace camctl::view
