# Placeholder: the segmenter library lands here (target trellis_segmenter).
add_library(trellis_segmenter INTERFACE)
add_subdirectory(evaluation)
