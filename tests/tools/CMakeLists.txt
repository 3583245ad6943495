skein_add_test(test_tools
  SOURCES plane/test_plane_tool.cpp ink/test_drying.cpp ink/test_ink.cpp ink/test_curve_join.cpp)

# The 3D curve method tools of issue 7 (ortho_plane, extrusions, symmetric, epipolar).
skein_add_test(test_methods3d_tools
  SOURCES methods3d/test_sketch_surface_tools.cpp methods3d/test_two_curve_tools.cpp
          methods3d/test_tool_sketchability.cpp methods3d/test_crossing_snap.cpp
          methods3d/test_two_curve_ink.cpp)

# The gesture recognizer, against the committed corpus (tests/data/gestures) and unit cases.
skein_add_test(test_gestures
  SOURCES gestures/test_gesture_recognizer.cpp gestures/gesture_corpus.cpp
          gestures/test_auto_tool.cpp gestures/test_axis_widget.cpp gestures/test_auto_methods.cpp)

# Regenerates the corpus: generate_gesture_corpus tests/data/gestures (not run by the tests).
add_executable(generate_gesture_corpus
  gestures/generate_gesture_corpus.cpp gestures/gesture_corpus.cpp)
target_compile_options(generate_gesture_corpus PRIVATE ${SKEIN_WARNINGS})
target_include_directories(generate_gesture_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(generate_gesture_corpus PRIVATE skein_core)

# The virtual sketchbook (pages of curves) through the session.
skein_add_test(test_sketchbook
  SOURCES sketchbook/test_sketchbook.cpp gestures/gesture_corpus.cpp)

# Skippy (issue 10): vertex estimation, the segment graph and its best path; curve construction,
# the skip tool, editing and transients.
skein_add_test(test_skip
  SOURCES skip/test_vertex_estimation.cpp
          skip/test_segment_graph.cpp
          skip/test_curve_construction.cpp
          skip/test_skip_tool.cpp
          skip/test_skip_ground_truth.cpp
          skip/test_segment_pick.cpp)
# SecondSkin's loops, patches and volumes (issue 9): curve graph, make_patch, make_volume.
skein_add_test(test_solid SOURCES solid/test_curve_graph.cpp solid/test_solid_tool.cpp
          solid/test_extrude_tool.cpp)
# SecondSkin (issue 8): stroke classification against a labelled suite, and 3D inference and
# fitness against analytic ground truth.
skein_add_test(test_shell
  SOURCES shell/test_stroke_classifier.cpp shell/test_shell_inference.cpp)

# SecondSkin's shell tool (issue 8): stroke context, and the tool through the session.
skein_add_test(test_shell_tool SOURCES shell/test_shell_context.cpp shell/test_shell_tool.cpp
               shell/test_shell_loops.cpp shell/test_shell_layers.cpp)
