#pragma once
#include <cstdint>
#include <random>

namespace sim {

// The one random source of the simulator. Every component that draws anything takes a reference
// to the same Rng, so one seed fixes a whole run. The distributions are written here rather than
// taken from <random>: std::normal_distribution and friends are implementation-defined, so the
// same seed could give different flights with another standard library.
class Rng {
public:
    explicit Rng(uint64_t seed) : engine_(seed) {}

    // Uniform on [0, 1), from the top 53 bits of one engine draw (exactly representable doubles).
    double uniform01();
    // Uniform on [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    // Standard normal by the Box-Muller transform; the second value of each pair is kept for the
    // next call, so draws come in a fixed, platform-independent order.
    double gaussian();
    double gaussian(double mean, double stddev) { return mean + stddev * gaussian(); }

    // Raw engine output, for components that need integers.
    uint64_t next_u64() { return engine_(); }

private:
    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool has_spare_ = false;
};

}  // namespace sim
