skein_add_test(test_view SOURCES test_camera.cpp test_navigation.cpp test_paper_view.cpp)
