# The segment run (`trellis segment` without the argument parsing): a folder of clouds in, a
# prediction folder out. Its own library so that the segmenter itself stays free of folders.
add_library(trellis_segment_run SegmentRun.cpp)
target_link_libraries(trellis_segment_run PUBLIC trellis_segmenter PRIVATE trellis_io trellis_sensor TBB::tbb
  trellis_warnings)
