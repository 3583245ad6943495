# Tests mirror the source tree: tests/<area>/test_<thing>.cpp.
include(GoogleTest)

# skein_add_test(<name> SOURCES <files...> [LIBS <libs...>] [LABELS <labels...>])
function(skein_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${SKEIN_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE skein_core GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SKEIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SKEIN_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    SKEIN_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test_output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(geometry)
add_subdirectory(view)
add_subdirectory(mesh)
add_subdirectory(scene)
add_subdirectory(document)
add_subdirectory(session)
add_subdirectory(tools)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(cli)
if(SKEIN_BUILD_APP)
  add_subdirectory(app)
endif()
