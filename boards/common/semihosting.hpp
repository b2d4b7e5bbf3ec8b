#pragma once
#include <cstddef>
#include <cstdint>

// ARM semihosting ("Semihosting for AArch32 and AArch64", Arm IHI 0087): on M-profile a
// `BKPT 0xAB` with the operation in r0 and its parameter block in r1, carried out on the host
// by whatever debugs the core (QEMU with -semihosting-config enable=on,target=native). Each call
// is one trap, however many bytes it moves. A core with nothing attached halts or faults on
// it: only code that knows its host enabled semihosting may call these (see ulog_command.hpp).
namespace semihosting {

constexpr uint32_t kModeWriteBinary = 5;  // fopen's "wb" (the specification's mode table)

// A file of the host opened by name; -1 when the host refused it.
int32_t open(const char* path, uint32_t mode);
// True when all n bytes were written.
bool write(int32_t handle, const void* data, size_t n);
bool close(int32_t handle);

}  // namespace semihosting
