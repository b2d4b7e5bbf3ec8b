# The capture writers and dronecourse-can checked against real tools (tshark, log2asc,
# python-can) on a capture of the simulated network.
add_executable(can_capture_gen capture_gen.cpp)
target_link_libraries(can_capture_gen PRIVATE dc_sim_can dc_sonar dc_gimbal)
dc_host_target(can_capture_gen)
# The oracle tests below (label unit) run the generator and the real dronecourse-can.
dc_unit_target(can_capture_gen dronecourse-can)

dc_add_test(can_tool_unit_tests SOURCES can_log_reader_test.cpp LIBS dc_can_tool_lib dc_sim_can)

# python-can is a Debian package: prefer the system interpreter over a pyenv shim that lacks it.
set(DC_PYTHON_WITH_CAN "")
foreach(candidate /usr/bin/python3 python3)
  find_program(_py NAMES ${candidate} NO_CACHE)
  if(_py AND NOT DC_PYTHON_WITH_CAN)
    execute_process(COMMAND ${_py} -c "import can" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
    if(_rc EQUAL 0)
      set(DC_PYTHON_WITH_CAN ${_py})
    endif()
  endif()
  unset(_py)
endforeach()
find_program(DC_PYTHON3 NAMES python3)
set(_py_for_tests ${DC_PYTHON3})
if(DC_PYTHON_WITH_CAN)
  set(_py_for_tests ${DC_PYTHON_WITH_CAN})
endif()

set(_cap ${CMAKE_CURRENT_BINARY_DIR}/capture)
add_test(NAME can_capture_generate COMMAND can_capture_gen ${_cap}.pcap ${_cap}.log ${_cap}.txt)
set_tests_properties(can_capture_generate PROPERTIES FIXTURES_SETUP can_capture LABELS unit)
foreach(check tshark log2asc python_can tool tool_errors)
  add_test(NAME can_oracle_${check}
           COMMAND ${_py_for_tests} ${CMAKE_CURRENT_SOURCE_DIR}/oracle_tools.py ${check}
                   ${_cap}.pcap ${_cap}.log ${_cap}.txt $<TARGET_FILE:dronecourse-can>)
  set_tests_properties(can_oracle_${check} PROPERTIES FIXTURES_REQUIRED can_capture SKIP_RETURN_CODE 77 LABELS unit)
endforeach()

# Live capture to standard output: the generator's pcap piped straight into `tshark -r -`.
find_program(DC_TSHARK tshark)
if(DC_TSHARK)
  add_test(NAME can_oracle_tshark_stdin
           COMMAND sh -c "'$<TARGET_FILE:can_capture_gen>' - /dev/null /dev/null | '${DC_TSHARK}' -r - -d can.subdissector=uavcan_can -Y 'uavcan_can.subject_id == 7509' -T fields -e uavcan_can.src_addr 2>/dev/null | sort -n | uniq -c | tr -s ' \\n' ' '")
  # Four heartbeats (0..3 s) from each of the nodes 1, 20 and 21.
  set_tests_properties(can_oracle_tshark_stdin PROPERTIES PASS_REGULAR_EXPRESSION " 4 1 4 20 4 21 " LABELS unit)
else()
  dc_missing_tool_test(tshark "tshark not found: the live-capture oracle not run (Debian: tshark)" unit)
endif()
