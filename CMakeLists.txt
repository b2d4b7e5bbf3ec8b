cmake_minimum_required(VERSION 3.22)
project(dronecourse VERSION 0.1.0 LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# DC_BOARD names the folder under boards/ for cross builds; empty on the host.
set(DC_BOARD "" CACHE STRING "board folder under boards/ (cross builds only)")
option(DC_SANITIZE "build host targets with AddressSanitizer and UBSan" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(DC_SANITIZE)
  # vptr checks need RTTI, which firmware targets are built without.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation of the SITL, in optimised host builds (not the sanitizer's, not a
# board's): every static library's objects carry GCC's intermediate code besides their machine
# code (fat objects, so the tests link the machine code as before: -fno-lto below), and the SITL's link optimises
# across all of them (the full mission: 5 % fewer instructions, 0.94x CPU, the flight the same).
option(DC_SITL_LTO "link the SITL with link-time optimisation (optimised host builds)" ON)
set(DC_SITL_LTO_ACTIVE OFF)
if(DC_SITL_LTO AND NOT CMAKE_CROSSCOMPILING AND NOT DC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
  set(DC_SITL_LTO_ACTIVE ON)
  # GCC links fat objects with link-time optimisation unless told not to, whatever the link's own
  # flags: without this every test and tool linking the firmware ran the whole LTO (10 s of CPU
  # for each of the largest test executables, 0.3 s without). A target with DC_LTO_LINK set (the
  # SITL) is left out: -fno-lto anywhere on a link line wins over -flto.
  add_link_options("$<$<NOT:$<BOOL:$<TARGET_PROPERTY:DC_LTO_LINK>>>:-fno-lto>")
endif()
function(dc_lto_objects target)
  get_target_property(type ${target} TYPE)
  if(DC_SITL_LTO_ACTIVE AND type STREQUAL "STATIC_LIBRARY")
    target_compile_options(${target} PRIVATE -flto=auto -ffat-lto-objects)
  endif()
endfunction()

# Firmware-side discipline: warnings are errors, no exceptions or RTTI, Eigen never allocates.
# Applied to everything under hal/, drivers/ and firmware/, on the host as on boards, so the rules
# are checked by every build and not only by the cross compiler.
function(dc_firmware_target target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wcast-align
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  target_compile_definitions(${target} PUBLIC EIGEN_NO_MALLOC)
  dc_lto_objects(${target})
endfunction()

# Host-side targets (simulator, tools, tests) may use the standard library freely but still build
# warning-free.
function(dc_host_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  dc_lto_objects(${target})
endfunction()

# Adds every immediate subfolder of the current folder that has a CMakeLists.txt, so a new
# driver, module or test folder needs no edit of a shared list.
function(dc_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

add_subdirectory(hal)
add_subdirectory(firmware)
add_subdirectory(drivers)
add_subdirectory(boards/common/network)

if(CMAKE_CROSSCOMPILING)
  if(NOT DC_BOARD)
    message(FATAL_ERROR "cross build without DC_BOARD: use a board preset (see CMakePresets.json)")
  endif()
  add_subdirectory(boards/${DC_BOARD})
else()
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # dc_unit_target(TARGET...): what the tests labelled `unit` run, built together by the
  # `unit-tests` target (the sanitizer build builds only that: it runs only those tests).
  function(dc_unit_target)
    set_property(GLOBAL APPEND PROPERTY DC_UNIT_TARGETS ${ARGN})
  endfunction()
  # One GoogleTest executable per call; each TEST becomes its own CTest entry. Its sources are
  # compiled as one translation unit (a unity build), so GoogleTest's and Eigen's headers are
  # parsed once per executable instead of once per file: the largest share of the suite's build.
  # GoogleTest's header precompiled once for every test executable (parsing it was a second of
  # CPU in each of the 45 unity units, in each build that compiles them). The consumers' flags
  # are the owner's (dc_add_test below); the definitions they differ in (EIGEN_NO_MALLOC) are
  # ones GoogleTest never reads, so GCC takes the header as valid for every one of them.
  add_library(dc_gtest_pch OBJECT tests/pch/gtest_pch.cpp)
  target_link_libraries(dc_gtest_pch PRIVATE GTest::gtest)
  target_compile_options(dc_gtest_pch PRIVATE -Wall -Wextra -Werror -Wno-subobject-linkage)
  target_precompile_headers(dc_gtest_pch PRIVATE <gtest/gtest.h>)
  function(dc_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    dc_host_target(${name})
    # A fixture in a file's anonymous namespace is right in a test file; GCC warns about it only
    # because the unity build includes that file into another.
    target_compile_options(${name} PRIVATE -Wno-subobject-linkage)
    target_precompile_headers(${name} REUSE_FROM dc_gtest_pch)
    dc_unit_target(${name})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit)
  endfunction()
  add_subdirectory(sim_host)
  add_subdirectory(tests)
  get_property(dc_unit_targets GLOBAL PROPERTY DC_UNIT_TARGETS)
  add_custom_target(unit-tests DEPENDS ${dc_unit_targets})
endif()
