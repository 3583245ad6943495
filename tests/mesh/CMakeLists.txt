skein_add_test(test_mesh SOURCES test_primitives.cpp test_mesh_import.cpp test_decimate.cpp
  test_tube.cpp)
skein_add_test(test_mesh_inputs SOURCES test_mesh_file_check.cpp test_primitive_counts.cpp)
