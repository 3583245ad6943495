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

if(SKEIN_SANITIZE)
  # -O1 keeps the checks and the stack traces, and runs the Eigen-heavy fitting tests several
  # times faster than -O0 does.
  # GCC 12 with the sanitizers at -O1 reports -Wmaybe-uninitialized inside libstdc++'s
  # std::regex and std::function (false positives); the release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/dependencies.cmake)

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
