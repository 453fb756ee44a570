// osgCamCtl::RoadmapNode (thesis ch. 3 §2.1, Fig. 2/3): built from an OSG scene with the
// real RoadmapBuilder, its visualization drawables (counts, visibility colors, laziness,
// bounds) and real headless renders through HeadlessContext.
#include <gtest/gtest.h>

#include <osgUtil/CullVisitor>

#include <cstdint>
#include <string>
#include <vector>

#include "RoadmapScenes.h"
#include "camctl/Error.h"
#include "osgCamCtl/EigenOsg.h"
#include "osgCamCtl/HeadlessContext.h"
#include "osgCamCtl/RoadmapNode.h"
#include "osgCamCtl/SceneCollision.h"

using osgCamCtl::RoadmapNode;

namespace {

// One roadmap of the two rooms for the whole suite (built once: ~0.5 s).
const osg::ref_ptr<RoadmapNode>& twoRoomRoadmap() {
  static const osg::ref_ptr<RoadmapNode> node = [] {
    osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
    return RoadmapNode::build(*scene, roadmap_test::coarse());
  }();
  return node;
}

osg::ref_ptr<RoadmapNode> freshNode() {
  osg::ref_ptr<RoadmapNode> node = new RoadmapNode(twoRoomRoadmap()->getRoadmap());
  node->setCollision(twoRoomRoadmap()->getCollision());
  return node;
}

unsigned int indexCount(const osg::Geometry* geometry) {
  unsigned int count = 0;
  for (unsigned int i = 0; i < geometry->getNumPrimitiveSets(); ++i)
    count += geometry->getPrimitiveSet(i)->getNumIndices();
  return count;
}

const osg::Vec4ubArray& colorsOf(const osg::Geometry* geometry) {
  return *static_cast<const osg::Vec4ubArray*>(geometry->getColorArray());
}

osg::Vec4ub bytes(const osg::Vec4& c, unsigned char alpha) {
  auto b = [](float v) { return static_cast<unsigned char>(std::lround(v * 255.0f)); };
  return {b(c.r()), b(c.g()), b(c.b()), alpha};
}

struct PixelCounts {
  int red = 0, green = 0, blue = 0, other = 0;
};

// Pixels of a clear-black frame by dominant color.
PixelCounts countPixels(const osg::Image& image) {
  PixelCounts counts;
  for (int y = 0; y < image.t(); ++y)
    for (int x = 0; x < image.s(); ++x) {
      const unsigned char* p = image.data(x, y);
      const int r = p[0], g = p[1], b = p[2];
      if (r + g + b < 12) continue;  // background
      if (r > g + 40 && r > b + 40)
        ++counts.red;
      else if (g > r + 40 && g > b + 40)
        ++counts.green;
      else if (b > r + 40 && b > g + 20)
        ++counts.blue;
      else
        ++counts.other;
    }
  return counts;
}

// Renders `root` from in front of the two rooms (from -y, looking at their centre).
osg::ref_ptr<osg::Image> render(osg::Node* root) {
  osgCamCtl::HeadlessContext context(160, 120);
  context.camera()->setClearColor({0, 0, 0, 1});
  context.camera()->setProjectionMatrixAsPerspective(40.0, 160.0 / 120.0, 0.5, 200.0);
  context.camera()->setViewMatrixAsLookAt({6, -18, 10}, {6, 4, 2}, {0, 0, 1});
  context.setSceneData(root);
  context.frame();
  context.frame();
  return new osg::Image(*context.color(), osg::CopyOp::DEEP_COPY_ALL);
}

}  // namespace

TEST(RoadmapNode, BuildsFromAnOsgScene) {
  const osg::ref_ptr<RoadmapNode>& node = twoRoomRoadmap();
  ASSERT_TRUE(node->getRoadmap());
  const camctl::Roadmap& roadmap = *node->getRoadmap();
  EXPECT_GT(roadmap.sphereCount(), 20u);
  EXPECT_LT(roadmap.sphereCount(), 2000u);
  EXPECT_GT(roadmap.nodeCount(), roadmap.sphereCount() / 2);
  EXPECT_EQ(roadmap.visibility().sphereCount(), roadmap.sphereCount());
  ASSERT_TRUE(node->getCollision());
  // The collision scene holds the scene's triangles (world coordinates) and the roadmap
  // is stamped with their fingerprint.
  osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
  const camctl::TriangleSoup triangles = osgCamCtl::SceneCollision::triangles(*scene);
  EXPECT_EQ(node->getCollision()->triangles().triangleCount(), triangles.triangleCount());
  EXPECT_EQ(roadmap.info().sceneFingerprint, triangles.fingerprint());
  EXPECT_EQ(roadmap.info().settings, roadmap_test::coarse());
  // No sphere touches the geometry; spheres exist on both sides of the wall.
  bool left = false, right = false;
  for (const camctl::Sphere& s : roadmap.spheres()) {
    EXPECT_FALSE(node->getCollision()->sphereOverlaps(s.center, s.radius));
    left |= s.center.x() < 5.9f;
    right |= s.center.x() > 6.1f;
  }
  EXPECT_TRUE(left && right);
  EXPECT_TRUE(node->getFileName().empty());
  EXPECT_EQ(node->getVisualization(), RoadmapNode::None);
}

TEST(RoadmapNode, BuildReportsProgressAndRejectsBadInput) {
  osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
  camctl::RoadmapSettings settings = roadmap_test::coarse();
  settings.cellSize = 1.0f;
  std::vector<std::string> stages;
  float last = -1.0f;
  bool monotonic = true;
  RoadmapNode::build(*scene, settings, [&](std::string_view stage, float fraction) {
    if (stages.empty() || stages.back() != stage) {
      stages.emplace_back(stage);
      last = -1.0f;
    }
    monotonic &= fraction >= last && fraction >= 0.0f && fraction <= 1.0f;
    last = fraction;
  });
  EXPECT_EQ(stages, (std::vector<std::string>{"spheres", "visibility"}));
  EXPECT_TRUE(monotonic);

  settings.cellSize = 0.0f;
  EXPECT_THROW(RoadmapNode::build(*scene, settings), camctl::Error);
  settings.cellSize = 1.0f;
  settings.minRadius = 3.0f;
  settings.maxRadius = 1.0f;
  EXPECT_THROW(RoadmapNode::build(*scene, settings), camctl::Error);
  osg::ref_ptr<osg::Node> lines = roadmap_test::linesOnly();
  try {
    RoadmapNode::build(*lines, roadmap_test::coarse());
    FAIL() << "a scene without triangles was accepted";
  } catch (const camctl::Error& error) {
    EXPECT_NE(std::string(error.what()).find("no triangles"), std::string::npos) << error.what();
  }
}

TEST(RoadmapNode, DrawsNothingByDefault) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->updateVisualization();
  EXPECT_EQ(node->getSphereGeometry(), nullptr);
  EXPECT_EQ(node->getPortalGeometry(), nullptr);
  EXPECT_EQ(node->getEdgeGeometry(), nullptr);
  EXPECT_EQ(node->getPathGeometry(), nullptr);
  // Without children and visualization it has no extent (invisible to near/far fitting).
  EXPECT_FALSE(node->getBound().valid());
}

TEST(RoadmapNode, VisualizationGeometryCounts) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  const camctl::Roadmap& roadmap = *node->getRoadmap();
  const auto spheres = static_cast<unsigned int>(roadmap.sphereCount());
  const auto portals = static_cast<unsigned int>(roadmap.nodeCount());
  node->setVisualization(RoadmapNode::All);
  node->updateVisualization();
  ASSERT_NE(node->getSphereGeometry(), nullptr);
  ASSERT_NE(node->getPortalGeometry(), nullptr);
  ASSERT_NE(node->getEdgeGeometry(), nullptr);
  EXPECT_EQ(node->getPathGeometry(), nullptr);
  // One merged icosphere mesh for all spheres.
  EXPECT_EQ(node->getSphereGeometry()->getVertexArray()->getNumElements(),
            spheres * RoadmapNode::kSphereVertices);
  EXPECT_EQ(indexCount(node->getSphereGeometry()), spheres * RoadmapNode::kSphereTriangles * 3);
  EXPECT_EQ(node->getSphereGeometry()->getNumPrimitiveSets(), 1u);
  // One line set of circles for all portals.
  EXPECT_EQ(node->getPortalGeometry()->getVertexArray()->getNumElements(),
            portals * RoadmapNode::kCircleSegments);
  EXPECT_EQ(indexCount(node->getPortalGeometry()), portals * RoadmapNode::kCircleSegments * 2);
  // GL_LINES over the portal centres: one vertex per graph node, two indices per edge.
  EXPECT_EQ(node->getEdgeGeometry()->getVertexArray()->getNumElements(), portals);
  EXPECT_EQ(indexCount(node->getEdgeGeometry()), 2 * roadmap.edgeCount());
  EXPECT_EQ(node->getEdgeGeometry()->getPrimitiveSet(0)->getMode(), GLenum(GL_LINES));

  // Wireframe: three circles per sphere.
  node->setSphereStyle(RoadmapNode::Wireframe);
  node->updateVisualization();
  EXPECT_EQ(node->getSphereGeometry()->getVertexArray()->getNumElements(),
            spheres * 3 * RoadmapNode::kCircleSegments);
  EXPECT_EQ(node->getSphereGeometry()->getPrimitiveSet(0)->getMode(), GLenum(GL_LINES));

  // Only what the mask asks for; the path as one line strip.
  node->setVisualization(RoadmapNode::Portals);
  node->setHighlightedPath({{1, 1, 1}, {3, 4, 2}, {9, 4, 2}});
  node->updateVisualization();
  EXPECT_EQ(node->getSphereGeometry(), nullptr);
  EXPECT_NE(node->getPortalGeometry(), nullptr);
  EXPECT_EQ(node->getEdgeGeometry(), nullptr);
  ASSERT_NE(node->getPathGeometry(), nullptr);
  EXPECT_EQ(node->getPathGeometry()->getVertexArray()->getNumElements(), 3u);
  EXPECT_EQ(node->getPathGeometry()->getPrimitiveSet(0)->getMode(), GLenum(GL_LINE_STRIP));
}

TEST(RoadmapNode, ColorsFollowTheFocusSphereVisibility) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  const camctl::Roadmap& roadmap = *node->getRoadmap();
  node->setVisualization(RoadmapNode::Spheres | RoadmapNode::Portals);
  node->setSphereOpacity(1.0f);
  // No focus: grey.
  node->updateVisualization();
  EXPECT_FALSE(node->getFocusSphere().has_value());
  EXPECT_EQ(colorsOf(node->getSphereGeometry())[0], bytes(RoadmapNode::noFocusColor(), 255));

  node->setFocus(roadmap_test::leftRoom());
  node->updateVisualization();
  const std::optional<std::uint32_t> focus = node->getFocusSphere();
  ASSERT_TRUE(focus.has_value());
  EXPECT_TRUE(roadmap.spheres()[*focus].contains(osgCamCtl::toEigen(roadmap_test::leftRoom())));
  const std::vector<float> p = node->getFocusVisibility();
  ASSERT_EQ(p.size(), roadmap.sphereCount());
  EXPECT_EQ(p[*focus], 1.0f);
  // Per sphere, its kSphereVertices vertices carry visibilityColor(p(S, S_f)).
  const osg::Vec4ubArray& colors = colorsOf(node->getSphereGeometry());
  int hidden = 0, visible = 0;
  for (std::uint32_t i = 0; i < roadmap.sphereCount(); ++i) {
    EXPECT_EQ(p[i], i == *focus ? 1.0f : roadmap.visibility().probability(i, *focus));
    ASSERT_EQ(colors[i * RoadmapNode::kSphereVertices],
              bytes(RoadmapNode::visibilityColor(p[i]), 255))
        << "sphere " << i;
    hidden += p[i] == 0.0f;
    visible += p[i] == 1.0f;
  }
  EXPECT_GT(hidden, 0);   // the corners of the right room are behind the wall
  EXPECT_GT(visible, 1);  // the left room sees itself
  // Portals: the mean of their two spheres.
  const osg::Vec4ubArray& portalColors = colorsOf(node->getPortalGeometry());
  const camctl::Portal& portal = roadmap.portals()[0];
  EXPECT_EQ(
      portalColors[0],
      bytes(RoadmapNode::visibilityColor(0.5f * (p[portal.spheres[0]] + p[portal.spheres[1]])),
            255));

  // The color scale: red hidden, yellow half, green visible.
  EXPECT_EQ(RoadmapNode::visibilityColor(0.0f), osg::Vec4(1, 0, 0, 1));
  EXPECT_EQ(RoadmapNode::visibilityColor(0.5f), osg::Vec4(1, 1, 0, 1));
  EXPECT_EQ(RoadmapNode::visibilityColor(1.0f), osg::Vec4(0, 1, 0, 1));

  // A focus outside every sphere takes the nearest one.
  node->setFocus({3.0f, 4.0f, -5.0f});
  ASSERT_TRUE(node->getFocusSphere().has_value());
  node->clearFocus();
  EXPECT_FALSE(node->getFocusSphere().has_value());
  EXPECT_TRUE(node->getFocusVisibility().empty());
}

TEST(RoadmapNode, RebuildsLazilyAndOnlyWhenChanged) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->setVisualization(RoadmapNode::Spheres);
  node->updateVisualization();
  osg::ref_ptr<osg::Geometry> first = node->getSphereGeometry();
  node->updateVisualization();  // nothing changed
  EXPECT_EQ(node->getSphereGeometry(), first.get());
  node->setFocus(roadmap_test::rightRoom());  // marks dirty; a traversal rebuilds
  EXPECT_EQ(node->getSphereGeometry(), first.get());
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(node);
  EXPECT_GT(root->getNumChildrenRequiringUpdateTraversal(), 0u);
  osg::ref_ptr<osg::Image> image = render(root.get());
  EXPECT_NE(node->getSphereGeometry(), first.get());
  // The sphere opacity lands in the vertex alpha.
  node->setSphereOpacity(0.5f);
  node->updateVisualization();
  EXPECT_EQ(colorsOf(node->getSphereGeometry())[0].a(), 128);
  node->setSphereOpacity(7.0f);
  EXPECT_EQ(node->getSphereOpacity(), 1.0f);
  EXPECT_THROW(node->setPathWidth(0.0f), camctl::Error);
}

TEST(RoadmapNode, BoundCoversTheRoadmapWhileShown) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->setVisualization(RoadmapNode::Edges);
  const osg::BoundingSphere bound = node->getBound();
  ASSERT_TRUE(bound.valid());
  const camctl::Aabb box = node->getRoadmap()->bounds();
  for (const Eigen::Vector3f& corner : {box.min, box.max})
    EXPECT_LE((osgCamCtl::toOsg(corner) - bound.center()).length(), bound.radius() * 1.0001f);
  node->setVisualization(RoadmapNode::None);
  EXPECT_FALSE(node->getBound().valid());
}

TEST(RoadmapNode, VisualizationIsNotSceneGeometry) {
  // Collision gathering (and any other non-cull visitor) passes the drawables by.
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->setVisualization(RoadmapNode::All);
  node->updateVisualization();
  EXPECT_EQ(osgCamCtl::SceneCollision::triangles(*node).triangleCount(), 0u);
  node->addChild(roadmap_test::oneBox());
  EXPECT_EQ(osgCamCtl::SceneCollision::triangles(*node).triangleCount(), 12u);
}

TEST(RoadmapNode, CopySharesTheRoadmapAndSettings) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->setVisualization(RoadmapNode::Spheres | RoadmapNode::Edges);
  node->setFocus(roadmap_test::leftRoom());
  node->setSphereStyle(RoadmapNode::Wireframe);
  node->setFileName("rooms.camroadmap");
  osg::ref_ptr<RoadmapNode> copy =
      static_cast<RoadmapNode*>(node->clone(osg::CopyOp::SHALLOW_COPY));
  EXPECT_EQ(copy->getRoadmap(), node->getRoadmap());
  EXPECT_EQ(copy->getCollision(), node->getCollision());
  EXPECT_EQ(copy->getVisualization(), node->getVisualization());
  EXPECT_EQ(copy->getFocus(), node->getFocus());
  EXPECT_EQ(copy->getSphereStyle(), RoadmapNode::Wireframe);
  EXPECT_EQ(copy->getFileName(), "rooms.camroadmap");
  EXPECT_STREQ(copy->className(), "RoadmapNode");
  EXPECT_STREQ(copy->libraryName(), "osgCamCtl");
}

TEST(RoadmapNodeRender, VisualizationShowsVisibilityColorsAndNoneDrawsNothing) {
  osg::ref_ptr<RoadmapNode> node = freshNode();
  node->setFocus(roadmap_test::leftRoom());
  node->setSphereOpacity(1.0f);

  // None: the frame stays black.
  const PixelCounts none = countPixels(*render(node.get()));
  EXPECT_EQ(none.red + none.green + none.blue + none.other, 0);

  // Spheres: the left room (the focus) green, hidden parts of the right room red.
  node->setVisualization(RoadmapNode::Spheres);
  const PixelCounts spheres = countPixels(*render(node.get()));
  EXPECT_GT(spheres.green, 300);
  EXPECT_GT(spheres.red, 100);
  EXPECT_EQ(spheres.blue, 0);

  // The highlighted path is drawn on top of the opaque spheres.
  node->setHighlightedPath({{1.0f, 4.0f, 2.0f}, {11.0f, 4.0f, 2.0f}});
  node->setPathWidth(6.0f);
  const PixelCounts path = countPixels(*render(node.get()));
  EXPECT_GT(path.blue, 200);

  // Edges and portals without a focus: grey lines only.
  node->clearHighlightedPath();
  node->clearFocus();
  node->setVisualization(RoadmapNode::Edges | RoadmapNode::Portals);
  const PixelCounts grey = countPixels(*render(node.get()));
  EXPECT_GT(grey.other, 100);
  EXPECT_EQ(grey.red + grey.green + grey.blue, 0);
}

// Separate collision and occluder triangles (issue #18): the spheres avoid the collision
// scene, the visibility sees through what is not an occluder; both scenes are kept.
TEST(RoadmapNode, BuildsFromCollisionAndOccluderTriangles) {
  osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
  const camctl::TriangleSoup collision = osgCamCtl::SceneCollision::triangles(*scene);
  camctl::TriangleSoup floor;  // the dividing wall is glass: only the floor occludes
  for (std::size_t i = 0; i < collision.triangleCount(); ++i) {
    const auto t = collision.triangle(i);
    if (std::max({t[0].z(), t[1].z(), t[2].z()}) < 0.01f) floor.addTriangle(t[0], t[1], t[2]);
  }
  ASSERT_GT(floor.triangleCount(), 0u);
  const camctl::RoadmapSettings settings = roadmap_test::coarse();
  osg::ref_ptr<RoadmapNode> solid = RoadmapNode::build(*scene, settings);
  osg::ref_ptr<RoadmapNode> glass = RoadmapNode::build(collision, floor, settings);
  ASSERT_TRUE(glass->getCollision() && glass->getOccluders());
  EXPECT_EQ(glass->getCollision()->triangles().fingerprint(), collision.fingerprint());
  EXPECT_EQ(glass->getOccluders()->triangles().fingerprint(), floor.fingerprint());
  EXPECT_EQ(solid->getOccluders(), solid->getCollision());
  EXPECT_EQ(glass->getRoadmap()->sphereCount(), solid->getRoadmap()->sphereCount());
  // Two points in different rooms off the doorway's line of sight.
  const camctl::Roadmap& a = *solid->getRoadmap();
  const camctl::Roadmap& b = *glass->getRoadmap();
  const auto left = a.sphereAt({2, 1.5f, 1.5f}), right = a.sphereAt({10, 1.5f, 1.5f});
  ASSERT_TRUE(left && right);
  EXPECT_LT(a.visibility().probability(*left, *right), 0.3f);
  EXPECT_GT(b.visibility().probability(*left, *right), 0.7f);
}

// The sphere budget rule of camctl-roadmap, through the node.
TEST(RoadmapNode, BuildsForASphereBudget) {
  osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
  camctl::RoadmapSettings settings = roadmap_test::coarse();
  osg::ref_ptr<RoadmapNode> node = RoadmapNode::buildForSpheres(*scene, settings, 400);
  const std::size_t n = node->getRoadmap()->sphereCount();
  EXPECT_GT(n, 400u * 7 / 10);
  EXPECT_LT(n, 400u * 13 / 10);
  EXPECT_NE(node->getRoadmap()->info().settings.cellSize, settings.cellSize);
  EXPECT_THROW(RoadmapNode::buildForSpheres(*scene, settings, 0), camctl::Error);
}

// RoadmapNode::build takes the settings' visibility table: the clustered one colours the
// spheres from it as from the per-pair table, and near pairs agree between the two.
TEST(RoadmapNode, BuildsWithTheClusteredVisibilityTable) {
  osg::ref_ptr<osg::Node> scene = roadmap_test::twoRooms();
  camctl::RoadmapSettings settings = roadmap_test::coarse();
  settings.visibilityStorage = camctl::VisibilityStorage::Clustered;
  settings.clusterCells = 3.0f;
  osg::ref_ptr<RoadmapNode> node = RoadmapNode::build(*scene, settings);
  const camctl::Roadmap& roadmap = *node->getRoadmap();
  const camctl::ClusteredVisibilityTable* table = roadmap.visibility().clustered();
  ASSERT_NE(table, nullptr);
  const camctl::Roadmap& perPair = *twoRoomRoadmap()->getRoadmap();
  ASSERT_EQ(roadmap.spheres().size(), perPair.spheres().size());
  node->setFocus(roadmap_test::leftRoom());
  const std::optional<std::uint32_t> focus = node->getFocusSphere();
  ASSERT_TRUE(focus.has_value());
  const std::vector<float> p = node->getFocusVisibility();
  ASSERT_EQ(p.size(), roadmap.sphereCount());
  for (std::uint32_t i = 0; i < roadmap.sphereCount(); ++i) {
    EXPECT_EQ(p[i], i == *focus ? 1.0f : roadmap.visibility().probability(i, *focus));
    if (table->near(i, *focus)) {
      EXPECT_EQ(p[i], i == *focus ? 1.0f : perPair.visibility().probability(i, *focus));
    }
  }
}
