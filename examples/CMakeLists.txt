# The examples are ordinary user programs: they include only <rt/...> headers
# and link the shared libraries like any program would.
cmake_minimum_required(VERSION 3.16)
if(NOT TARGET rtrace)
  # Built on its own against an installed rt: cmake -S examples -B build-ex
  project(rt_examples LANGUAGES C)
  set(CMAKE_C_STANDARD 99)
  find_package(rtrace REQUIRED)
endif()
file(GLOB RT_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src ${RT_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rtrace::rtrace_image rtrace::rtrace)
endforeach()
