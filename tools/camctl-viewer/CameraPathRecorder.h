#pragma once
// --camera-path FILE: the eye of every frame as an osg::AnimationPath text file (lines
// "time x y z qx qy qz qw", simulation time), the format camctl-view --path plays back and
// osgviewer's 'z' records, so a scripted run's camera motion can be checked or rendered
// again. Written atomically at the end (camctl/AtomicOutput).
#include <memory>
#include <string>

#include <osg/AnimationPath>
#include <osg/Camera>
#include <osg/ref_ptr>

#include "camctl/AtomicOutput.h"

namespace camctl::viewer {

class CameraPathRecorder {
 public:
  // Throws camctl::Error naming the file when it cannot be written.
  explicit CameraPathRecorder(const std::string& file);
  void record(double time, const osg::Camera& camera);
  void commit();

 private:
  camctl::AtomicOutput _output;
  osg::ref_ptr<osg::AnimationPath> _path;
};

}  // namespace camctl::viewer
