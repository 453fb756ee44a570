// Woodland: an 80 m square of ground with a few hundred trees around a central clearing.
// Four tree models (two conifers, two broadleaf trees) are built once and instanced with
// MatrixTransforms, so the file holds each model's vertices once; positions, sizes and
// headings come from a fixed-seed camctl::DeterministicRandom, spaced by rejection sampling.
#include <algorithm>
#include <cmath>
#include <vector>

#include <osg/MatrixTransform>

#include "Mesh.h"
#include "Scenes.h"
#include "camctl/DeterministicRandom.h"
#include "common/SceneLayout.h"

namespace camctl::scenes {
namespace {

constexpr float kTreeSpacing = 2.4f;  // minimum distance between two trunks
constexpr float kTreeMargin = 3.0f;   // keep crowns off the edge of the ground
const osg::Vec4 kBark{0.4f, 0.28f, 0.18f, 1.0f};

osg::ref_ptr<osg::Group> model(const char* name, const Mesh& trunk, const Mesh& crown) {
  osg::ref_ptr<osg::Group> group = new osg::Group;
  group->setName(name);
  trunk.addTo(*group);
  crown.addTo(*group);
  return group;
}

// Conifer: trunk and stacked cones, (radius, base height, cone height) per tier.
osg::ref_ptr<osg::Group> conifer(const char* name, float trunkRadius, float trunkHeight,
                                 std::initializer_list<osg::Vec3> tiers, const osg::Vec4& green) {
  Mesh trunk("bark", kBark), crown("needles", green);
  addCylinder(trunk, {0, 0, 0}, trunkRadius, trunkHeight, 8);
  for (const osg::Vec3& tier : tiers) addCone(crown, {0, 0, tier.y()}, tier.x(), tier.z(), 10);
  return model(name, trunk, crown);
}

// Broadleaf tree: trunk and one or two crown spheres (centre, radius).
osg::ref_ptr<osg::Group> broadleaf(const char* name, float trunkRadius, float trunkHeight,
                                   std::initializer_list<osg::Vec4> spheres,
                                   const osg::Vec4& green) {
  Mesh trunk("bark", kBark), crown("leaves", green);
  addCylinder(trunk, {0, 0, 0}, trunkRadius, trunkHeight, 8);
  for (const osg::Vec4& s : spheres) addSphere(crown, {s.x(), s.y(), s.z()}, s.w(), 10, 7);
  return model(name, trunk, crown);
}

}  // namespace

osg::ref_ptr<osg::Group> buildWoodland() {
  osg::ref_ptr<osg::Group> wood = sceneRoot("woodland");
  // The instances are uniformly scaled: let GL renormalize the normals.
  wood->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);

  Mesh ground("ground", {0.42f, 0.5f, 0.26f, 1.0f});
  addBox(ground, {-kWoodHalf, -kWoodHalf, -0.5f}, {kWoodHalf, kWoodHalf, 0.0f});
  ground.addTo(*wood);

  const osg::ref_ptr<osg::Group> models[] = {
      conifer("spruce", 0.18f, 2.0f, {{1.6f, 1.2f, 3.2f}, {1.2f, 2.8f, 2.6f}, {0.8f, 4.2f, 2.0f}},
              {0.16f, 0.36f, 0.2f, 1.0f}),
      conifer("fir", 0.2f, 3.0f, {{1.3f, 2.0f, 3.0f}, {1.0f, 3.8f, 2.5f}, {0.6f, 5.5f, 2.0f}},
              {0.2f, 0.4f, 0.24f, 1.0f}),
      broadleaf("oak", 0.25f, 3.0f, {{0.0f, 0.0f, 4.2f, 2.0f}}, {0.34f, 0.55f, 0.22f, 1.0f}),
      broadleaf("birch", 0.22f, 2.5f, {{0.0f, 0.0f, 3.6f, 1.6f}, {0.8f, 0.4f, 4.6f, 1.2f}},
                {0.45f, 0.62f, 0.26f, 1.0f}),
  };

  // Rejection sampling: uniform candidates, dropped in the clearing or too close to an
  // earlier tree. The attempt limit only guards the loop; 300 trees fit easily.
  DeterministicRandom random(kWoodSeed);
  std::vector<osg::Vec2> trunks;
  const float range = kWoodHalf - kTreeMargin;
  for (int attempt = 0; attempt < 100000 && static_cast<int>(trunks.size()) < kTreeCount;
       ++attempt) {
    // Centimetre raster, whole degrees, 1% scale steps: short, exact numbers in the file.
    const float x = std::round(random.uniformFloat(-range, range) * 100.0f) / 100.0f;
    const float y = std::round(random.uniformFloat(-range, range) * 100.0f) / 100.0f;
    const int kind = random.below(4);
    const int heading = random.below(360);
    const float scale = static_cast<float>(75 + random.below(56)) / 100.0f;  // 0.75 .. 1.30
    const osg::Vec2 p(x, y);
    if (p.length() < kClearingRadius + 2.0f) continue;
    const auto tooClose = [&](const osg::Vec2& q) {
      return (p - q).length2() < kTreeSpacing * kTreeSpacing;
    };
    if (std::any_of(trunks.begin(), trunks.end(), tooClose)) continue;
    trunks.push_back(p);

    osg::ref_ptr<osg::MatrixTransform> tree = new osg::MatrixTransform(
        osg::Matrix::scale(scale, scale, scale) *
        osg::Matrix::rotate(osg::DegreesToRadians(static_cast<double>(heading)), 0.0, 0.0, 1.0) *
        osg::Matrix::translate(x, y, 0.0));
    tree->addChild(models[kind]);
    wood->addChild(tree);
  }
  return wood;
}

}  // namespace camctl::scenes
