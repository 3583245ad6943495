skein_add_test(test_app SOURCES test_input_controller.cpp test_document_controller.cpp
  test_app_window.cpp LIBS skein_app LABELS app)
target_compile_definitions(test_app PRIVATE SKEIN_EXE="$<TARGET_FILE:skein>")
add_dependencies(test_app skein)
