# Cross toolchain for the Cortex-M4F boards (GNU Arm Embedded, Debian's gcc-arm-none-eabi).
# Code generation flags live here so every target of a board build (hal, drivers, firmware,
# board) is compiled for the same ABI: hard-float FPv4-SP, Thumb-2.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy for board images")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size for the board size report")

# A bare-metal link needs a linker script and startup code, which try_compile does not have.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(DC_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# Sections per function/object so --gc-sections drops everything unused; no errno from maths
# (nothing reads it, and it keeps libm calls inline-able).
set(DC_COMMON_FLAGS "${DC_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-math-errno -fno-common")
set(CMAKE_C_FLAGS_INIT "${DC_COMMON_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${DC_CPU_FLAGS}")
# No exceptions, no RTTI, no thread-safe statics (one thread; avoids __cxa_guard_*), and no
# unwind tables, so nothing references the C++ personality routines.
set(CMAKE_CXX_FLAGS_INIT
    "${DC_COMMON_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-asynchronous-unwind-tables -fno-unwind-tables")
# newlib-nano, our own startup code (no crt0), and no libnosys: without it there is no _sbrk,
# so any use of malloc fails at link time instead of growing a heap.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${DC_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Eigen is header-only and architecture-independent: the host copy serves the cross build.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
