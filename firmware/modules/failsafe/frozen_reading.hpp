#pragma once
#include <cstdint>
#include <cstring>

namespace failsafe {

// A sensor that keeps sending one value: a real echo carries noise, so the same reading to the
// bit, sample after sample, is a sensor stuck (a frozen driver, a wedged transducer), not the
// ground. It is stuck once the run of identical readings has lasted max_s, or sooner once the
// vehicle's height has changed by max_climb_m during it (the range must have changed too).
// Readings outside the sensor's range (valid false) break no run and start none: "no echo"
// may be one fixed value. Pure logic, so it is tested on scenes.
class FrozenReading {
public:
    struct Config {
        float max_s = 3.f;         // FS_SON_STUCK; 0: not watched
        float max_climb_m = 0.3f;  // FS_SON_STK_DZ
        uint8_t min_samples = 3;   // the height rule needs a run at least this long
    };

    void configure(const Config& config) { config_ = config; }

    // One new sample: its time, its value, whether it is a real reading, and the vehicle's
    // height (up, any datum) at that time.
    void add(uint64_t t_us, float value, bool valid, float height_m) {
        if (!valid) return;
        if (count_ > 0 && same_bits(value, value_)) {
            if (count_ < 255) ++count_;
            last_us_ = t_us;
            climb_m_ = height_m - height0_m_;
            return;
        }
        value_ = value;
        count_ = 1;
        since_us_ = last_us_ = t_us;
        height0_m_ = height_m;
        climb_m_ = 0.f;
    }

    // Whether the run of identical readings is a stuck sensor, as of its newest sample.
    bool stuck() const {
        if (config_.max_s <= 0.f || count_ < 2) return false;
        if (run_s() >= config_.max_s) return true;
        const float climb = climb_m_ < 0.f ? -climb_m_ : climb_m_;
        return count_ >= config_.min_samples && climb >= config_.max_climb_m;
    }

    // The identical run's length so far (seconds between its first and newest sample).
    float run_s() const { return count_ < 2 ? 0.f : static_cast<float>(last_us_ - since_us_) * 1e-6f; }

private:
    static uint32_t bits(float v) {
        uint32_t b = 0;
        std::memcpy(&b, &v, sizeof b);
        return b;
    }
    static bool same_bits(float a, float b) { return bits(a) == bits(b); }

    Config config_;
    float value_ = 0.f;
    uint8_t count_ = 0;
    uint64_t since_us_ = 0;
    uint64_t last_us_ = 0;
    float height0_m_ = 0.f;
    float climb_m_ = 0.f;
};

}  // namespace failsafe
