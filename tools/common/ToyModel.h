#pragma once
// A small, colorful virtual object for the AR demo, tests and benchmarks (the "green frog"
// of thesis ch. 5 Fig. 26: colors inside and outside the card's reference gamut): a round
// plinth with a red box, a green ball, a blue cone and a yellow cylinder on it, about
// 6 cm across, standing on z = 0 (the card plane; +z toward the viewer), in metres.
#include <osg/Node>
#include <osg/ref_ptr>

namespace camctl::common {

osg::ref_ptr<osg::Node> makeToyModel();

}  // namespace camctl::common
