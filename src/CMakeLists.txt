# skein_core: geometry and sketch engines. No OpenGL, no window, no ImGui.
#
# It is made of one static library per area (skein_<area>), each compiled against a view of
# include/ that holds only its own headers and those of the areas below it, so a wrong-way
# include ("skein/io/..." from geometry/) fails to build. The areas, bottom up:
#   base (error.h, types.h, file_access.h, progress.h) < json < geometry < view < mesh < scene < document
#   < cache < tools < session < io
# skein_core is the whole core, with the full include/ tree, for the app, the CLI and the tests.

set(SKEIN_INCLUDE_VIEWS ${CMAKE_CURRENT_BINARY_DIR}/include_views)

# skein_area(<area> SOURCES <files...> [DEPENDS <areas...>] [PRIVATE_LIBS <targets...>])
# DEPENDS lists the areas directly below it; what they depend on comes along.
function(skein_area area)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_LIBS" ${ARGN})
  set(closure ${ARG_DEPENDS})
  foreach(dep IN LISTS ARG_DEPENDS)
    get_property(below GLOBAL PROPERTY SKEIN_AREA_CLOSURE_${dep})
    list(APPEND closure ${below})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY SKEIN_AREA_CLOSURE_${area} ${closure})

  # The include view: skein/<area>/ and skein/<below>/ for every area below, plus the base headers.
  set(view ${SKEIN_INCLUDE_VIEWS}/${area})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view}/skein)
  foreach(header error.h types.h file_access.h progress.h)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/skein/${header} ${view}/skein/${header} SYMBOLIC)
  endforeach()
  foreach(visible IN LISTS area closure)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/skein/${visible})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/skein/${visible} ${view}/skein/${visible}
           SYMBOLIC)
    endif()
  endforeach()

  skein_unity_sources(sources skein_${area} ${ARG_SOURCES})
  add_library(skein_${area} STATIC ${sources})
  target_include_directories(skein_${area} PRIVATE ${view})
  target_compile_options(skein_${area} PRIVATE ${SKEIN_WARNINGS})
  set(links Eigen3::Eigen nlohmann_json::nlohmann_json)
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND links skein_${dep})
  endforeach()
  target_link_libraries(skein_${area} PUBLIC ${links} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

skein_area(base SOURCES error.cpp file_access.cpp progress.cpp)
skein_area(json SOURCES json/json_depth.cpp json/json_reader.cpp json/json_vec.cpp DEPENDS base)
skein_area(geometry
  SOURCES geometry/plane.cpp geometry/plane_grid.cpp geometry/bspline.cpp geometry/curve_fit.cpp
          geometry/stroke_average.cpp geometry/principal_axis.cpp geometry/extruded_surface.cpp
          geometry/surface_crossings.cpp geometry/ray_triangulation.cpp geometry/curve_splice.cpp
          geometry/arc_length.cpp geometry/polyline_closest_points.cpp
          geometry/local_displacement.cpp geometry/curve_end_pull.cpp
          geometry/coons_patch.cpp
          geometry/loop_corners.cpp
          geometry/menger_curvature.cpp geometry/similarity_fit.cpp
          geometry/min_skew_plane.cpp
          geometry/banded_cholesky.cpp
  DEPENDS base)
skein_area(view
  SOURCES view/camera.cpp view/framing.cpp view/navigation.cpp view/epipolar_geometry.cpp
          view/epipolar_matching.cpp view/symmetric_reconstruction.cpp
          view/two_view_reconstruction.cpp view/stroke_projection.cpp view/sketchability.cpp
          view/auto_tumble.cpp view/paper_view.cpp view/paper_rotation.cpp
  DEPENDS geometry)
skein_area(mesh
  SOURCES mesh/triangle_mesh.cpp mesh/primitives.cpp mesh/mesh_file_check.cpp mesh/mesh_import.cpp
          mesh/decimate.cpp mesh/tube.cpp
          mesh/mesh_topology.cpp mesh/weld.cpp
  DEPENDS geometry json
  PRIVATE_LIBS assimp::assimp meshoptimizer::meshoptimizer)
skein_area(scene SOURCES scene/ray_scene.cpp scene/silhouette.cpp scene/distance_field.cpp
          scene/level_set_ray.cpp scene/ambient_occlusion.cpp scene/layered_distance.cpp
          scene/background.cpp
  DEPENDS mesh view
  PRIVATE_LIBS embree TBB::tbb OpenVDB::openvdb)
skein_area(document SOURCES document/stroke.cpp document/document.cpp document/edit.cpp
  document/engine_data.cpp DEPENDS mesh view)
skein_area(cache SOURCES cache/derived_cache.cpp DEPENDS document scene)
skein_area(tools
  SOURCES tools/tool.cpp tools/preview.cpp tools/stroke_operation.cpp tools/tool_registry.cpp
          tools/plane/plane_tool.cpp tools/ink/drying.cpp tools/ink/wet_curve.cpp
          tools/ink/ink_service.cpp tools/ink/curve_join.cpp tools/ink/ink_tool.cpp
          tools/gestures/gesture_recognizer.cpp tools/gestures/axis_widget.cpp
          tools/gestures/auto_tool.cpp
          tools/sketchbook/sketchbook.cpp tools/sketchbook/sketchbook_tool.cpp
          tools/methods3d/surface_preview.cpp tools/methods3d/first_stroke.cpp
          tools/methods3d/two_curve_ink.cpp
          tools/methods3d/extrusion.cpp tools/methods3d/ortho_plane_tool.cpp
          tools/methods3d/ortho_extrude_tool.cpp tools/methods3d/oblique_extrude_tool.cpp
          tools/methods3d/symmetric_tool.cpp tools/methods3d/epipolar_tool.cpp
          tools/methods3d/crossing_snap.cpp
          # SecondSkin: layered sketching (tools/shell)
          tools/shell/curve_type.cpp
          tools/shell/shell_scene.cpp
          tools/shell/stroke_classifier.cpp
          tools/shell/shell_inference.cpp
          tools/shell/shell_context.cpp
          tools/shell/shell_loops.cpp
          tools/shell/shell_tool.cpp
          # SecondSkin: loops, patches and volumes (tools/solid)
          tools/solid/curve_graph.cpp
          tools/solid/swept_volume.cpp
          tools/solid/envelope.cpp
          tools/solid/surface_pick.cpp
          tools/solid/loop_patch.cpp
          tools/solid/solid_tool.cpp
          tools/solid/extrude_tool.cpp
          # Skippy: curves that weave around geometry (tools/skip)
          tools/skip/skip_options.cpp
          tools/skip/skip_scene.cpp
          tools/skip/vertex_estimation.cpp
          tools/skip/segment_graph.cpp
          tools/skip/curve_construction.cpp
          tools/skip/scaffolds.cpp
          tools/skip/skip_tool.cpp
          tools/skip/segment_pick.cpp

  DEPENDS cache json
  PRIVATE_LIBS TBB::tbb)
skein_area(session SOURCES session/mesh_source.cpp session/session.cpp session/auto_rotation.cpp
          session/auto_tumble_events.cpp
  DEPENDS tools)
skein_area(io
  SOURCES io/text_file.cpp io/camera_json.cpp io/session_json.cpp io/model_json.cpp
          io/obj_export.cpp io/svg_export.cpp io/session_replay.cpp io/journal.cpp io/atomic_file.cpp
          # Export (issue 9): one entry point, a writer per format; OpenCASCADE in cad_export.cpp
          io/model_export.cpp io/ply_export.cpp io/glb_export.cpp io/vtu_export.cpp
          io/cad_export.cpp
  DEPENDS session
  PRIVATE_LIBS skein_occt)

add_library(skein_core INTERFACE)
target_include_directories(skein_core INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(skein_core INTERFACE skein_io)

add_subdirectory(render)
