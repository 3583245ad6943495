# skein_render: the OpenGL 3.3 core renderer (shared by the app and headless PNG output). All GL and
# EGL use stays inside this library.
add_library(skein_render STATIC
  image.cpp
  headless_context.cpp
  renderer.cpp
)
target_compile_options(skein_render PRIVATE ${SKEIN_WARNINGS})
target_include_directories(skein_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(skein_render
  PUBLIC skein_core
  PRIVATE PkgConfig::EPOXY PkgConfig::EGL ${STB_LIBRARY})
