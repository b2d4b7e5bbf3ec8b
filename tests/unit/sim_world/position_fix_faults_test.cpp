// Position fix faults: lost, degraded and jump, each against what its parameters say.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim_host/world/position_fix_model.hpp"

namespace {

using sim::Vec3;

struct Delivered {
    uint64_t at_us;
    hal::PositionFixSample fix;
};

// Steps the model every 2 ms to end_s with a fixed truth, collecting what it delivers.
std::vector<Delivered> fly_fix(const sim::PositionFixConfig& c, double end_s, uint64_t seed = 1) {
    sim::Rng rng(seed);
    sim::PositionFixModel model(c, rng);
    std::vector<Delivered> out;
    hal::PositionFixSample s;
    for (uint64_t now = 2000; now <= static_cast<uint64_t>(end_s * 1e6); now += 2000)
        if (model.step(now, Vec3(10, 20, -5), Vec3(1, 0, 0), s)) out.push_back({now, s});
    return out;
}

sim::PositionFixConfig quiet_fix() {
    sim::PositionFixConfig c;
    c.position_noise_m = c.velocity_noise_m_s = 0.0;
    return c;  // 10 Hz, 0.1 s delay
}

// Window [1.05, 3.05) s: the fixes due at 1.1 .. 3.0 s (measured 1.0 .. 2.9 s), twenty, never arrive.
TEST(SimPositionFixFaults, LostDeliversNothingInTheWindowAndResumesAfter) {
    sim::PositionFixConfig c = quiet_fix();
    c.faults.lost = {1.05, 2.0};
    const auto got = fly_fix(c, 5.0);
    const auto all = fly_fix(quiet_fix(), 5.0);
    size_t before = 0, after = 0;
    for (const Delivered& d : got) {
        EXPECT_FALSE(d.at_us >= 1050000 && d.at_us < 3050000) << d.at_us;
        before += d.at_us < 1050000 ? 1 : 0;
        after += d.at_us >= 3050000 ? 1 : 0;
    }
    EXPECT_EQ(all.size() - got.size(), 20u);
    EXPECT_GT(before, 0u);
    EXPECT_GT(after, 0u);
    // The first after the window is the one due at 3.1 s, measured 0.1 s before.
    for (const Delivered& d : got)
        if (d.at_us >= 3050000) {
            EXPECT_EQ(d.at_us, 3100000u);
            break;
        }
}

// The fixes measured in the window carry the offset exactly; the others the truth.
TEST(SimPositionFixFaults, JumpOffsetsByTheParameterFromItsStart) {
    sim::PositionFixConfig c = quiet_fix();
    c.faults.jump = {2.05, 1.0};
    c.faults.jump_north_m = 5.0;
    c.faults.jump_east_m = -3.0;
    int jumped = 0;
    for (const Delivered& d : fly_fix(c, 5.0)) {
        const double measured_s = static_cast<double>(d.fix.timestamp_us) * 1e-6;
        const bool in = measured_s >= 2.05 && measured_s < 3.05;
        EXPECT_FLOAT_EQ(d.fix.position_m[0], in ? 15.0f : 10.0f) << measured_s;
        EXPECT_FLOAT_EQ(d.fix.position_m[1], in ? 17.0f : 20.0f) << measured_s;
        EXPECT_FLOAT_EQ(d.fix.position_m[2], -5.0f);
        EXPECT_FLOAT_EQ(d.fix.velocity_m_s[0], 1.0f);
        jumped += in ? 1 : 0;
    }
    EXPECT_EQ(jumped, 10);  // measured at 2.1 .. 3.0 s
}

// Noise 0.1 m times 5 in the window: the sample standard deviation of 3 x 2000 draws is within
// 5 % of 0.5 m (its own scatter is 1 / sqrt(2 n) = 0.9 %), and 0.1 m outside.
TEST(SimPositionFixFaults, DegradedMultipliesTheNoiseButNotTheReportedStd) {
    sim::PositionFixConfig c;
    c.position_noise_m = 0.1;
    c.faults.degraded = {100.05, 200.0};
    c.faults.degraded_factor = 5.0;
    const Vec3 truth(10, 20, -5);
    double sq_in = 0, sq_out = 0;
    long n_in = 0, n_out = 0;
    for (const Delivered& d : fly_fix(c, 400.0)) {
        const double measured_s = static_cast<double>(d.fix.timestamp_us) * 1e-6;
        const bool in = measured_s >= 100.05 && measured_s < 300.05;
        for (int i = 0; i < 3; ++i) {
            const double e = d.fix.position_m[i] - truth[i];
            (in ? sq_in : sq_out) += e * e;
            (in ? n_in : n_out) += 1;
        }
        EXPECT_FLOAT_EQ(d.fix.position_std_m, 0.1f);
    }
    EXPECT_EQ(n_in, 3 * 2000);
    EXPECT_NEAR(std::sqrt(sq_in / static_cast<double>(n_in)), 0.5, 0.025);
    EXPECT_NEAR(std::sqrt(sq_out / static_cast<double>(n_out)), 0.1, 0.005);
}

// None of the three draws a number: outside their windows the fixes are the same bits as
// without any fault.
TEST(SimPositionFixFaults, FaultsDrawNothingOutsideTheirWindowsTheFixesAreUnchanged) {
    sim::PositionFixConfig nominal;  // noisy
    sim::PositionFixConfig faulty = nominal;
    faulty.faults.lost = {1.05, 1.0};
    faulty.faults.degraded = {3.05, 1.0};
    faulty.faults.jump = {5.05, 1.0};
    const auto a = fly_fix(nominal, 8.0, 3);
    const auto b = fly_fix(faulty, 8.0, 3);
    size_t j = 0;
    for (const Delivered& d : a) {
        const double measured_s = static_cast<double>(d.fix.timestamp_us) * 1e-6;
        const bool touched = (d.at_us >= 1050000 && d.at_us < 2050000) || (measured_s >= 3.05 && measured_s < 4.05) ||
                             (measured_s >= 5.05 && measured_s < 6.05);
        if (d.at_us >= 1050000 && d.at_us < 2050000) continue;  // lost: not in b at all
        ASSERT_LT(j, b.size());
        const Delivered& e = b[j++];
        ASSERT_EQ(e.at_us, d.at_us);
        if (touched) continue;
        for (int i = 0; i < 3; ++i) EXPECT_EQ(e.fix.position_m[i], d.fix.position_m[i]) << d.at_us;
    }
    EXPECT_EQ(j, b.size());
}

}  // namespace
