#pragma once
// The five sample scenes of thesis ch. 3 Fig. 21, rebuilt "in spirit" (one builder per
// file). Each returns a group of plain osg::Geometry, in metres, z up, and is a pure
// function of the constants in SceneLayout.h: same build, same bytes.
#include <osg/Group>
#include <osg/ref_ptr>

namespace camctl::scenes {

osg::ref_ptr<osg::Group> buildTown();
osg::ref_ptr<osg::Group> buildArena();
osg::ref_ptr<osg::Group> buildHouse();
osg::ref_ptr<osg::Group> buildWoodland();
osg::ref_ptr<osg::Group> buildValley();

}  // namespace camctl::scenes
