# The flight binary flying the simulated vehicle under QEMU (dronecourse-hil).
find_program(DC_QEMU_ARM_FLIGHT qemu-system-arm)
set(DC_MPS2_ELF ${PROJECT_SOURCE_DIR}/build/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
if(DC_QEMU_ARM_FLIGHT)
  add_test(NAME hil.flight.same_seed_same_traffic
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_same_seed.sh $<TARGET_FILE:dronecourse-hil> ${DC_MPS2_ELF} 1.5)
  set_tests_properties(hil.flight.same_seed_same_traffic PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
