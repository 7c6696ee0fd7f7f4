furrow_add_test(test_geometry SOURCES test_geometry.cpp)
furrow_add_test(test_implement_track SOURCES test_implement_track.cpp)
furrow_add_test(test_decomposition SOURCES test_decomposition.cpp ../random_parcels.h)
