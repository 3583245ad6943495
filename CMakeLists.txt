cmake_minimum_required(VERSION 3.25)
project(Skein VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SKEIN_BUILD_APP "Build the GLFW + ImGui desktop app into the skein executable" ON)
option(SKEIN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKEIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKEIN_WERROR "Treat compiler warnings in Skein's own targets as errors (CI turns it on)" OFF)
option(SKEIN_CCACHE "Compile through ccache when it is installed (cache in ~/.cache/ccache)" ON)

option(SKEIN_LLD "Link with lld when it is installed (links in a fraction of ld.bfd's time)" ON)
if(SKEIN_LLD)
  find_program(SKEIN_LLD_PROGRAM ld.lld)
  if(SKEIN_LLD_PROGRAM)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

if(SKEIN_CCACHE)
  find_program(SKEIN_CCACHE_PROGRAM ccache)
  if(SKEIN_CCACHE_PROGRAM)
    # CCACHE_BASEDIR and CCACHE_NOHASHDIR: paths under the checkout are hashed relative to it, so
    # a fresh clone in another folder (as CI makes) hits the objects of the last one. Nothing
    # compiled may carry the checkout's absolute path in its flags (tests/support/test_paths.h).
    set(SKEIN_CCACHE_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
        CCACHE_MAXSIZE=12G ${SKEIN_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${SKEIN_CCACHE_LAUNCHER})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SKEIN_CCACHE_LAUNCHER})
  endif()
endif()

if(SKEIN_SANITIZE)
  # -O1 keeps the checks and the stack traces, and runs the Eigen-heavy fitting tests several
  # times faster than -O0 does. -g1 (line tables only, after the Debug build's -g) still gives
  # sanitizer reports their files and lines, and compiles a third faster than full -g.
  # GCC 12 with the sanitizers at -O1 reports -Wmaybe-uninitialized inside libstdc++'s
  # std::regex and std::function (false positives); the release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1
                      -g1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/dependencies.cmake)
include(cmake/unity.cmake)

# Skein's own targets compile with these, PRIVATE (not passed on to targets that link them).
set(SKEIN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(SKEIN_WERROR)
  list(APPEND SKEIN_WARNINGS -Werror)
endif()

add_subdirectory(src)
add_subdirectory(bench)
if(SKEIN_BUILD_APP)
  add_subdirectory(app)
endif()
add_subdirectory(cli)

if(SKEIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY data/ DESTINATION share/skein)
