# camctl/planning (thesis ch. 3): roadmap construction, visibility table (and the clustered
# table for large roadmaps), roadmap file, the
# transition planner, risk prediction, dynamic planning, and the dynamic occluders as Bullet
# shapes (§3.2, "Extended Path Smoothing", Fig. 12): camctl::Occluder (sphere, box,
# compound, mesh, any Bullet shape), its bounding sphere and exact segment test, and the
# ray-cast occlusion maps that see the exact shapes.
camctl_add_test(test_core_planning
  SOURCES TriangleBoxOverlapTest.cpp OccupancyGridTest.cpp RoadmapBuilderTest.cpp
          RoadmapTest.cpp VisibilityTableTest.cpp ClusteredVisibilityTableTest.cpp RoadmapFileTest.cpp RoadmapVisibilityTest.cpp SeedFillTest.cpp RoadmapBudgetTest.cpp
          OcclusionMapTest.cpp CoarsePlannerTest.cpp RadixHeapTest.cpp TransitionPlannerTest.cpp RiskPredictorTest.cpp
          DynamicOccludersTest.cpp DynamicPlannerTest.cpp
          OccluderTest.cpp OccluderMapsTest.cpp ViewpointFinderTest.cpp
  LIBS camctl_core camctl_test_support Threads::Threads)
