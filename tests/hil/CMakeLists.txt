# Board-image tests, run from the host build. The images come from the board presets in the
# same source tree (build/<board>/...), which the README's test command builds first; a test
# whose image is missing reports itself skipped and says how to build it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(DC_ARM_NM arm-none-eabi-nm)
find_program(DC_ARM_OBJDUMP arm-none-eabi-objdump)
find_program(DC_ARM_CXX arm-none-eabi-g++)
find_program(DC_ARM_OBJCOPY arm-none-eabi-objcopy)
find_program(DC_QEMU_ARM qemu-system-arm)
set(DC_BOARD_BUILD_ROOT ${PROJECT_SOURCE_DIR}/build CACHE PATH "binary dirs of the board presets")

# Issue 6 budgets for the flight image: flash at most 256 KiB, static RAM (with stack) 64 KiB.
set(DC_IMAGE_FLASH_BUDGET_KIB 256)
set(DC_IMAGE_RAM_BUDGET_KIB 64)

# Vector table entries to check, as exception numbers (16 + IRQ): SysTick is 15; MPS2 AN386
# (application note, QEMU's mps2.c): UART0 RX/TX IRQ 0/1, UART1 RX/TX 2/3, UART2 RX/TX 4/5, the
# LAN9118 Ethernet IRQ 13;
# STM32F427 (RM0090 table 62): CAN1 TX 19, RX0 20, SCE 22, USART2 38, UART7 82.
set(DC_VECTORS_mps2-an386 15=board_systick_handler 16=board_uart0_rx_handler 17=board_uart0_tx_handler
    18=board_uart1_rx_handler 19=board_uart1_tx_handler 20=board_uart2_rx_handler 21=board_uart2_tx_handler
    29=board_ethernet_handler)
set(DC_VECTORS_fmuv3 15=board_systick_handler 35=board_can1_tx_handler 36=board_can1_rx0_handler
    38=board_can1_sce_handler 54=board_usart2_handler 98=board_uart7_handler)

if(DC_ARM_NM AND DC_ARM_OBJDUMP AND DC_ARM_CXX AND DC_ARM_OBJCOPY)
  add_test(NAME hil.image_check.self_test
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --self-test
                   --nm ${DC_ARM_NM} --objdump ${DC_ARM_OBJDUMP} --cxx ${DC_ARM_CXX})
  set_tests_properties(hil.image_check.self_test PROPERTIES LABELS hil)
  foreach(board mps2-an386 fmuv3)
    set(elf ${DC_BOARD_BUILD_ROOT}/${board}/boards/${board}/dronecourse-${board}.elf)
    set(vector_args "")
    foreach(v ${DC_VECTORS_${board}})
      list(APPEND vector_args --vector ${v})
    endforeach()
    add_test(NAME hil.image_check.${board}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py
                     --nm ${DC_ARM_NM} --objdump ${DC_ARM_OBJDUMP} --objcopy ${DC_ARM_OBJCOPY} --board ${board}
                     ${vector_args}
                     --max-flash-kib ${DC_IMAGE_FLASH_BUDGET_KIB} --max-ram-kib ${DC_IMAGE_RAM_BUDGET_KIB}
                     ${elf})
    set_tests_properties(hil.image_check.${board} PROPERTIES LABELS hil SKIP_RETURN_CODE 77)
  endforeach()
else()
  message(STATUS "tests/hil: arm-none-eabi binutils not found, image checks not added")
  dc_missing_tool_test(arm_binutils "arm-none-eabi binutils not found: board image checks not run (Debian: binutils-arm-none-eabi)" hil)
endif()

if(DC_QEMU_ARM)
  add_test(NAME hil.qemu_boot.mps2-an386
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/qemu_boot_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  # TIMEOUT is CTest's own hang guard above the script's per-step bounds.
  set_tests_properties(hil.qemu_boot.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)
  # `hang` in the console: the CMSDK watchdog resets the board, which comes back disarmed.
  add_test(NAME hil.qemu_watchdog.mps2-an386
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/qemu_watchdog_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  set_tests_properties(hil.qemu_watchdog.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)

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
  # CAN_LINK 1: the CAN bus in Ethernet packets on the LAN9118 (packets built and read in Python).
  add_test(NAME hil.qemu_ethernet.mps2-an386
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/qemu_ethernet_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  set_tests_properties(hil.qemu_ethernet.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)
  # The `ulog` command (semihosting): only in lockstep, its refusals, a log's bytes and writes.
  add_test(NAME hil.qemu_ulog_command.mps2-an386
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/qemu_ulog_command_test.py --qemu ${DC_QEMU_ARM}
                   ${DC_BOARD_BUILD_ROOT}/mps2-an386/boards/mps2-an386/dronecourse-mps2-an386.elf)
  set_tests_properties(hil.qemu_ulog_command.mps2-an386 PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 120)
else()
  message(STATUS "tests/hil: qemu-system-arm not found, QEMU boot test not added")
  dc_missing_tool_test(qemu_system_arm "qemu-system-arm not found: QEMU board and HIL tests not run (Debian: qemu-system-arm)" hil)
endif()

dc_add_subdirectories()
