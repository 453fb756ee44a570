#pragma once
// What camctl's camera manipulators (TransitionManipulator, FollowManipulator) share about
// where they look: a unit look direction with a fixed up axis, turned toward a target at a
// bounded rate, and the view matrix of osg::Matrixd::lookAt that keeps the last side vector
// when the camera looks along the up axis. Internal to the node kit.
#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec3d>

namespace osgCamCtl::manipulator {

bool finite(const osg::Vec3d& v);

// The centre of the node's bounding sphere in world coordinates (its first parental path;
// the node's own transform is already part of its bound).
osg::Vec3d worldCenter(osg::Node& node);

// look = the unit `direction` (ignored if zero or not finite); side = look × up, kept when
// looking along up.
void setLook(osg::Vec3d& look, osg::Vec3d& side, const osg::Vec3d& direction, const osg::Vec3d& up);

// Rotates look from `eye` toward `target` by at most `maxAngle` radians.
void turnToward(osg::Vec3d& look, osg::Vec3d& side, const osg::Vec3d& eye, const osg::Vec3d& target,
                double maxAngle, const osg::Vec3d& up);

osg::Matrixd viewMatrix(const osg::Vec3d& eye, const osg::Vec3d& look, const osg::Vec3d& side,
                        const osg::Vec3d& up);

}  // namespace osgCamCtl::manipulator
