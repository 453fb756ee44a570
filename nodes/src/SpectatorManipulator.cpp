#include "osgCamCtl/SpectatorManipulator.h"

#include <osgGA/GUIEventAdapter>

#include <string>

#include "camctl/Error.h"

namespace osgCamCtl {

SpectatorManipulator::SpectatorManipulator() = default;

SpectatorManipulator::SpectatorManipulator(std::shared_ptr<const camctl::Roadmap> roadmap,
                                           std::shared_ptr<const camctl::CollisionScene> scene,
                                           camctl::OcclusionMapSource* maps)
    : FollowManipulator(std::move(roadmap), std::move(scene), maps) {}

SpectatorManipulator::SpectatorManipulator(const SpectatorManipulator& other,
                                           const osg::CopyOp& copyop)
    : osg::Object(other, copyop),
      osg::Callback(other, copyop),
      FollowManipulator(other, copyop),
      _targets(other._targets),
      _current(other._current),
      _switchKey(other._switchKey) {}

SpectatorManipulator::~SpectatorManipulator() = default;

void SpectatorManipulator::addTarget(osg::Node* node) {
  if (!node) throw camctl::Error("SpectatorManipulator: target node is null");
  _targets.emplace_back(node);
  if (_current < 0) {
    _current = 0;
    setTrackedNode(node);
  }
}

osg::Node* SpectatorManipulator::getTarget(std::size_t index) const {
  if (index >= _targets.size()) return nullptr;
  osg::ref_ptr<osg::Node> node;
  return _targets[index].lock(node) ? node.get() : nullptr;
}

void SpectatorManipulator::switchTo(std::size_t index) {
  if (index >= _targets.size())
    throw camctl::Error(std::string("SpectatorManipulator: target ")
                            .append(std::to_string(index))
                            .append(" out of range (")
                            .append(std::to_string(_targets.size()))
                            .append(" targets)"));
  osg::ref_ptr<osg::Node> node;
  if (!_targets[index].lock(node))
    throw camctl::Error(std::string("SpectatorManipulator: target ")
                            .append(std::to_string(index))
                            .append(" no longer exists"));
  if (static_cast<int>(index) == _current) return;
  _current = static_cast<int>(index);
  // ch. 3 §4.3: a new focus; the follow camera plans the transition to its follow position.
  setTrackedNode(node.get());
}

void SpectatorManipulator::nextTarget() {
  if (_targets.empty()) throw camctl::Error("SpectatorManipulator: no targets to switch to");
  switchTo(static_cast<std::size_t>(_current + 1) % _targets.size());
}

bool SpectatorManipulator::handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) {
  if (ea.getEventType() == osgGA::GUIEventAdapter::KEYDOWN && ea.getKey() == _switchKey &&
      !_targets.empty()) {
    try {
      nextTarget();
    } catch (const camctl::Error& error) {
      OSG_WARN << error.what() << std::endl;
    }
    return true;
  }
  return FollowManipulator::handle(ea, aa);
}

}  // namespace osgCamCtl
