skein_add_test(test_tools SOURCES plane/test_plane_tool.cpp ink/test_drying.cpp ink/test_ink.cpp)
