#include "ViewerCameras.h"

#include <osgGA/DriveManipulator>
#include <osgGA/FlightManipulator>
#include <osgGA/TerrainManipulator>
#include <osgGA/TrackballManipulator>

#include "osgCamCtl/FollowManipulator.h"
#include "osgCamCtl/SpectatorManipulator.h"
#include "osgCamCtl/TransitionManipulator.h"

namespace camctl::viewer {

osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> ViewerCameras::make(
    osgCamCtl::RoadmapNode* roadmap) {
  osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> cameras = new osgGA::KeySwitchMatrixManipulator;
  cameras->addMatrixManipulator('1', "Trackball", new osgGA::TrackballManipulator);
  cameras->addMatrixManipulator('2', "Flight", new osgGA::FlightManipulator);
  cameras->addMatrixManipulator('3', "Drive", new osgGA::DriveManipulator);
  cameras->addMatrixManipulator('4', "Terrain", new osgGA::TerrainManipulator);
  if (!roadmap) return cameras;
  cameras->addMatrixManipulator('5', "Transition", new osgCamCtl::TransitionManipulator(roadmap));
  cameras->addMatrixManipulator('6', "Follow", new osgCamCtl::FollowManipulator(roadmap));
  cameras->addMatrixManipulator('7', "Spectator", new osgCamCtl::SpectatorManipulator(roadmap));
  cameras->selectMatrixManipulator(Transition);
  return cameras;
}

}  // namespace camctl::viewer
