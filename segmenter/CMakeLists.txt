# The ICINCO 2023 segmenter: shared stage code, the PCL reference and the fast implementation.
add_library(trellis_segmenter
  SegmenterConfig.cpp
  Segmenter.cpp
  ClusterShape.cpp
  GroundPlane.cpp
  LocalShape.cpp
  LatticeObjects.cpp
  ScanGrid.cpp
  reference/ReferenceBackend.cpp
  fast/NeighbourSearch.cpp
  fast/ExactKnn.cpp
  fast/VoxelCentroids.cpp
  fast/FastBackend.cpp)
target_link_libraries(trellis_segmenter
  PUBLIC trellis_core
  PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
          ${PCL_FEATURES_LIBRARIES} ${PCL_FILTERS_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES}
          ${PCL_SAMPLE_CONSENSUS_LIBRARIES} trellis_warnings)

add_subdirectory(evaluation)
add_subdirectory(run)
