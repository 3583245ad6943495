# The benchmarks behind `skein bench` (Google Benchmark), linked into the skein executable.
# In unity batches (src/CMakeLists.txt).
skein_unity_sources(sources skein_bench bench_runner.cpp bare_embree.cpp tool_benchmarks.cpp
  curve_bench.cpp methods3d_bench.cpp skippy_bench.cpp shell_inference_bench.cpp shell_bench.cpp
  ratio_gate.cpp frame_bench.cpp engine_stroke_bench.cpp)
add_library(skein_bench STATIC ${sources})
target_compile_options(skein_bench PRIVATE ${SKEIN_WARNINGS})
target_include_directories(skein_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skein_bench PUBLIC skein_core benchmark::benchmark PRIVATE embree
                      skein_render Threads::Threads)

# The curve and 3D-method benchmarks alone, without the benchmark meshes (skein_bench's objects,
# not compiled again).
add_executable(skein_curve_bench curve_bench_main.cpp)
target_compile_options(skein_curve_bench PRIVATE ${SKEIN_WARNINGS})
target_link_libraries(skein_curve_bench PRIVATE skein_bench Threads::Threads)

# The whole-stroke tool benchmarks alone, without the benchmark meshes.
add_executable(skein_stroke_bench stroke_bench_main.cpp)
target_compile_options(skein_stroke_bench PRIVATE ${SKEIN_WARNINGS})
target_link_libraries(skein_stroke_bench PRIVATE skein_bench Threads::Threads)

# The exporters alone: STEP patch interpolation and curve fitting, GLB and PLY of a large mesh.
add_executable(skein_export_bench export_bench_main.cpp)
target_compile_options(skein_export_bench PRIVATE ${SKEIN_WARNINGS})
target_link_libraries(skein_export_bench PRIVATE skein_core benchmark::benchmark Threads::Threads)
