#pragma once
// A deterministic camera fly-through of a level for the stereo benchmark (thesis ch. 4
// §6, Fig. 1, 14, 16): from the most open point at eye height at the lowest floor, the camera flies
// at one wall after another until it is `closeDistance` from it, turns away and flies back, so the
// nearest scene depth drops from metres to centimetres and walls and objects sweep in and out of
// view. It ends with a cut (a camera switch: from the open point half-way to the first wall, then
// held still), the step change of Fig. 11 / Fig. 16 whose recovery shows how linear the
// controller's temporal transform is.
#include <string>
#include <vector>

#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec3d>

namespace camctl_bench {

class FlyThrough {
 public:
  struct Settings {
    double eyeHeight = 1.6;         // above the floor, scene units (metres)
    double closeDistance = 0.4;     // how close the camera comes to each wall
    double speed = 4.0;             // flight speed, units per second
    double turnSeconds = 1.5;       // the 180° turn at each wall
    int walls = 3;                  // walls visited
    double maxWallDistance = 20.0;  // walls farther from the open point are not visited
    double holdSeconds = 3.0;       // still frames after the cut
    double cutFraction = 0.5;       // how far toward the first wall the cut jumps
    double fps = 30.0;
  };

  // Throws camctl::Error if no open point with a floor below and walls around is found.
  FlyThrough(const osg::Node& scene, const Settings& settings);

  int frameCount() const { return static_cast<int>(_poses.size()); }
  double frameTime() const { return 1.0 / _settings.fps; }
  osg::Matrixd viewMatrix(int frame) const;
  // What the camera does in `frame`: "approach", "turn", "return", "hold", "cut-hold".
  const std::string& phase(int frame) const { return _poses[frame].phase; }
  // First frame after the cut.
  int cutFrame() const { return _cutFrame; }
  const osg::Vec3d& start() const { return _start; }

 private:
  struct Pose {
    osg::Vec3d eye;
    double yaw;  // radians, 0 = +x, counter-clockwise seen from +z
    std::string phase;
  };
  void fly(const osg::Vec3d& from, const osg::Vec3d& to, double yaw, const std::string& phase);
  void turn(const osg::Vec3d& at, double fromYaw, double toYaw);
  void hold(const osg::Vec3d& at, double yaw, double seconds, const std::string& phase);

  Settings _settings;
  osg::Vec3d _start;
  std::vector<Pose> _poses;
  int _cutFrame = 0;
};

}  // namespace camctl_bench
