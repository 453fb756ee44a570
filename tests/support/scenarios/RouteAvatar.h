#pragma once
// The avatar of the follow-camera scenarios (thesis ch. 3 §4.2, Fig. 18–19): a small box
// under an osg::MatrixTransform moving along a polyline at constant speed, for a
// FollowManipulator to track.
#include <vector>

#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <Eigen/Core>

namespace camctl::scenarios {

class RouteAvatar {
 public:
  // Throws camctl::Error for fewer than two route points or a speed not > 0.
  RouteAvatar(std::vector<Eigen::Vector3f> route, double speed);
  osg::MatrixTransform* node() const { return _transform.get(); }
  // Seconds from the first route point to the last.
  double duration() const;
  // Where the avatar is at `time` (seconds; clamped to the route).
  Eigen::Vector3f at(double time) const;
  void moveTo(double time);

 private:
  std::vector<Eigen::Vector3f> _route;
  double _speed;
  osg::ref_ptr<osg::MatrixTransform> _transform;
};

}  // namespace camctl::scenarios
