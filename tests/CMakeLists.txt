# Every tests/test_*.c is one cmocka suite and one ctest test.  Suites link the
# static library so they can also reach the internal (rt__) functions.
find_path(CMOCKA_INCLUDE_DIR cmocka.h)
find_library(CMOCKA_LIBRARY cmocka)
if(NOT CMOCKA_INCLUDE_DIR OR NOT CMOCKA_LIBRARY)
  message(FATAL_ERROR "cmocka not found: apt-get install libcmocka-dev (or configure with -DRT_BUILD_TESTS=OFF)")
endif()

# test_threads (and the threaded parts of others) start their own threads.
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads)

file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${RT_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_sdl" AND NOT TARGET rtrace_sdl_static)
    continue()
  endif()
  if(name STREQUAL "test_threads" AND NOT Threads_FOUND)
    continue()
  endif()
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMOCKA_INCLUDE_DIR}
    ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET rtrace_sdl_static)
    target_link_libraries(${name} PRIVATE rtrace_sdl_static)
  endif()
  target_link_libraries(${name} PRIVATE rtrace_image_static rtrace_static ${CMOCKA_LIBRARY} m)
  if(Threads_FOUND)
    target_link_libraries(${name} PRIVATE Threads::Threads)
  endif()
  target_compile_definitions(${name} PRIVATE
    RT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RT_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# The README shows examples/minimal.c verbatim: keep the two in step.
add_test(NAME readme_shows_minimal_verbatim COMMAND ${CMAKE_COMMAND}
  -DREADME=${PROJECT_SOURCE_DIR}/README.md -DSOURCE=${PROJECT_SOURCE_DIR}/examples/minimal.c
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)

# The rt-render command line: outputs, options, exit codes.
if(TARGET rt-render)
  add_test(NAME rt_render_command COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_rt_render.sh
    $<TARGET_FILE:rt-render> ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR})
endif()
