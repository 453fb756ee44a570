# Planning (thesis ch. 3): roadmap construction, visibility table, roadmap file.
camctl_add_test(test_planning
  SOURCES TriangleBoxOverlapTest.cpp OccupancyGridTest.cpp RoadmapBuilderTest.cpp
          RoadmapTest.cpp VisibilityTableTest.cpp RoadmapFileTest.cpp
          OcclusionMapTest.cpp PlannerTest.cpp RiskPredictorTest.cpp
          DynamicOccludersTest.cpp DynamicPlannerTest.cpp
  LIBS camctl_core)
