#pragma once
// Artist control (thesis ch. 4 §6.2): the perceived target range key-framed over time,
// e.g. a "wiggle" of the depth zone for an explosion. Keys are (time, [z1, z2]) pairs;
// between keys both boundaries are interpolated linearly, before the first and after
// the last key the end keys hold. A StereoRig with a track evaluates it at the frame's
// simulation time and hands the range to its controller (which still moves the
// perceived range at its velocity v).
#include <map>

#include <osg/Object>

#include "camctl/stereo/DepthRange.h"

namespace osgCamCtl {

class TargetRangeTrack : public osg::Object {
 public:
  using KeyMap = std::map<double, camctl::DepthRange>;

  TargetRangeTrack() = default;
  TargetRangeTrack(const TargetRangeTrack& other,
                   const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY)
      : osg::Object(other, copyop), _keys(other._keys) {}
  META_Object(osgCamCtl, TargetRangeTrack);

  // Throws camctl::Error for a non-finite time or a range that is not near < far
  // (finite). A key at an existing time replaces it.
  void addKey(double time, const camctl::DepthRange& range);
  void clear() { _keys.clear(); }
  bool empty() const { return _keys.empty(); }
  const KeyMap& getKeys() const { return _keys; }
  void setKeys(const KeyMap& keys);  // validates every key

  // The interpolated range at `time`; throws camctl::Error when the track is empty.
  camctl::DepthRange evaluate(double time) const;

 protected:
  ~TargetRangeTrack() override = default;

 private:
  KeyMap _keys;
};

}  // namespace osgCamCtl
