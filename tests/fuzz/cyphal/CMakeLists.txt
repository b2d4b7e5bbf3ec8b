# libFuzzer targets for the Cyphal receive path and dronecourse-can's file reader. libFuzzer
# needs clang; the project may be built with gcc, so the targets are compiled here by direct
# clang++ commands (with depfiles, so header edits rebuild them). A bounded run of each is a
# CTest test; files in regressions_*/ (inputs that once crashed) are replayed by another.
find_program(DC_CLANGXX NAMES clang++ clang++-14)
if(NOT DC_CLANGXX)
  message(STATUS "fuzz: clang++ not found; fuzz targets not built")
  return()
endif()
set(_probe_src ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.cpp)
file(WRITE ${_probe_src} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
execute_process(COMMAND ${DC_CLANGXX} -fsanitize=fuzzer,address ${_probe_src} -o ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe
                RESULT_VARIABLE _probe OUTPUT_QUIET ERROR_QUIET)
if(NOT _probe EQUAL 0)
  message(STATUS "fuzz: ${DC_CLANGXX} cannot link libFuzzer (install libclang-rt-dev); fuzz targets not built")
  return()
endif()

set(_root ${PROJECT_SOURCE_DIR})
set(_cyphal_sources
  ${_root}/drivers/cyphal/crc16.cpp ${_root}/drivers/cyphal/can_id.cpp ${_root}/drivers/cyphal/transfer.cpp
  ${_root}/drivers/cyphal/errors.cpp ${_root}/drivers/cyphal/rx_session.cpp ${_root}/drivers/cyphal/frame_parser.cpp
  ${_root}/drivers/cyphal/heartbeat.cpp ${_root}/drivers/cyphal/length_scalar.cpp ${_root}/drivers/cyphal/node.cpp)

# Each source is compiled once into its own object (instrumented for coverage, ASan and UBSan),
# shared by every target that uses it, and the objects are linked per target: ninja compiles
# them in parallel, where one clang++ command per target compiled the console target's hundred
# firmware sources in a row (two minutes on one core, the longest step of the host build). Line
# tables are all a sanitizer's report needs (file and line of each frame): full debug information
# made every object 16 % slower to compile.
set(_fuzz_flags -std=c++17 -gline-tables-only -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -DEIGEN_NO_MALLOC)
function(dc_fuzz_objects out_var)
  set(objects "")
  foreach(src ${ARGN})
    file(RELATIVE_PATH rel ${_root} ${src})
    set(obj ${CMAKE_CURRENT_BINARY_DIR}/objects/${rel}.o)
    get_property(made GLOBAL PROPERTY DC_FUZZ_OBJECTS)
    if(NOT obj IN_LIST made)
      get_filename_component(obj_dir ${obj} DIRECTORY)
      file(MAKE_DIRECTORY ${obj_dir})
      add_custom_command(
        OUTPUT ${obj}
        COMMAND ${DC_CLANGXX} ${_fuzz_flags} -fsanitize=fuzzer-no-link -I${_root} -isystem ${EIGEN3_INCLUDE_DIR}
                -MD -MF ${obj}.d -c ${src} -o ${obj}
        DEPENDS ${src}
        DEPFILE ${obj}.d
        COMMENT "clang++ (fuzz) ${rel}"
        VERBATIM)
      set_property(GLOBAL APPEND PROPERTY DC_FUZZ_OBJECTS ${obj})
    endif()
    list(APPEND objects ${obj})
  endforeach()
  set(${out_var} ${objects} PARENT_SCOPE)
endfunction()

function(dc_fuzz_target name)
  cmake_parse_arguments(F "" "SEEDS;REGRESSIONS" "SOURCES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  dc_fuzz_objects(objects ${F_SOURCES})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${DC_CLANGXX} ${_fuzz_flags} -fsanitize=fuzzer ${objects} -o ${out}
    DEPENDS ${objects}
    COMMENT "clang++ libFuzzer target ${name}"
    VERBATIM)
  add_custom_target(${name}_build ALL DEPENDS ${out})
  # New inputs go to a corpus in the build tree; the checked-in seeds are only read.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz_${name} COMMAND ${out} -seed=1 -runs=20000 -max_total_time=20 -rss_limit_mb=1024
                                     ${corpus} ${F_SEEDS})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  file(GLOB regressions ${F_REGRESSIONS}/*)
  list(FILTER regressions EXCLUDE REGEX "README")
  if(regressions)
    add_test(NAME fuzz_${name}_regressions COMMAND ${out} ${regressions})
    set_tests_properties(fuzz_${name}_regressions PROPERTIES LABELS fuzz)
  endif()
endfunction()

dc_fuzz_target(cyphal_rx
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cyphal_rx.cpp ${_cyphal_sources}
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds_rx
  REGRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/regressions_rx)

dc_fuzz_target(can_log
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_can_log.cpp ${_cyphal_sources}
          ${_root}/drivers/gimbal/gimbal_types.cpp
          ${_root}/sim_host/can_tool/can_log_reader.cpp ${_root}/sim_host/can_tool/transfer_decoder.cpp
          ${_root}/sim_host/can_tool/transfer_format.cpp ${_root}/sim_host/can_tool/capture_stats.cpp
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds_log
  REGRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/regressions_log)

# Targets beyond the CAN receive path (tests/fuzz/firmware/): SLCAN lines, parameter store
# images at boot, the Cyphal message decoders, the console on the whole flight application.
set(_fw ${_root}/tests/fuzz/firmware)
file(GLOB _core_sources ${_root}/firmware/core/*.cpp)
dc_fuzz_target(slcan
  SOURCES ${_fw}/fuzz_slcan.cpp ${_root}/drivers/slcan/slcan_codec.cpp
  SEEDS ${_fw}/seeds_slcan
  REGRESSIONS ${_fw}/regressions_slcan)
dc_fuzz_target(param_image
  SOURCES ${_fw}/fuzz_param_image.cpp ${_root}/boards/common/dual_sector_param_store.cpp ${_core_sources}
  SEEDS ${_fw}/seeds_param_image
  REGRESSIONS ${_fw}/regressions_param_image)
file(GLOB _type_sources ${_root}/drivers/cyphal_types/*.cpp)
dc_fuzz_target(cyphal_types
  SOURCES ${_fw}/fuzz_cyphal_types.cpp ${_type_sources} ${_root}/drivers/gimbal/gimbal_types.cpp
          ${_root}/drivers/cyphal/heartbeat.cpp ${_root}/drivers/cyphal/length_scalar.cpp
  SEEDS ${_fw}/seeds_cyphal_types
  REGRESSIONS ${_fw}/regressions_cyphal_types)
file(GLOB _mavlink_sources ${_root}/firmware/mavlink/*.cpp)
dc_fuzz_target(mavlink
  SOURCES ${_fw}/fuzz_mavlink.cpp ${_mavlink_sources}
  SEEDS ${_fw}/seeds_mavlink
  REGRESSIONS ${_fw}/regressions_mavlink)
file(GLOB_RECURSE _firmware_sources ${_root}/firmware/*.cpp)
dc_fuzz_target(console
  SOURCES ${_fw}/fuzz_console.cpp ${_firmware_sources}
  SEEDS ${_fw}/seeds_console
  REGRESSIONS ${_fw}/regressions_console)
