# Benchmarks: built with RT_BUILD_BENCH (CI builds them, never runs them).
# bench/run.sh is the one documented command that runs them against
# POV-Ray 3.7 and Embree 3 (see docs/performance.md).  Neither peer is needed
# to configure or build: the Embree program is built only when Embree 3 is
# found.
find_package(Threads REQUIRED)

add_executable(bench_spheres spheres.c)
target_link_libraries(bench_spheres PRIVATE rtrace_image_static rtrace_static Threads::Threads m)

# the speed-against-error report (run by bench/accuracy.sh, which builds it
# its own way at -O2; built here too so that CI compiles it)
add_executable(bench_accuracy accuracy/accuracy.c accuracy/methods.c accuracy/plot.c)
target_include_directories(bench_accuracy PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_accuracy PRIVATE rtrace_image_static rtrace_static m)

find_package(embree 3 QUIET)
if(embree_FOUND)
  add_executable(bench_embree_spheres embree_spheres.c)
  target_link_libraries(bench_embree_spheres PRIVATE embree Threads::Threads m)
  message(STATUS "bench: Embree ${embree_VERSION} found, building bench_embree_spheres")
else()
  message(STATUS "bench: Embree 3 not found, bench_embree_spheres not built (apt-get install libembree-dev)")
endif()
