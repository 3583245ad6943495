skein_add_test(test_geometry SOURCES test_plane.cpp)
