skein_add_test(test_mesh SOURCES test_primitives.cpp test_mesh_import.cpp test_decimate.cpp
  test_tube.cpp test_mesh_topology.cpp)
