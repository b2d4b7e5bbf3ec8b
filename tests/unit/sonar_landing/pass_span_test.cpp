#include "firmware/modules/sonar_landing/pass_span.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sonar_landing;

namespace {

ChordVerdict midpoint_chord(float low, float high, float sigma) {
    ChordVerdict v;
    v.use = v.form = ChordUse::Midpoint;
    v.low = low;
    v.high = high;
    v.midpoint = 0.5f * (low + high);
    v.midpoint_sigma = sigma;
    return v;
}

}  // namespace

// #17, 3 m region, 0.05-0.3 m tops in wind, seed 147: the third chord, flown south, was 0.11 m of
// steps 4.2-4.3 m north (the turn into the pass tilted the cone's axis a metre ahead), its edge
// lines 3.331 and 3.908 m; the estimate then: the centre north -0.764 m (sigma 0.036), the half
// side 1.005 m (sigma 0.026). It ended the pass, and a fourth pass found the pad (-1.818 and
// 0.206 m), 5 s later. By hand: the span's half 1.005 + 3 sqrt(0.036^2 + 0.026^2) = 1.1382 m,
// so the pad may be in [-1.9022, 0.3742] m; with a footprint of 0.45 m the sonar's axis last sees
// it at -0.764 - 1.1382 - 0.45 = -2.3522 m.
TEST(PassSpan, ATurnsStepInTheRunUpIsNotThePad) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(-0.764f, 100.427f), 0.036f, 1.005f, 0.026f);
    const ChordVerdict step = midpoint_chord(3.331f, 3.908f, 1.170f);
    EXPECT_FALSE(could_be_the_pad(e, 0, step));
    EXPECT_TRUE(pad_still_ahead(e, 0, -1.f, 0.45f, 4.291f));
    const ChordVerdict pad = midpoint_chord(-1.818f, 0.206f, 0.03f);
    EXPECT_TRUE(could_be_the_pad(e, 0, pad));
    // Just inside and just outside the span's ends, either side.
    EXPECT_TRUE(could_be_the_pad(e, 0, midpoint_chord(0.370f, 0.6f, 0.1f)));
    EXPECT_FALSE(could_be_the_pad(e, 0, midpoint_chord(0.378f, 0.6f, 0.1f)));
    EXPECT_TRUE(could_be_the_pad(e, 0, midpoint_chord(-2.5f, -1.898f, 0.1f)));
    EXPECT_FALSE(could_be_the_pad(e, 0, midpoint_chord(-2.5f, -1.906f, 0.1f)));
    // Past where the axis last sees the pad, the pass has flown over it all.
    EXPECT_TRUE(pad_still_ahead(e, 0, -1.f, 0.45f, -2.348f));
    EXPECT_FALSE(pad_still_ahead(e, 0, -1.f, 0.45f, -2.356f));
    EXPECT_FALSE(pad_still_ahead(e, 0, 1.f, 0.45f, 0.8242f + 0.004f));
    EXPECT_TRUE(pad_still_ahead(e, 0, 1.f, 0.45f, 0.8242f - 0.004f));
}

// Where it lies, not the gate, says whether a chord may be the pad's: one refused within the span
// may be right against a wrong estimate (the chord log's to judge), and ends its pass as before.
TEST(PassSpan, ARefusedChordWithinTheSpanMayBeThePad) {
    EdgeEstimator e;
    e.reset(Eigen::Vector2f(-0.764f, 100.427f), 0.036f, 1.005f, 0.026f);
    ChordVerdict v = midpoint_chord(-1.818f, 0.206f, 0.03f);
    v.use = ChordUse::Refused;
    EXPECT_TRUE(could_be_the_pad(e, 0, v));
    v = midpoint_chord(3.331f, 3.908f, 1.170f);
    v.use = ChordUse::Refused;
    EXPECT_FALSE(could_be_the_pad(e, 0, v));
}
