# The test helpers' own checks.
skein_add_test(test_support SOURCES test_polyline_distance.cpp LABELS support)
