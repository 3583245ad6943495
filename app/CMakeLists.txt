# The desktop app, linked into the skein executable. document_controller, input_controller and
# input_script hold no GL and are unit-tested without a window.
add_library(skein_app STATIC app.cpp axis_widget_view.cpp document_controller.cpp input_controller.cpp
  input_script.cpp paper_mode.cpp patch_command.cpp sketch_surface_view.cpp)
target_compile_options(skein_app PRIVATE ${SKEIN_WARNINGS})
target_include_directories(skein_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(skein_app PRIVATE SKEIN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(skein_app PUBLIC skein_core skein_render PRIVATE skein_imgui glfw PkgConfig::EPOXY)
