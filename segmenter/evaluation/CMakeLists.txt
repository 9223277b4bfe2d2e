# The evaluator: metrics over plain structs, the readers of truth/prediction folders, and the
# writers of per_cloud.csv, summary.json and report.html (PNG pictures through picture/).

add_library(trellis_evaluation
  Metrics.cpp
  Timing.cpp
  EvaluationInputs.cpp
  Evaluation.cpp
  Format.cpp
  OutcomePictures.cpp
  SvgCharts.cpp
  ResultFiles.cpp
  HtmlReport.cpp
  EvaluationOutputs.cpp)
target_link_libraries(trellis_evaluation PUBLIC trellis_core trellis_io trellis_picture
  PRIVATE TBB::tbb trellis_warnings)
