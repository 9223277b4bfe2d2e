# Segmenter tests: one file per concept, all on synthetic data built by the tests themselves.
trellis_add_test(segmenter_tests
  SOURCES GroundPlaneTest.cpp ClusterShapeTest.cpp DensityTest.cpp RegionGrowingTest.cpp LatticeObjectsTest.cpp
          FloodTest.cpp AgreementTest.cpp ConfigTest.cpp ExactKnnTest.cpp
          NeighbourSearchTest.cpp HeavyMembersTest.cpp
  LIBS trellis_segmenter ${PCL_FEATURES_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES}
       ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES})
