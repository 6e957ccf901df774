# Benchmarks print figures; they are not tests. Run: build/bench/render_benchmark --help
add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE orator_pipeline CLI11::CLI11)
target_compile_definitions(render_benchmark PRIVATE ORATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Noise per second against Blender Cycles (issue 15): build/bench/equal_error_benchmark --help
add_executable(equal_error_benchmark equal_error_benchmark.cpp)
target_link_libraries(equal_error_benchmark PRIVATE orator_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
target_compile_definitions(equal_error_benchmark PRIVATE ORATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The renderer tests' scene builders and the Blender lookup, shared rather than copied.
target_include_directories(equal_error_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The procedural character textures (issue 16): build/bench/texture_benchmark --help
add_executable(texture_benchmark texture_benchmark.cpp)
target_link_libraries(texture_benchmark PRIVATE orator_pipeline CLI11::CLI11)
