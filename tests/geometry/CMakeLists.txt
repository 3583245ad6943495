skein_add_test(test_geometry SOURCES test_plane.cpp test_bspline.cpp test_curve_fit.cpp test_stroke_average.cpp
  test_extruded_surface.cpp
  test_curve_splice.cpp test_arc_length.cpp test_polyline_closest_points.cpp
  test_curve_end_pull.cpp test_coons_patch.cpp test_loop_corners.cpp test_menger_curvature.cpp
  test_similarity_fit.cpp test_min_skew_plane.cpp test_banded_cholesky.cpp test_slab_clip.cpp)
