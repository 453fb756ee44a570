#include "scenarios/RouteAvatar.h"

#include <osg/Geode>
#include <osg/ShapeDrawable>

#include <algorithm>
#include <utility>

#include "camctl/Error.h"

namespace camctl::scenarios {

RouteAvatar::RouteAvatar(std::vector<Eigen::Vector3f> route, double speed)
    : _route(std::move(route)), _speed(speed), _transform(new osg::MatrixTransform) {
  if (_route.size() < 2 || !(speed > 0.0)) throw Error("avatar: need two route points, speed > 0");
  osg::ref_ptr<osg::Geode> body = new osg::Geode;
  body->addDrawable(new osg::ShapeDrawable(new osg::Box({0, 0, 0}, 0.3f)));
  _transform->addChild(body.get());
  moveTo(0.0);
}

double RouteAvatar::duration() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < _route.size(); ++i) sum += (_route[i] - _route[i - 1]).norm();
  return sum / _speed;
}

Eigen::Vector3f RouteAvatar::at(double time) const {
  double s = std::max(0.0, time) * _speed;
  for (std::size_t i = 1; i < _route.size(); ++i) {
    const double piece = (_route[i] - _route[i - 1]).norm();
    if (s <= piece)
      return _route[i - 1] + (_route[i] - _route[i - 1]) * static_cast<float>(s / piece);
    s -= piece;
  }
  return _route.back();
}

void RouteAvatar::moveTo(double time) {
  const Eigen::Vector3f p = at(time);
  _transform->setMatrix(osg::Matrixd::translate(p.x(), p.y(), p.z()));
}

}  // namespace camctl::scenarios
