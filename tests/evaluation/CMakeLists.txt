# The evaluator's tests: each builds its own crafted clouds (EvaluationTestData.hpp) in a temp dir.
trellis_add_test(evaluation_metrics_test SOURCES MetricsTest.cpp LIBS trellis_evaluation)
trellis_add_test(evaluation_timing_test SOURCES TimingTest.cpp LIBS trellis_evaluation)
trellis_add_test(evaluation_run_test SOURCES EvaluationRunTest.cpp LIBS trellis_evaluation)
trellis_add_test(evaluation_report_test SOURCES ReportTest.cpp LIBS trellis_evaluation)
trellis_add_test(evaluate_command_test SOURCES EvaluateCommandTest.cpp LIBS trellis_evaluation)
# TRELLIS_BINARY names the executable without depending on it; without this the CLI test would
# silently skip whenever `trellis` happened not to be built yet. (Under TRELLIS_SEGMENTER_ONLY
# there is no CLI, and the test skips.)
if(TARGET trellis)
  add_dependencies(evaluate_command_test trellis)
endif()
