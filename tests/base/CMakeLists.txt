# The base area: error.h, types.h, file_access.h, progress.h.
skein_add_test(test_base SOURCES test_progress.cpp)
