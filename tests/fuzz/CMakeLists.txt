# libFuzzer targets: a separate build, not part of the normal one (ctest
# never sees it).  Needs clang with libFuzzer (Debian: clang and
# libclang-rt-14-dev).  scripts/fuzz.sh configures, builds and runs it:
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_C_COMPILER=clang
#   cmake --build build/fuzz
#   build/fuzz/fuzz_shapes tests/fuzz/corpus/shapes
cmake_minimum_required(VERSION 3.16)
project(rt_fuzz LANGUAGES C)

# The library itself, instrumented for coverage-guided fuzzing and built
# with ASan + UBSan (RT_SANITIZE); no tests, examples or benchmarks.
set(RT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(RT_BUILD_EXAMPLES OFF CACHE BOOL "" FORCE)
set(RT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(RT_SANITIZE ON CACHE BOOL "" FORCE)
set(RT_WITH_PNG OFF CACHE BOOL "" FORCE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
add_compile_options(-fsanitize=fuzzer-no-link)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. rt)

set(RT_FUZZ_TARGETS fuzz_shapes)
if(TARGET rtrace_sdl_static AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_sdl.c)
  list(APPEND RT_FUZZ_TARGETS fuzz_sdl)
endif()
foreach(name ${RT_FUZZ_TARGETS})
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  if(name STREQUAL "fuzz_sdl")
    target_link_libraries(${name} PRIVATE rtrace_sdl_static)
  endif()
  target_link_libraries(${name} PRIVATE rtrace_static m)
endforeach()
