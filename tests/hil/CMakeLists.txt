# Board-image tests, run from the host build. The images come from the board presets in the
# same source tree (build/<board>/...), which the README's test command builds first; a test
# whose image is missing reports itself skipped and says how to build it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(DC_ARM_NM arm-none-eabi-nm)
find_program(DC_ARM_OBJDUMP arm-none-eabi-objdump)
find_program(DC_ARM_CXX arm-none-eabi-g++)
find_program(DC_QEMU_ARM qemu-system-arm)
set(DC_BOARD_BUILD_ROOT ${PROJECT_SOURCE_DIR}/build CACHE PATH "binary dirs of the board presets")

# Issue 6 budgets for the flight image: flash at most 256 KiB, static RAM (with stack) 64 KiB.
set(DC_IMAGE_FLASH_BUDGET_KIB 256)
set(DC_IMAGE_RAM_BUDGET_KIB 64)

if(DC_ARM_NM AND DC_ARM_OBJDUMP AND DC_ARM_CXX)
  add_test(NAME hil.image_check.self_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --self-test
                   --nm ${DC_ARM_NM} --objdump ${DC_ARM_OBJDUMP} --cxx ${DC_ARM_CXX})
  set_tests_properties(hil.image_check.self_test PROPERTIES LABELS hil)
  foreach(board mps2-an386 fmuv3)
    set(elf ${DC_BOARD_BUILD_ROOT}/${board}/boards/${board}/dronecourse-${board}.elf)
    add_test(NAME hil.image_check.${board}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py
                     --nm ${DC_ARM_NM} --objdump ${DC_ARM_OBJDUMP} --board ${board}
                     --max-flash-kib ${DC_IMAGE_FLASH_BUDGET_KIB} --max-ram-kib ${DC_IMAGE_RAM_BUDGET_KIB}
                     ${elf})
    set_tests_properties(hil.image_check.${board} PROPERTIES LABELS hil SKIP_RETURN_CODE 77)
  endforeach()
else()
  message(STATUS "tests/hil: arm-none-eabi binutils not found, image checks not added")
endif()

if(DC_QEMU_ARM)
  add_test(NAME hil.qemu_boot.mps2-an386
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/qemu_boot_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  # TIMEOUT is CTest's own hang guard above the script's per-step bounds.
  set_tests_properties(hil.qemu_boot.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)

  # The CAN test reads the board's SLCAN link with python-can: use an interpreter that has it
  # (Debian's python3-can lives in the system Python, which a pyenv or venv on PATH may hide).
  set(DC_HIL_CAN_PYTHON "")
  foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
    if(NOT DC_HIL_CAN_PYTHON AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import can, serial" RESULT_VARIABLE has_can OUTPUT_QUIET ERROR_QUIET)
      if(has_can EQUAL 0)
        set(DC_HIL_CAN_PYTHON ${candidate})
      endif()
    endif()
  endforeach()
  if(NOT DC_HIL_CAN_PYTHON)
    message(STATUS "tests/hil: no Python with python-can (python3-can); the QEMU CAN test will skip")
    set(DC_HIL_CAN_PYTHON ${Python3_EXECUTABLE})
  endif()
  add_test(NAME hil.qemu_can.mps2-an386
           COMMAND ${DC_HIL_CAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_can_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  set_tests_properties(hil.qemu_can.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME hil.qemu_lockstep.mps2-an386
           COMMAND ${DC_HIL_CAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_lockstep_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  set_tests_properties(hil.qemu_lockstep.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)
else()
  message(STATUS "tests/hil: qemu-system-arm not found, QEMU boot test not added")
endif()

dc_add_subdirectories()
