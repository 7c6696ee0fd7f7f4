furrow_add_test(test_timeline SOURCES test_timeline.cpp)
furrow_add_test(test_coverage SOURCES test_coverage.cpp)
furrow_add_test(test_envelope SOURCES test_envelope.cpp)
