skein_add_test(test_document SOURCES test_edit.cpp test_stroke.cpp)
