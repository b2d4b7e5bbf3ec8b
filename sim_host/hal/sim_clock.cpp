#include "sim_host/hal/sim_clock.hpp"

#include <chrono>

#if defined(__x86_64__)
#include <cpuid.h>
#include <x86intrin.h>
#endif

namespace simhal {
namespace {

uint64_t steady_ns() {
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
}

#if defined(__x86_64__)
// An invariant counter ticks at one rate in every power state and on every core (CPUID
// 0x80000007, EDX bit 8), so it measures time.
bool tsc_is_invariant() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (__get_cpuid(0x80000000u, &a, &b, &c, &d) == 0 || a < 0x80000007u) return false;
    if (__get_cpuid(0x80000007u, &a, &b, &c, &d) == 0) return false;
    return (d & (1u << 8)) != 0;
}
const bool kTscInvariant = tsc_is_invariant();
#endif

}  // namespace

// The scheduler reads this about nine times a tick. A steady_clock reading costs 43 ns on the
// project's host (the vDSO behind a hypervisor's clock), more than a small task; the CPU's
// time-stamp counter 17 ns. So the counter is read, scaled by its rate against steady_clock,
// measured from the first reading and taken again every 4096 readings (the scale's error is then
// the steady clock's over the whole span). Until a millisecond has passed, and where the counter
// is not invariant, steady_clock itself is returned. It never goes backwards.
uint64_t SimClock::profile_ns() const {
#if defined(__x86_64__)
    if (kTscInvariant) {
        const uint64_t tsc = __rdtsc();
        uint64_t ns = 0;
        if (ns_per_tick_ > 0 && (++readings_ & 4095u) != 0) {
            ns = base_ns_ + static_cast<uint64_t>(static_cast<double>(tsc - base_tsc_) * ns_per_tick_);
        } else {
            ns = steady_ns();
            if (base_tsc_ == 0) {
                base_tsc_ = tsc;
                base_ns_ = ns;
            } else if (ns - base_ns_ >= 1000000u && tsc > base_tsc_) {
                ns_per_tick_ = static_cast<double>(ns - base_ns_) / static_cast<double>(tsc - base_tsc_);
            }
        }
        if (ns < last_ns_) ns = last_ns_;
        last_ns_ = ns;
        return ns;
    }
#endif
    return steady_ns();
}

}  // namespace simhal
