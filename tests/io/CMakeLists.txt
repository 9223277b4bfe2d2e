# io/: one test per on-disk contract, each a round trip against an expected struct (the writer's
# output read back by the reader), plus the files as other tools must see them.
trellis_add_test(io_tests
  SOURCES DatasetFolderTest.cpp ManifestTest.cpp PredictionFolderTest.cpp JsonTest.cpp
  LIBS trellis_io)
# The cloud reader on hostile files: claimed sizes, odd fields and labels, far coordinates.
trellis_add_test(cloud_reader_tests SOURCES CloudReaderTest.cpp LIBS trellis_io)
