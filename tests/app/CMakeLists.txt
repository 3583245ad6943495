skein_add_test(test_app SOURCES test_input_controller.cpp test_document_controller.cpp
  test_paper_mode.cpp test_axis_widget_view.cpp
  test_app_window.cpp test_app_methods3d.cpp test_app_shell.cpp test_patch_command.cpp
  test_app_loop.cpp test_app_skip.cpp LIBS skein_app LABELS app)
target_compile_definitions(test_app PRIVATE SKEIN_EXE="$<TARGET_FILE:skein>")
add_dependencies(test_app skein)
skein_add_test(test_input_script SOURCES test_input_script.cpp LIBS skein_app LABELS app)
# The real app killed at random points of a scripted session (about 25 s): ctest -R AppCrash.
skein_add_test(test_app_crash SOURCES test_app_crash.cpp LIBS skein_app LABELS app)
target_compile_definitions(test_app_crash PRIVATE SKEIN_EXE="$<TARGET_FILE:skein>")
add_dependencies(test_app_crash skein)
