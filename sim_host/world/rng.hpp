#pragma once
#include <cstdint>
#include <random>

namespace sim {

// The one random source of the simulator. Every component that draws anything takes a reference
// to the same Rng, so one seed fixes a whole run (the barometer, added after the flights were
// fixed, draws from a stream of its own derived from the same seed: stream()). The distributions are written here rather than
// taken from <random>: std::normal_distribution and friends are implementation-defined, so the
// same seed could give different flights with another standard library.
class Rng {
public:
    explicit Rng(uint64_t seed) : engine_(seed) {}

    // The seed of a separate stream derived from the run's one seed (SplitMix64 of the pair): for
    // a model added later whose draws must leave the others' sequence as it was (the barometer).
    static uint64_t stream(uint64_t seed, uint64_t stream_id) {
        uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream_id + 1);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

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
