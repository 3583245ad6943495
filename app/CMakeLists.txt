# The desktop app, linked into the skein executable. document_controller, input_controller and
# input_script hold no GL and are unit-tested without a window.
# In unity batches (src/CMakeLists.txt), but document_controller.cpp, which has a define of its own.
skein_unity_sources(sources skein_app app.cpp axis_widget_view.cpp input_controller.cpp
  input_script.cpp paper_mode.cpp patch_command.cpp sketch_surface_view.cpp worker.cpp
  x11_event_times.cpp)
add_library(skein_app STATIC ${sources} document_controller.cpp)
target_compile_options(skein_app PRIVATE ${SKEIN_WARNINGS})
target_include_directories(skein_app PUBLIC ${PROJECT_SOURCE_DIR})
# Only the file that reads it: the checkout's path in every app file's flags would keep ccache from
# hitting them in a clone in another folder.
set_property(SOURCE document_controller.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SKEIN_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Xlib and XInput 2: each pointer event's own position and time, and a pen's pressure
# (x11_event_times.cpp, the one file that includes them).
target_link_libraries(skein_app PUBLIC skein_core skein_render PRIVATE skein_imgui glfw PkgConfig::EPOXY
                      X11::X11 X11::Xi Threads::Threads)
