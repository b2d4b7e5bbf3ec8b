#include "boards/common/semihosting.hpp"

#include <cstring>

namespace semihosting {
namespace {

constexpr uint32_t kSysOpen = 0x01;
constexpr uint32_t kSysClose = 0x02;
constexpr uint32_t kSysWrite = 0x05;

// r0 in: the operation, out: the result; r1: the parameter block, which the host reads (and the
// "memory" clobber makes the compiler store it first).
int32_t call(uint32_t op, const void* block) {
    int32_t result = 0;
    __asm__ volatile(
        "mov r0, %1\n"
        "mov r1, %2\n"
        "bkpt 0xAB\n"
        "mov %0, r0\n"
        : "=r"(result)
        : "r"(op), "r"(block)
        : "r0", "r1", "memory");
    return result;
}

}  // namespace

int32_t open(const char* path, uint32_t mode) {
    const uint32_t block[3] = {reinterpret_cast<uint32_t>(path), mode, static_cast<uint32_t>(std::strlen(path))};
    return call(kSysOpen, block);
}

bool write(int32_t handle, const void* data, size_t n) {
    const uint32_t block[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(data), static_cast<uint32_t>(n)};
    return call(kSysWrite, block) == 0;  // the bytes NOT written
}

bool close(int32_t handle) {
    const uint32_t block[1] = {static_cast<uint32_t>(handle)};
    return call(kSysClose, block) == 0;
}

}  // namespace semihosting
