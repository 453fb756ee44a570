// Risk prediction (thesis ch. 3 §3.4, Fig. 14) in the divided hall: a player running east
// along the north side toward the wall's end is about to turn where the camera in the
// north-west corner cannot see.
#include "camctl/planning/RiskPredictor.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "PlanningScenes.h"
#include "camctl/Error.h"
#include "camctl/geometry/CollisionScene.h"
#include "camctl/planning/RoadmapBuilder.h"

using namespace camctl;
using Eigen::Vector3f;

namespace {

using test::hallRoadmap;

const Vector3f kCamera(3, 10, 2);

}  // namespace

TEST(RiskPredictor, FindsTheHiddenRegionAheadOfTheRunningPlayer) {
  const RiskPredictor predictor(hallRoadmap());
  RiskSettings settings;
  settings.c = 2.0f;
  const auto risk = predictor.predict({14, 9.5f, 2}, {5, 0, 0}, kCamera, settings);
  ASSERT_TRUE(risk);
  EXPECT_LT(risk->visibility, 0.5f);
  EXPECT_GT(risk->direction.x(), 0.0f) << "ahead of the player";
  EXPECT_NEAR(risk->direction.z(), 0.0f, 1e-6f) << "projected on the ground";
  EXPECT_NEAR(risk->direction.norm(), 1.0f, 1e-5f);
  EXPECT_LE(risk->pathLength, settings.c * 5.0f + 2.0f);
  const Sphere& s = hallRoadmap()->spheres()[risk->sphere];
  EXPECT_GT(s.center.x(), 14.0f);
  // The sphere is reached by walking in the velocity's hemisphere.
  EXPECT_GE((s.center - Vector3f(14, 9.5f, 2)).dot(Vector3f(5, 0, 0)), 0.0f);
}

TEST(RiskPredictor, NoRiskWithinReachOfASlowPlayerOrBehindIt) {
  const RiskPredictor predictor(hallRoadmap());
  RiskSettings settings;
  settings.c = 0.1f;  // d_max ≈ r_max: the neighbourhood only
  EXPECT_FALSE(predictor.predict({8, 10, 2}, {0.1f, 0, 0}, kCamera, settings));
  // Running west toward the camera: everything ahead is visible.
  settings.c = 2.0f;
  EXPECT_FALSE(predictor.predict({14, 10, 2}, {-5, 0, 0}, kCamera, settings));
}

TEST(RiskPredictor, FullThreeDProjectsOnTheVelocityUpPlane) {
  const RiskPredictor predictor(hallRoadmap());
  RiskSettings settings;
  settings.c = 2.0f;
  settings.fullThreeD = true;
  const Vector3f velocity(5, 0, 0);
  const auto risk = predictor.predict({14, 9.5f, 2}, velocity, kCamera, settings);
  ASSERT_TRUE(risk);
  EXPECT_NEAR(risk->direction.y(), 0.0f, 1e-5f) << "in the x–z plane";
}

TEST(RiskPredictor, BadInput) {
  const RiskPredictor predictor(hallRoadmap());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(predictor.predict({nan, 0, 0}, {1, 0, 0}, kCamera), Error);
  EXPECT_THROW(predictor.predict({1, 1, 1}, {1, nan, 0}, kCamera), Error);
  RiskSettings bad;
  bad.up = Vector3f::Zero();
  EXPECT_THROW(predictor.predict({1, 1, 1}, {1, 0, 0}, kCamera, bad), Error);
  EXPECT_FALSE(predictor.predict({100, 100, 100}, {1, 0, 0}, kCamera)) << "outside the roadmap";
  EXPECT_THROW(RiskPredictor(nullptr), Error);
}
