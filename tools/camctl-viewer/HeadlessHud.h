#pragma once
// The on-screen displays of osgViewer's handlers (help, stats) in a headless run. They
// draw through cameras of their own attached to the window's graphics context, after the
// view's camera, into the window's framebuffer; a HeadlessContext has none (its camera
// renders into an FBO that is read back). This handler, installed after the others,
// moves each such camera into the scene (the `hud` group, drawn last, nested in the
// view camera's render stage), so the frame that is read back shows it as a window would.
#include <osg/Group>
#include <osg/observer_ptr>
#include <osgGA/GUIEventHandler>

namespace camctl::viewer {

class HeadlessHud : public osgGA::GUIEventHandler {
 public:
  static constexpr int kRenderBin = 1000;  // after every bin of the scene

  explicit HeadlessHud(osg::Group* hud) : _hud(hud) {}
  bool handle(const osgGA::GUIEventAdapter& ea, osgGA::GUIActionAdapter& aa) override;
  using osgGA::GUIEventHandler::handle;

 private:
  void adopt(osg::Camera& camera);
  osg::observer_ptr<osg::Group> _hud;
};

}  // namespace camctl::viewer
