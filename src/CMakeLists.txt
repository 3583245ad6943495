# skein_core: geometry and sketch engines. No OpenGL, no window, no ImGui.
add_library(skein_core
  error.cpp
  json/json_reader.cpp
  json/json_vec.cpp
  geometry/plane.cpp
  geometry/plane_grid.cpp
  view/camera.cpp
  view/framing.cpp
  view/navigation.cpp
  mesh/triangle_mesh.cpp
  mesh/primitives.cpp
  mesh/mesh_import.cpp
  scene/ray_scene.cpp
  document/stroke.cpp
  document/document.cpp
  document/edit.cpp
  tools/tool_registry.cpp
  tools/plane/plane_tool.cpp
  session/mesh_source.cpp
  session/session.cpp
  io/atomic_file.cpp
  io/text_file.cpp
  io/camera_json.cpp
  io/session_json.cpp
  io/model_json.cpp
  io/obj_export.cpp
  io/session_replay.cpp
  io/journal.cpp
)
target_include_directories(skein_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(skein_core PRIVATE ${SKEIN_WARNINGS})
target_link_libraries(skein_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE embree assimp::assimp TBB::tbb)

add_subdirectory(render)
