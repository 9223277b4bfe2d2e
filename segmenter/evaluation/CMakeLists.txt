# Placeholder: the evaluator library lands here (target trellis_evaluation).
add_library(trellis_evaluation INTERFACE)
