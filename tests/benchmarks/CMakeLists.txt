# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)
add_executable(dactyl_runtime_benchmarks runtime_benchmarks.cpp)
target_link_libraries(dactyl_runtime_benchmarks PRIVATE dactyl_core
  dactyl_test_support benchmark::benchmark)
target_compile_definitions(dactyl_runtime_benchmarks PRIVATE
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A quick run in the test suite keeps the benchmark building and running;
# its numbers are read from a full run (docs/benchmarks.md), never asserted.
add_test(NAME runtime_benchmarks_smoke
  COMMAND dactyl_runtime_benchmarks --benchmark_min_time=0.001)

add_executable(dactyl_gl_benchmarks gl_benchmarks.cpp)
target_link_libraries(dactyl_gl_benchmarks PRIVATE dactyl_core dactyl_gl
  PkgConfig::EPOXY benchmark::benchmark)
target_compile_definitions(dactyl_gl_benchmarks PRIVATE
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME gl_benchmarks_smoke
  COMMAND dactyl_gl_benchmarks --benchmark_min_time=0.001)

# The collision benchmark compares with FCL, which nothing else uses.
find_package(fcl REQUIRED)
add_executable(dactyl_collision_benchmarks collision_benchmarks.cpp)
target_link_libraries(dactyl_collision_benchmarks PRIVATE dactyl_collision
  dactyl_test_support fcl
  benchmark::benchmark)
target_compile_definitions(dactyl_collision_benchmarks PRIVATE
  DACTYL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME collision_benchmarks_smoke
  COMMAND dactyl_collision_benchmarks --benchmark_min_time=0.001)
