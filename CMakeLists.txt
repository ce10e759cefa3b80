cmake_minimum_required(VERSION 3.16)
project(rtrace VERSION 0.1.0 DESCRIPTION "rt: an embeddable Whitted ray tracer of analytic shapes" LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(RT_BUILD_TESTS    "Build the cmocka test suite" ON)
option(RT_BUILD_EXAMPLES "Build the example programs" ON)
option(RT_BUILD_BENCH    "Build the benchmarks" ON)
option(RT_WERROR         "Treat warnings as errors" OFF)
option(RT_SANITIZE       "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RT_WITH_PNG       "Write PNG through libpng when it is found" ON)
option(RT_BUILD_SDL      "Build the scene-file library rtrace_sdl and rt-render" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# Warnings apply to everything this project compiles.
add_compile_options(-Wall -Wextra -Wpedantic)
if(RT_WERROR)
  add_compile_options(-Werror)
endif()
# Contraction (a·b + c fused into one fma where the target has one) can
# round two copies of one formula differently: the scalar hit routines and
# the vectorized packet filters that must agree with them bit for bit
# (src/core/vector.h).  Off for every compiler (gcc's ISO mode already is).
# errno from libm is never read: without it a square root is one
# instruction, which lets those loops vectorize (values are unchanged).
include(CheckCCompilerFlag)
check_c_compiler_flag(-ffp-contract=off RT_HAVE_FP_CONTRACT_OFF)
if(RT_HAVE_FP_CONTRACT_OFF)
  add_compile_options(-ffp-contract=off)
endif()
check_c_compiler_flag(-fno-math-errno RT_HAVE_NO_MATH_ERRNO)
if(RT_HAVE_NO_MATH_ERRNO)
  add_compile_options(-fno-math-errno)
endif()
if(RT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- generated version header ---------------------------------------------
set(RT_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
configure_file(include/rt/version.h.in ${RT_GENERATED_INCLUDE}/rt/version.h @ONLY)

find_library(RT_LIBM m)

# rt_add_library(NAME SOURCES... [LIBS ...]): one set of objects built into
# both a shared library NAME (lib<NAME>.so.MAJOR) and a static library
# NAME_static (lib<NAME>.a).  Only RT_API symbols are exported.
function(rt_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PUBLIC_LIBS" ${ARGN})
  add_library(${name}_objects OBJECT ${ARG_SOURCES})
  set_target_properties(${name}_objects PROPERTIES
    POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
  target_compile_definitions(${name}_objects PRIVATE RT_BUILDING_LIBRARY)
  target_include_directories(${name}_objects PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/include ${RT_GENERATED_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR}/src)
  foreach(lib ${ARG_LIBS})
    if(TARGET ${lib})
      target_include_directories(${name}_objects PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
    endif()
  endforeach()

  add_library(${name} SHARED $<TARGET_OBJECTS:${name}_objects>)
  add_library(${name}_static STATIC $<TARGET_OBJECTS:${name}_objects>)
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  set_target_properties(${name}_static PROPERTIES OUTPUT_NAME ${name})
  foreach(t ${name} ${name}_static)
    target_include_directories(${t} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<BUILD_INTERFACE:${RT_GENERATED_INCLUDE}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${t} PRIVATE ${ARG_LIBS})
  endforeach()
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS})
  target_link_libraries(${name}_static PUBLIC ${ARG_PUBLIC_LIBS})
  target_compile_definitions(${name}_static INTERFACE RT_STATIC_DEFINE)
  add_library(rtrace::${name} ALIAS ${name})
  add_library(rtrace::${name}_static ALIAS ${name}_static)
endfunction()

# ---- the core: pure C99, libm only ------------------------------------------
file(GLOB RT_CORE_SOURCES CONFIGURE_DEPENDS
  src/core/*.c src/math/*.c src/solve/*.c src/shapes/*.c src/scene/*.c
  src/shading/*.c src/render/*.c)
set(RT_MATH_LIB "")
if(RT_LIBM)
  set(RT_MATH_LIB ${RT_LIBM})
  set(RT_MATH_LIB m)
endif()
option(RT_WITH_THREADS "Render with POSIX threads (rt_render_options.threads)" ON)
if(RT_WITH_THREADS)
  set(THREADS_PREFER_PTHREAD_FLAG ON)
  find_package(Threads)
endif()
rt_add_library(rtrace SOURCES ${RT_CORE_SOURCES} PUBLIC_LIBS ${RT_MATH_LIB})
if(RT_WITH_THREADS AND Threads_FOUND)
  target_compile_definitions(rtrace_objects PRIVATE RT_HAVE_THREADS=1)
  target_link_libraries(rtrace PRIVATE Threads::Threads)
  # the static archive needs the thread library at the final link
  target_link_libraries(rtrace_static PUBLIC Threads::Threads)
endif()

# ---- image files: outside the core (file I/O, optional libpng) --------------
file(GLOB RT_IMAGE_SOURCES CONFIGURE_DEPENDS src/image/*.c)
set(RT_IMAGE_LIBS "")
if(RT_WITH_PNG)
  find_package(PNG QUIET)
endif()
if(PNG_FOUND)
  set(RT_IMAGE_LIBS PNG::PNG)
  set(RT_HAVE_PNG 1)
else()
  set(RT_HAVE_PNG 0)
  message(STATUS "libpng not found: rtrace_image writes PPM and PFM only (apt-get install libpng-dev)")
endif()
rt_add_library(rtrace_image SOURCES ${RT_IMAGE_SOURCES} LIBS ${RT_IMAGE_LIBS})
target_compile_definitions(rtrace_image_objects PRIVATE RT_HAVE_PNG=${RT_HAVE_PNG})
target_link_libraries(rtrace_image PUBLIC rtrace)
target_link_libraries(rtrace_image_static PUBLIC rtrace_static)
if(PNG_FOUND)
  # the static archive needs libpng at the final link
  target_link_libraries(rtrace_image_static PUBLIC $<BUILD_INTERFACE:PNG::PNG> $<INSTALL_INTERFACE:png>)
endif()

set(RT_INSTALL_TARGETS rtrace rtrace_static rtrace_image rtrace_image_static)

# ---- scene files: the POV-Ray SDL subset, outside the core (file I/O) -------
file(GLOB RT_SDL_SOURCES CONFIGURE_DEPENDS src/sdl/*.c)
if(RT_BUILD_SDL AND RT_SDL_SOURCES)
  rt_add_library(rtrace_sdl SOURCES ${RT_SDL_SOURCES})
  target_link_libraries(rtrace_sdl PUBLIC rtrace)
  target_link_libraries(rtrace_sdl_static PUBLIC rtrace_static)
  list(APPEND RT_INSTALL_TARGETS rtrace_sdl rtrace_sdl_static)
  set(RT_HAVE_SDL 1)
endif()

# ---- the rt-render command ---------------------------------------------------
file(GLOB RT_RENDER_SOURCES CONFIGURE_DEPENDS tools/rt-render/*.c)
if(RT_HAVE_SDL AND RT_RENDER_SOURCES)
  add_executable(rt-render ${RT_RENDER_SOURCES})
  target_link_libraries(rt-render PRIVATE rtrace_sdl_static rtrace_image_static rtrace_static)
  list(APPEND RT_INSTALL_TARGETS rt-render)
endif()

# ---- install: headers, the libraries, CMake package, pkg-config --------------
install(DIRECTORY include/rt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${RT_GENERATED_INCLUDE}/rt/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rt)
install(TARGETS ${RT_INSTALL_TARGETS} EXPORT rtraceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rtraceTargets NAMESPACE rtrace:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtrace)
configure_package_config_file(cmake/rtraceConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rtraceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtrace)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rtraceConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtraceConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/rtraceConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rtrace)
# pkg-config: relocatable (prefix found from the .pc file's own place, so
# `cmake --install --prefix DIR` works); absolute install dirs are kept as given.
file(RELATIVE_PATH RT_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" RT_PC_UP "${RT_PC_UP}")
set(RT_PC_PREFIX "\${pcfiledir}/${RT_PC_UP}")
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(RT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(RT_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  set(RT_PC_LIBDIR "\${exec_prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(RT_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(RT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(cmake/rtrace.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rtrace.pc @ONLY)
set(RT_IMAGE_PC_PRIVATE "")
if(PNG_FOUND)
  set(RT_IMAGE_PC_PRIVATE "-lpng")
endif()
configure_file(cmake/rtrace_image.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rtrace_image.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rtrace.pc ${CMAKE_CURRENT_BINARY_DIR}/rtrace_image.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- examples, tests, benchmarks --------------------------------------------
if(RT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
