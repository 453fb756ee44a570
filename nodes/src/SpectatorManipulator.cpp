#include "osgCamCtl/SpectatorManipulator.h"

#include <osgGA/GUIEventAdapter>

#include <string>

#include "camctl/Error.h"

namespace osgCamCtl {

SpectatorManipulator::SpectatorManipulator() = default;

SpectatorManipulator::SpectatorManipulator(const SpectatorManipulator& other,
                                           const osg::CopyOp& copyop)
    : osg::Object(other, copyop),
      osg::Callback(other, copyop),
      FollowManipulator(other, copyop),
      _targets(other._targets),
      _switchKey(other._switchKey) {}

SpectatorManipulator::~SpectatorManipulator() = default;

void SpectatorManipulator::addTarget(osg::Node* node) {
  if (!node) throw camctl::Error("SpectatorManipulator: target node is null");
  _targets.emplace_back(node);
  if (getCurrentTarget() < 0) setTrackedNode(node);
}

int SpectatorManipulator::getCurrentTarget() const {
  const osg::Node* tracked = getTrackedNode();
  for (std::size_t i = 0; tracked && i < _targets.size(); ++i)
    if (_targets[i].get() == tracked) return static_cast<int>(i);
  return -1;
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
  if (static_cast<int>(index) == getCurrentTarget()) return;
  // ch. 3 §4.3: a new focus; the follow camera plans the transition to its follow position.
  setTrackedNode(node.get());
}

void SpectatorManipulator::nextTarget() {
  if (_targets.empty()) throw camctl::Error("SpectatorManipulator: no targets to switch to");
  switchTo(static_cast<std::size_t>(getCurrentTarget() + 1) % _targets.size());
}

bool SpectatorManipulator::handleEvent(const osgGA::GUIEventAdapter& ea,
                                       osgGA::GUIActionAdapter& aa) {
  if (ea.getEventType() == osgGA::GUIEventAdapter::KEYDOWN && ea.getKey() == _switchKey &&
      !_targets.empty()) {
    try {
      nextTarget();
    } catch (const camctl::Error& error) {
      reportError(error);
    }
    return true;
  }
  return FollowManipulator::handleEvent(ea, aa);
}

void SpectatorManipulator::addUsage(osg::ApplicationUsage& usage) const {
  if (!_targets.empty())
    usage.addKeyboardMouseBinding(
        std::string("SpectatorManipulator: ") + static_cast<char>(_switchKey),
        "Switch to the next player (a planned transition)");
  FollowManipulator::addUsage(usage);
}

}  // namespace osgCamCtl
