skein_add_test(test_scene SOURCES test_ray_scene.cpp test_silhouette.cpp test_distance_field.cpp
  test_level_set_ray.cpp test_ambient_occlusion.cpp test_layered_distance.cpp)
