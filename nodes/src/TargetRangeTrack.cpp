#include "osgCamCtl/TargetRangeTrack.h"

#include <cmath>
#include <iterator>
#include <sstream>

#include "camctl/Error.h"

namespace osgCamCtl {

void TargetRangeTrack::addKey(double time, const camctl::DepthRange& range) {
  if (!std::isfinite(time) || !range.ordered()) {
    std::ostringstream message;
    message << "TargetRangeTrack: key at time " << time << " with range [" << range.near << ", "
            << range.far << "]: time must be finite and the range near < far (finite)";
    throw camctl::Error(message.str());
  }
  _keys[time] = range;
}

void TargetRangeTrack::setKeys(const KeyMap& keys) {
  KeyMap previous;
  previous.swap(_keys);
  try {
    for (const auto& [time, range] : keys) addKey(time, range);
  } catch (...) {
    _keys.swap(previous);
    throw;
  }
}

camctl::DepthRange TargetRangeTrack::evaluate(double time) const {
  if (_keys.empty()) throw camctl::Error("TargetRangeTrack: no keys to evaluate");
  auto after = _keys.lower_bound(time);
  if (after == _keys.begin()) return after->second;
  if (after == _keys.end()) return std::prev(after)->second;
  auto before = std::prev(after);
  const double t = (time - before->first) / (after->first - before->first);
  const camctl::DepthRange& a = before->second;
  const camctl::DepthRange& b = after->second;
  return {a.near + t * (b.near - a.near), a.far + t * (b.far - a.far)};
}

}  // namespace osgCamCtl
