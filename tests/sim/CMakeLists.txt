# SITL scenarios: the dronecourse-sitl executable flown from CTest.
set(SITL $<TARGET_FILE:dronecourse-sitl>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)

# Bad command lines exit 2 with a message naming the offending word.
function(dc_sitl_usage_test name text)
  add_test(NAME sitl.usage.${name} COMMAND ${EXPECT} 2 "${text}" -- ${SITL} ${ARGN})
  set_tests_properties(sitl.usage.${name} PROPERTIES LABELS "sim;unit")
endfunction()
dc_sitl_usage_test(unknown_option "unknown option '--fly'" --fly)
dc_sitl_usage_test(unknown_mission "unknown mission 'moon'" --mission moon)
dc_sitl_usage_test(unknown_param "unknown parameter 'NOPE'" --set NOPE=1)
dc_sitl_usage_test(sim_param_range "SIM_MASS: 100 is outside" --set SIM_MASS=100)
dc_sitl_usage_test(fw_param_range "CAN_NODE_ID = 300 refused: outside [0 .. 127]" --set CAN_NODE_ID=300)
dc_sitl_usage_test(bad_seed "--seed takes a non-negative integer" --seed abc)
dc_sitl_usage_test(unwritable_log "cannot write log" --log /nonexistent/dir/x.csv --time-limit 1)
# --can socketcan:IFACE on an interface that is missing (or a kernel without CAN) says which.
add_test(NAME sitl.usage.socketcan_missing
         COMMAND ${EXPECT} 2 "socketcan:" -- ${SITL} --can socketcan:dcnosuch0 --time-limit 1)
set_tests_properties(sitl.usage.socketcan_missing PROPERTIES LABELS "sim;unit")
