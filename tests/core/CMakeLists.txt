# core/: the plain helpers every library shares.
trellis_add_test(core_tests SOURCES PercentileTest.cpp LIBS trellis_core)
