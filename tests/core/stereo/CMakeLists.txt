# camctl/stereo (thesis ch. 4): models, constraints, solvers, controller, Table 1/2.
camctl_add_test(test_core_stereo
  SOURCES DisplayTest.cpp StereoGeometryTest.cpp SolveStereoTest.cpp Table2Test.cpp
          StereoConstraintSolverTest.cpp StereoControllerTest.cpp
  LIBS camctl_core)
