# The SITL's MAVLink link judged by node-mavlink as the ground station (tests/sim/mavlink/gcs.js).
find_program(DC_NODE node)
if(NOT DC_NODE OR NOT EXISTS ${PROJECT_SOURCE_DIR}/node_modules/node-mavlink)
  dc_missing_tool_test(sitl_mavlink "node and node_modules/node-mavlink (scripts/install-deps.sh)" sim)
  return()
endif()
function(dc_sitl_mavlink_test name script)
  add_test(NAME sitl.mavlink.${name}
           COMMAND ${DC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:dronecourse-sitl> ${ARGN})
  set_tests_properties(sitl.mavlink.${name} PROPERTIES LABELS sim TIMEOUT 120)
endfunction()
dc_sitl_mavlink_test(streams sitl_streams_test.js)
dc_sitl_mavlink_test(params_commands sitl_params_commands_test.js)
dc_sitl_mavlink_test(mission sitl_mission_test.js)
dc_sitl_mavlink_test(signing sitl_signing_test.js)
# Bad --mavlink arguments exit 2 naming what is wrong.
dc_sitl_usage_test(mavlink_not_udp "--mavlink takes udp:HOST:PORT or off, not 'tcp:1.2.3.4:5'" --mavlink tcp:1.2.3.4:5)
dc_sitl_usage_test(mavlink_bad_port "IPv4 address, port 1-65535" --mavlink udp:127.0.0.1:99999 --time-limit 1)
dc_sitl_usage_test(mavlink_batch "--batch cannot be combined with --mavlink" --batch 2 --mavlink udp:127.0.0.1:14550)
