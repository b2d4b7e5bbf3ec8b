// The C/C++ runtime pieces a heap-free, exception-free image still references, defined here so
// that nothing from libstdc++ or newlib that allocates or unwinds is pulled in.
#include <cstddef>

#include "boards/common/startup.hpp"

extern "C" {

// A pure virtual call can only be a bug; libsupc++'s version would drag in std::terminate and
// the unwinder.
void __cxa_pure_virtual() { boards::panic("pure virtual call"); }

// Static objects are never destroyed (the image never exits), so destructor registration is a
// no-op instead of newlib's atexit table.
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }

// assert() in newlib prints through fiprintf, which allocates; report through the panic path.
void __assert_func(const char* file, int, const char*, const char* expression) {
    boards::panic_write("assertion failed: ");
    boards::panic_write(expression);
    boards::panic_write(" in ");
    boards::panic(file);
}

void abort() { boards::panic("abort"); }
}

// Deleting destructors. Every class with a virtual destructor (all hal interfaces) gets a
// "deleting" variant in its vtable that calls operator delete, even though nothing here is ever
// heap-allocated or deleted. Defining operator delete as a trap keeps libstdc++'s version, which
// calls free(), out of the image; the symbol check accepts only this tiny trap. There is no
// operator new at all, so any heap allocation fails to link.
void operator delete(void*) noexcept { boards::panic("operator delete called"); }
void operator delete(void*, std::size_t) noexcept { boards::panic("operator delete called"); }
