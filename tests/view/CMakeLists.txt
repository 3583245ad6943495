skein_add_test(test_view SOURCES test_camera.cpp test_navigation.cpp test_paper_view.cpp)
skein_add_test(test_view_methods3d
  SOURCES test_symmetric_reconstruction.cpp test_two_view_reconstruction.cpp
          test_stroke_projection.cpp test_sketchability.cpp)
