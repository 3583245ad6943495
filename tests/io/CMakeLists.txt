skein_add_test(test_io SOURCES test_session_json.cpp test_journal.cpp test_obj_export.cpp
  test_atomic_file.cpp test_svg_export.cpp)
skein_add_test(test_io_inputs SOURCES test_input_files.cpp test_obj_names.cpp)
skein_add_test(test_io_export SOURCES test_model_export.cpp test_export_band.cpp LIBS assimp::assimp skein_occt)
