# The flight binary flying the simulated vehicle under QEMU (dronecourse-hil).
find_program(DC_QEMU_ARM_FLIGHT qemu-system-arm)
set(DC_MPS2_ELF ${PROJECT_SOURCE_DIR}/build/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
if(DC_QEMU_ARM_FLIGHT)
  add_test(NAME hil.flight.same_seed_same_traffic
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_same_seed.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} 1.5)
  set_tests_properties(hil.flight.same_seed_same_traffic PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
if(DC_QEMU_ARM_FLIGHT)
  # node-mavlink as the ground station of the ARM binary (the board's UART2 bridged to UDP by
  # --mavlink): heartbeat and streams, a parameter set, read back and refused, arm and take-off
  # acknowledged and flown.
  find_program(DC_NODE_HIL node)
  if(DC_NODE_HIL AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/node-mavlink)
    add_test(NAME hil.flight.mavlink
             COMMAND ${DC_NODE_HIL} ${CMAKE_CURRENT_SOURCE_DIR}/hil_mavlink_test.js $<TARGET_FILE:dronecourse-hil>
                     ${DC_MPS2_ELF})
    set_tests_properties(hil.flight.mavlink PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 300)
  else()
    dc_missing_tool_test(hil_mavlink "node and node_modules/node-mavlink (scripts/install-deps.sh)" hil)
  endif()
endif()
if(DC_QEMU_ARM_FLIGHT)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  # The ARM binary hovers (within the SITL's 0.2 m) and its trajectory matches the SITL's with the
  # same vehicle bus within 0.5 m.
  add_test(NAME hil.flight.hover_matches_sitl
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/hil_vs_sitl.py $<TARGET_FILE:dronecourse-hil>
                   $<TARGET_FILE:dronecourse-sitl> ${DC_MPS2_ELF} hover 0.5)
  set_tests_properties(hil.flight.hover_matches_sitl PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
if(DC_QEMU_ARM_FLIGHT)
  # A fault on the bus, flown by the ARM binary: the fix lost for good at 8 s of a hover; the
  # board's own failsafe descends and disarms it (outcome safe, judged from the truth).
  add_test(NAME hil.flight.fix_lost_failsafe
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_fault.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF})
  set_tests_properties(hil.flight.fix_lost_failsafe PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 600)
  # Parameters typed into the board's console take effect in flight: two waypoints instead of
  # three, the second moved; the referee reads them back from the board's `param show`.
  add_test(NAME hil.flight.waypoints_set_over_console
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_mission.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} waypoints
                   --expect "2/2 in order" --set TRJ_WP_COUNT=2 --set TRJ_WP2_X=10)
  set_tests_properties(hil.flight.waypoints_set_over_console PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
if(DC_QEMU_ARM_FLIGHT)
  # The whole course mission flown by the ARM binary (waypoints, sonar-only platform landing,
  # re-take-off, tracking, following and landing on the truck, the camera's detections arriving
  # over CAN) with the same trajectory as the SITL's on the same vehicle bus. Measured: every
  # phase succeeds, platform 0.022 m and cargo bed 0.310 m from their centres, trajectories
  # within 0.099 m of each other over 192 s (at an earlier stop). On the Ethernet CAN link about
  # 40 s of wall time, the SITL run included (10-11 min on the SLCAN link): the longest HIL flight.
  add_test(NAME hil.flight.full_mission_matches_sitl
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/hil_vs_sitl.py $<TARGET_FILE:dronecourse-hil>
                   $<TARGET_FILE:dronecourse-sitl> ${DC_MPS2_ELF} full 0.5)
  # COST: started first, so that the rest of the suite runs beside it.
  set_tests_properties(hil.flight.full_mission_matches_sitl PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 2700
                       COST 10000)
  # Longer tests (label "long", run by `scripts/test.sh --long`): each mission part on its own,
  # which the full mission above already contains.
  foreach(mission sonar_landing target_following)
    add_test(NAME hil.flight.${mission}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_mission.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} ${mission})
    set_tests_properties(hil.flight.${mission} PROPERTIES LABELS "hil;long" SKIP_RETURN_CODE 77 TIMEOUT 2400)
  endforeach()
endif()
# A bad --mavlink is refused (exit 2, naming what is wrong) before QEMU is started: no QEMU needed.
add_test(NAME hil.usage.mavlink_bad_port
         COMMAND ${PROJECT_SOURCE_DIR}/tests/sim/expect_exit.sh 2 "IPv4 address, port 1-65535" --
                 $<TARGET_FILE:dronecourse-hil> --firmware ${DC_MPS2_ELF} --mavlink udp:127.0.0.1:99999)
set_tests_properties(hil.usage.mavlink_bad_port PROPERTIES LABELS hil)
