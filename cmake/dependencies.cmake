# Every dependency is a Debian 12 package installed by scripts/install_deps.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)  # mesh decimation (mesh/decimate)
# OpenVDB's own find module (Debian's libopenvdb-dev ships it beside the library).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
# Its find module sets BUILD_SHARED_LIBS; our libraries say STATIC explicitly anyway.
find_package(OpenVDB REQUIRED)
unset(BUILD_SHARED_LIBS)
# OpenCASCADE 7.6 for STEP and IGES export, linked only into skein_io (src/io/cad_export.cpp).
find_package(OpenCASCADE REQUIRED)
add_library(skein_occt INTERFACE)
target_include_directories(skein_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(skein_occt INTERFACE TKSTEP TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo
                      TKGeomBase TKG3d TKG2d TKMath TKernel)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_package(benchmark REQUIRED)
if(SKEIN_BUILD_APP)
  find_package(glfw3 3.3 REQUIRED)
  find_library(IMGUI_LIBRARY NAMES libimgui.a imgui REQUIRED)
  find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
  add_library(skein_imgui INTERFACE)
  target_include_directories(skein_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
  # libimgui.a uses stb_truetype and stb_rect_pack from libstb (as its pkg-config file says).
  target_link_libraries(skein_imgui INTERFACE ${IMGUI_LIBRARY} ${STB_LIBRARY} glfw PkgConfig::EPOXY
                        ${CMAKE_DL_LIBS})
  # Xlib and XInput 2 for the app's pointer events' own times and a pen's pressure
  # (app/x11_event_times.cpp); XTest for the tests that move the real pointer.
  find_package(X11 REQUIRED COMPONENTS Xi Xtst)
endif()
if(SKEIN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
