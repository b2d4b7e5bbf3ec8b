# The flight binary flying the simulated vehicle under QEMU (dronecourse-hil).
find_program(DC_QEMU_ARM_FLIGHT qemu-system-arm)
set(DC_MPS2_ELF ${PROJECT_SOURCE_DIR}/build/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
if(DC_QEMU_ARM_FLIGHT)
  add_test(NAME hil.flight.same_seed_same_traffic
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_same_seed.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} 1.5)
  set_tests_properties(hil.flight.same_seed_same_traffic PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 300)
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
  # The ARM binary finds the platform with the sonar alone and lands on it (measured: 0.080 m from
  # the centre, 135 s simulated in about 7-15 min of wall time: the longest test of the suite).
  add_test(NAME hil.flight.sonar_landing
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_mission.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} sonar_landing)
  set_tests_properties(hil.flight.sonar_landing PROPERTIES LABELS "hil;long" SKIP_RETURN_CODE 77 TIMEOUT 2400)
endif()
