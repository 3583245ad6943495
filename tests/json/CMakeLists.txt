skein_add_test(test_json SOURCES test_json_depth.cpp)
