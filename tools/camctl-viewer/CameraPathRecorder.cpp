#include "CameraPathRecorder.h"

#include <fstream>

namespace camctl::viewer {

CameraPathRecorder::CameraPathRecorder(const std::string& file)
    : _output(file), _path(new osg::AnimationPath) {}

void CameraPathRecorder::record(double time, const osg::Camera& camera) {
  const osg::Matrixd eye = camera.getInverseViewMatrix();
  _path->insert(time, osg::AnimationPath::ControlPoint(eye.getTrans(), eye.getRotate()));
}

void CameraPathRecorder::commit() {
  {
    std::ofstream out(_output.temporary());
    out.precision(17);
    _path->write(out);
    if (!out.flush()) _output.fail("write failed");
  }
  _output.commit();
}

}  // namespace camctl::viewer
