furrow_add_test(test_timeline SOURCES test_timeline.cpp)
