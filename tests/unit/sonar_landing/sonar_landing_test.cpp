#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "firmware/modules/sonar_landing/platform_detector.hpp"
#include "firmware/modules/sonar_landing/search_pattern.hpp"
#include "firmware/modules/sonar_landing/sonar_landing_controller.hpp"

using namespace sonar_landing;

namespace {

// A synthetic downward sonar over flat ground with one box platform: the cone is cast as rays
// (a centre ray and rings inside the cone), each hitting the box (top or side) or the ground; the reading
// is the nearest hit projected on the cone's axis, with Gaussian noise, dead zones and dropouts.
struct SyntheticWorld {
    Eigen::Vector2f platform_centre;
    float platform_height;
    float pad_half = 1.f;
    SonarGeometry sonar;
    std::mt19937 rng;
    std::normal_distribution<float> noise{0.f, 0.01f};
    std::uniform_real_distribution<float> unit{0.f, 1.f};
    float dropout = 0.05f;

    SyntheticWorld(const Eigen::Vector2f& c, float h, uint32_t seed) : platform_centre(c), platform_height(h), rng(seed) {}

    bool on_pad(const Eigen::Vector2f& p) const {
        const Eigen::Vector2f d = (p - platform_centre).cwiseAbs();
        return d.x() <= pad_half && d.y() <= pad_half;
    }

    // Where the vehicle's own position makes the readings short (the height estimate's wander,
    // a turn's tilt): a step that is no object's; none if glitch_m is 0.
    Eigen::Vector2f glitch_min = Eigen::Vector2f::Zero(), glitch_max = Eigen::Vector2f::Zero();
    float glitch_m = 0.f;

    // Depth at which a ray from p at height h, moving u horizontally per metre of depth, first
    // enters the platform's box (its top or a side wall, as a real cone sees both); h if never.
    float box_depth(const Eigen::Vector2f& p, const Eigen::Vector2f& u, float h) const {
        float lo = h - platform_height, hi = h;
        for (int k = 0; k < 2; ++k) {
            const float near = platform_centre(k) - pad_half - p(k), far = platform_centre(k) + pad_half - p(k);
            if (std::fabs(u(k)) < 1e-9f) {
                if (near > 0.f || far < 0.f) return h;
                continue;
            }
            const float t1 = near / u(k), t2 = far / u(k);
            lo = std::fmax(lo, std::fmin(t1, t2));
            hi = std::fmin(hi, std::fmax(t1, t2));
        }
        return lo <= hi && lo > 0.f ? lo : h;
    }

    bool read(const Eigen::Vector3f& vehicle, float& distance) {
        const float h = -vehicle.z();
        const float half_angle = std::atan(sonar.cone_radius_at_max_m / sonar.max_range_m);
        float nearest = h;  // the ground, straight down
        for (int ring = 0; ring <= 4; ++ring) {
            const float a = half_angle * static_cast<float>(ring) / 4.f;
            const int rays = ring == 0 ? 1 : 12 * ring;
            for (int k = 0; k < rays; ++k) {
                const float az = 6.2831853f * static_cast<float>(k) / static_cast<float>(rays);
                const Eigen::Vector2f dir(std::cos(az), std::sin(az));
                nearest = std::fmin(nearest, box_depth(vehicle.head<2>(), dir * std::tan(a), h));
            }
        }
        distance = nearest + noise(rng);
        const Eigen::Vector2f at = vehicle.head<2>();
        if (glitch_m > 0.f && (at.array() >= glitch_min.array()).all() && (at.array() <= glitch_max.array()).all()) {
            distance -= glitch_m;
        }
        if (unit(rng) < dropout) return false;
        return distance >= sonar.min_range_m && distance <= sonar.max_range_m;
    }
};

struct Flight {
    SonarLandingController::Outputs out;
    SonarLandingController::State final_state;
    Eigen::Vector3f touchdown;
    double seconds;
};

// Flies the controller in closed loop: a point mass following the setpoint with a P controller and
// the controller's speed limit, the sonar at 20 Hz, a land descent at 0.7 m/s ending on whatever is
// below (pad top or ground), "landed" a second after touchdown, disarm on request.
// each, if given, sees the controller after every update.
Flight fly(SonarLandingController& slc, SyntheticWorld& world, double max_s,
           const std::function<void(const SonarLandingController&)>& each = nullptr) {
    const float dt = 0.05f;
    Eigen::Vector3f p(0.f, 70.f, -8.f);
    Eigen::Vector3f v = Eigen::Vector3f::Zero();
    slc.start(p);
    bool landed = false, armed = true;
    double touchdown_s = -1;
    Flight f{};
    for (int k = 0; k < static_cast<int>(max_s / dt); ++k) {
        SonarLandingController::Inputs in;
        in.now_us = static_cast<uint64_t>(k) * 50000u;
        in.position = p;
        in.velocity = v;
        in.sonar_updated = true;
        in.sonar_valid = world.read(p, in.sonar_distance_m);
        in.landed = landed;
        in.armed = armed;
        f.out = slc.update(in);
        if (each) each(slc);
        if (slc.state() == SonarLandingController::State::Done) break;
        if (f.out.request_disarm) armed = false;
        const float floor_z = world.on_pad(p.head<2>()) ? -world.platform_height : 0.f;
        if (f.out.request_land) {
            v = Eigen::Vector3f(0.f, 0.f, 0.7f);
            p.z() = std::fmin(p.z() + 0.7f * dt, floor_z);
            if (p.z() >= floor_z && touchdown_s < 0) {
                touchdown_s = static_cast<double>(k) * dt;
                f.touchdown = p;
            }
            if (touchdown_s >= 0 && static_cast<double>(k) * dt - touchdown_s > 1.0) landed = true;
            continue;
        }
        v = 1.5f * (f.out.setpoint - p);
        const float limit = f.out.speed_limit_m_s > 0 ? f.out.speed_limit_m_s : 3.f;
        if (v.norm() > limit) v *= limit / v.norm();
        p += v * dt;
    }
    f.final_state = slc.state();
    return f;
}

SonarLandingController::Config config_for(float region, PatternType pattern) {
    SonarLandingController::Config c;
    c.area.centre = Eigen::Vector2f(0.f, 100.f);
    c.area.size_m = region;
    c.pattern = pattern;
    return c;
}

}  // namespace

TEST(PlatformDetector, StepWithHysteresisAndDeadZones) {
    PlatformDetector d;
    d.configure(PlatformDetector::Config{}, SonarGeometry{});
    const Eigen::Vector2f p0(0.f, 0.f), p1(1.f, 0.f), p2(2.f, 0.f);
    // Ground at 3.5 m: no step.
    EXPECT_EQ(d.update(3.5f, true, 3.5f, p0), PlatformDetector::Edge::None);
    // A 0.4 m step is inside the hysteresis band: not enough to switch on.
    EXPECT_EQ(d.update(3.1f, true, 3.5f, p0), PlatformDetector::Edge::None);
    EXPECT_EQ(d.update(3.1f, true, 3.5f, p0), PlatformDetector::Edge::None);
    EXPECT_FALSE(d.on_platform());
    // A 1 m step, confirmed by a second sample: rising edge, placed at the first sample.
    EXPECT_EQ(d.update(2.5f, true, 3.5f, p1), PlatformDetector::Edge::None);
    EXPECT_EQ(d.update(2.5f, true, 3.5f, p2), PlatformDetector::Edge::Rising);
    EXPECT_EQ(d.edge_position(), p1);
    // Back in the band (0.4 m): stays on. Below 0.3 m twice: falling.
    EXPECT_EQ(d.update(3.1f, true, 3.5f, p2), PlatformDetector::Edge::None);
    EXPECT_EQ(d.update(3.1f, true, 3.5f, p2), PlatformDetector::Edge::None);
    EXPECT_TRUE(d.on_platform());
    EXPECT_EQ(d.update(3.45f, true, 3.5f, p1), PlatformDetector::Edge::None);
    EXPECT_EQ(d.update(3.45f, true, 3.5f, p2), PlatformDetector::Edge::Falling);
    // Dead zones and invalid readings are no evidence: a single noisy sample in between does not
    // break a confirming run, and nothing switches.
    const uint32_t ignored = d.ignored_samples();
    EXPECT_EQ(d.update(2.5f, true, 3.5f, p0), PlatformDetector::Edge::None);
    EXPECT_EQ(d.update(0.05f, true, 3.5f, p1), PlatformDetector::Edge::None);  // inside the near dead zone
    EXPECT_EQ(d.update(2.5f, false, 3.5f, p1), PlatformDetector::Edge::None);  // invalid
    EXPECT_EQ(d.update(2.5f, true, 6.0f, p1), PlatformDetector::Edge::None);   // ground beyond range
    EXPECT_EQ(d.update(NAN, true, 3.5f, p1), PlatformDetector::Edge::None);
    EXPECT_EQ(d.ignored_samples(), ignored + 4);
    EXPECT_EQ(d.update(2.5f, true, 3.5f, p2), PlatformDetector::Edge::Rising);
    EXPECT_EQ(d.edge_position(), p0);
}

// Over flat ground, a tilted cone's reading is its nearest echo projected on its axis. A Monte
// Carlo of that geometry, independent of the closed form: directions drawn uniformly inside the
// cone (by solid angle), each ray cast to the ground plane h below the apex, its hit projected on
// the axis; the least projection over 200000 rays must match h cos(half) / cos(half - tilt) to
// within the sampling's shortfall (the rim is reached only in the limit: a millimetre at 3.5 m),
// and never be below it. The old model, h cos(tilt), is 6 cm off at 0.14 rad, 3.5 m: as much as
// a 5 cm platform's step.
TEST(SonarGeometry, FlatGroundReadingIsTheNearestEchoOnTheAxis) {
    const SonarGeometry sonar;
    const float half = std::atan(sonar.cone_radius_at_max_m / sonar.max_range_m);
    const double h = 3.5;
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (double tilt : {0.0, 0.03, 0.08, 0.14, 0.2, 0.26, 0.35}) {
        // Axis in the x-z plane, leaning towards +x by tilt; z down.
        const double ax = std::sin(tilt), az = std::cos(tilt);
        // An orthonormal pair across the axis.
        const double e1x = std::cos(tilt), e1z = -std::sin(tilt);  // the other, (0, 1, 0), has no part in x or z
        double least = 1e9;
        for (int i = 0; i < 200000; ++i) {
            const double c = 1.0 - u01(rng) * (1.0 - std::cos(static_cast<double>(half)));  // cos of the angle off the axis
            const double sn = std::sqrt(1.0 - c * c), phi = 2.0 * M_PI * u01(rng);
            const double dx = c * ax + sn * (std::cos(phi) * e1x);
            const double dz = c * az + sn * (std::cos(phi) * e1z);
            if (dz <= 0.0) continue;  // never reaches the ground
            const double t = h / dz;  // along the ray to the plane z = h
            const double along_axis = t * (dx * ax + dz * az);
            least = std::fmin(least, along_axis);
        }
        const double expected = h * sonar.flat_ground_factor(static_cast<float>(tilt));
        SCOPED_TRACE(testing::Message() << "tilt " << tilt);
        EXPECT_GE(least, expected - 1e-4);
        EXPECT_LE(least, expected + 2e-3);
        if (tilt >= 0.14 && tilt <= 0.2) {
            EXPECT_GT(h * std::cos(tilt) - least, 0.04);
        }
    }
    EXPECT_FLOAT_EQ(sonar.flat_ground_factor(0.f), 1.f);
}

// Where a low top shows in a tilted cone (footprint radius 0.9 m, tan(tilt) 0.1, sin 0.0995):
// a 5 cm step against a 2 cm threshold is seen only within g = 0.03 / 0.0995 = 0.3015 m of the
// rim away from the lean. Values worked by hand from the segment's geometry.
TEST(SonarGeometry, SensitiveReachOfALowTopSeenTilted) {
    const float r = 0.9f;
    const Eigen::Vector2f north(1.f, 0.f), east(0.f, 1.f);
    const Eigen::Vector2f back(-0.1f, 0.f);  // flying north, the axis leans back (south)
    float per = -1.f;
    // Level, or a tall step: the rim.
    EXPECT_FLOAT_EQ(SonarGeometry::sensitive_reach(r, Eigen::Vector2f::Zero(), north, 0.05f, 0.02f, &per), r);
    EXPECT_FLOAT_EQ(per, 0.f);
    EXPECT_FLOAT_EQ(SonarGeometry::sensitive_reach(r, back, north, 1.0f, 0.02f), r);
    // Ahead, away from the lean: the rim that sees the top, sharp.
    EXPECT_FLOAT_EQ(SonarGeometry::sensitive_reach(r, back, north, 0.05f, 0.02f, &per), r);
    EXPECT_FLOAT_EQ(per, 0.f);
    // Behind, towards the lean: the segment ends g - r = -0.5985 m from the axis (ahead of it),
    // and moves 1 / sin = 10.05 m per metre of step.
    EXPECT_NEAR(SonarGeometry::sensitive_reach(r, back, -north, 0.05f, 0.02f, &per), -0.5985f, 1e-3f);
    EXPECT_NEAR(per, 10.05f, 0.01f);
    // Across the lean: the segment's half chord, sqrt(r^2 - (r - g)^2) = 0.6722 m, both ways.
    EXPECT_NEAR(SonarGeometry::sensitive_reach(r, back, east, 0.05f, 0.02f), 0.6722f, 1e-3f);
    EXPECT_NEAR(SonarGeometry::sensitive_reach(r, back, -east, 0.05f, 0.02f), 0.6722f, 1e-3f);
    // A step below the threshold shows nowhere: no segment to speak of, the rim is returned.
    EXPECT_FLOAT_EQ(SonarGeometry::sensitive_reach(r, back, -north, 0.01f, 0.02f), r);
    // The part of the reach sideways: the half chord across the lean, nothing along it or at the
    // rim.
    float across = -1.f;
    SonarGeometry::sensitive_reach(r, back, east, 0.05f, 0.02f, nullptr, &across);
    EXPECT_NEAR(across, 0.6722f, 1e-3f);
    SonarGeometry::sensitive_reach(r, back, -north, 0.05f, 0.02f, nullptr, &across);
    EXPECT_NEAR(across, 0.f, 1e-6f);
    SonarGeometry::sensitive_reach(r, back, north, 0.05f, 0.02f, nullptr, &across);
    EXPECT_FLOAT_EQ(across, 0.f);
}

// The detector as the controller configures it for the lowest platform, SL_PLAT_HMIN 0.05 m
// (on 5/8 of it, off 3/8), fed the simulated sonar's 1 cm of noise 3.5 m above flat ground.
namespace {
PlatformDetector::Config low_detector_config() {
    SonarLandingController::Config c = config_for(3.f, PatternType::LawnMower);
    c.platform_min_height_m = 0.05f;
    SonarLandingController slc;
    slc.configure(c);
    return slc.detector_config();
}
PlatformDetector low_detector() {
    PlatformDetector d;
    d.configure(low_detector_config(), SonarGeometry{});
    return d;
}
}  // namespace

// A 5 cm step: over 2000 noisy scenes (60 ground readings, 40 on the top, 60 ground again) the
// rising edge is found in every one, within four readings of the first top reading (one reading
// falls under the 3.1 cm threshold with P(z < -1.9) = 3 %, and a run needs two in a row: 94 % at
// the first), and the falling edge within four of the first ground reading again.
TEST(PlatformDetector, LowStepFoundThroughNoise) {
    std::mt19937 rng(17);
    std::normal_distribution<float> noise(0.f, 0.01f);
    int rises = 0, rises_on_time = 0, falls_on_time = 0;
    for (int scene = 0; scene < 2000; ++scene) {
        PlatformDetector d = low_detector();
        int rise_at = -1, fall_at = -1;
        for (int k = 0; k < 160; ++k) {
            const bool top = k >= 60 && k < 100;
            const PlatformDetector::Edge e =
                d.update(3.5f - (top ? 0.05f : 0.f) + noise(rng), true, 3.5f, Eigen::Vector2f(0.1f * static_cast<float>(k), 0.f));
            if (e == PlatformDetector::Edge::Rising && rise_at < 0) {
                rise_at = static_cast<int>(std::lround(d.edge_position().x() / 0.1f));
            }
            if (e == PlatformDetector::Edge::Falling && rise_at >= 0 && fall_at < 0) {
                fall_at = static_cast<int>(std::lround(d.edge_position().x() / 0.1f));
            }
        }
        if (rise_at >= 0) ++rises;
        if (rise_at >= 60 && rise_at <= 63) ++rises_on_time;
        if (fall_at >= 100 && fall_at <= 103) ++falls_on_time;
    }
    EXPECT_EQ(rises, 2000);
    EXPECT_GE(rises_on_time, 1960);  // 98 %; 1974 with this seed
    EXPECT_GE(falls_on_time, 1960);
}

// The same noise alone, 200 flights of 5000 readings over flat ground: almost never a step. Two
// readings in a row past 3.1 cm (3.1 sigma, 1e-3 each, a little more with the reference's own
// noise) make about 1e-6 a reading: one or two in the million (a 60 s search has 1200); a
// threshold at half of it (1.6 cm, 5.5 % a reading) would make thousands, one confirming reading
// hundreds.
TEST(PlatformDetector, LowThresholdNoiseAloneIsNoStep) {
    std::mt19937 rng(23);
    std::normal_distribution<float> noise(0.f, 0.01f);
    int edges = 0;
    for (int flight = 0; flight < 200; ++flight) {
        PlatformDetector d = low_detector();
        for (int k = 0; k < 5000; ++k) {
            if (d.update(3.5f + noise(rng), true, 3.5f, Eigen::Vector2f::Zero()) != PlatformDetector::Edge::None) ++edges;
        }
    }
    EXPECT_LE(edges, 5);
}

// A pass at 1.5 m/s and 20 Hz, 4.8 m up, level, across a 2.5 m top (its edges at x = -1 and
// +1; the leading rim meets it at x = -1.62, the trailing leaves it at +1.62) cast by the ray model above (its side walls too), the thresholds for SL_PLAT_HMIN 0.05 m.
// bias(x): what the height estimate adds at x (its wander against the ground reference). The
// edges as the controller places them: the first reading of the confirming run, plus or minus
// the footprint's radius at that reading's distance (its rim, or where the rim met the wall).
namespace {
struct TallPass {
    float rise = NAN, fall = NAN;
    int rises = 0, rerises = 0;
};
template <typename Bias>
TallPass fly_tall_pass(bool judged_by_top, uint32_t seed, Bias bias) {
    SyntheticWorld world(Eigen::Vector2f(0.f, 0.f), 2.5f, seed);
    PlatformDetector::Config c = low_detector_config();
    if (!judged_by_top) c.tall_top_m = 0.f;
    PlatformDetector d;
    d.configure(c, world.sonar);
    TallPass out;
    for (int k = 0; k < 300; ++k) {
        const float x = -12.f + 0.075f * static_cast<float>(k);  // 4 m of ground first: the reference settles
        if (k == 40) d.reset();                                  // the pass starts here, off the platform (as the controller's)
        float distance = 0.f;
        const bool valid = world.read(Eigen::Vector3f(x, 0.f, -4.8f), distance);
        const PlatformDetector::Edge e = d.update(distance, valid, 4.8f + bias(x), Eigen::Vector2f(x, 0.f));
        if (k < 40) continue;
        const float at = d.edge_position().x();
        const float r = world.sonar.footprint_radius(d.edge_distance_m());
        if (e == PlatformDetector::Edge::Rising) {
            out.rise = at + r;
            ++out.rises;
        } else if (e == PlatformDetector::Edge::Rerise) {
            out.rise = at + r;
            ++out.rerises;
        } else if (e == PlatformDetector::Edge::Falling) {
            out.fall = at - r;
            break;  // the chord's end, as the controller's pass
        }
    }
    return out;
}
}  // namespace

// #17, 20 m region, 0.05-4 m tops in wind, seed 38 (0.52 m off, sigma 0.026): past a tall top the
// rim slides down the side wall and then reads ground, which with the height estimate 3 cm off
// since the reference was taken stays past the 1.9 cm "off" threshold (1.1 sigma): the fall came
// late by metres. Judged against half the top's height it is the first wall reading's, which
// places the edge as the rim meets the wall: within 0.1 m of x = +1 in each of 200 noisy
// passes (within 1 cm, measured); judged against the ground alone, over half are 0.1 m late or
// more (up to 0.9 m).
TEST(PlatformDetector, TallTopFallsAtItsSideWallWhateverTheGroundReads) {
    const auto bias = [](float x) { return x > -1.5f ? 0.03f : 0.f; };  // from over the top on
    int late_before = 0;
    for (uint32_t seed = 1; seed <= 200; ++seed) {
        const TallPass now = fly_tall_pass(true, seed, bias);
        EXPECT_NEAR(now.fall, 1.f, 0.1f) << "seed " << seed;
        EXPECT_NEAR(now.rise, -1.f, 0.1f) << "seed " << seed;
        const TallPass ground_only = fly_tall_pass(false, seed, bias);
        if (!(ground_only.fall < 1.1f)) ++late_before;
    }
    EXPECT_GE(late_before, 80);  // 109 with these seeds
}

// #17, 20 m region, 0.05-4 m tops, seed 1 (0.38 m off): with the height estimate 4 cm high
// before a tall top, ground read "on" (3.1 cm threshold) and the rise came 0.76 m early. The
// jump to the top in one reading places it again (Rerise), at the leading rim's meeting the top
// (x = -1), over 200 noisy passes. (The leading rim slides down the near wall as well; a jump
// there places the rise again as exactly, at the wall.)
TEST(PlatformDetector, TallTopsRiseIsTheJumpToIt) {
    const auto bias = [](float x) { return x > -3.2f && x < 0.f ? 0.045f : 0.f; };
    int placed_again = 0, early_before = 0;
    for (uint32_t seed = 1; seed <= 200; ++seed) {
        const TallPass now = fly_tall_pass(true, seed, bias);
        EXPECT_EQ(now.rises, 1) << "seed " << seed;
        EXPECT_NEAR(now.rise, -1.f, 0.1f) << "seed " << seed;
        if (now.rerises > 0) ++placed_again;
        if (fly_tall_pass(false, seed, bias).rise < -1.5f) ++early_before;
    }
    EXPECT_GE(placed_again, 190);  // 199: one pass saw no ground "on" before the wall
    EXPECT_GE(early_before, 190);
}

// A low top seen tilted ramps up across the cone, from the threshold to its height, by at most
// a reading's travel times tan(tilt) a reading (0.075 m x tan 0.3 = 2.3 cm): never the jump of
// a tall top's rise, even to a 0.3 m top, so its rise stays where the ramp began.
TEST(PlatformDetector, LowTopsRampIsNoRerise) {
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0.f, 0.01f);
    for (int scene = 0; scene < 500; ++scene) {
        PlatformDetector d;
        d.configure(low_detector_config(), SonarGeometry{});
        int rerises = 0;
        for (int k = 0; k < 120; ++k) {
            const float step = k < 20 ? 0.f : std::fmin(0.025f + 0.023f * static_cast<float>(k - 20), 0.3f);
            if (d.update(3.5f - step + noise(rng), true, 3.5f, Eigen::Vector2f::Zero()) ==
                PlatformDetector::Edge::Rerise) {
                ++rerises;
            }
        }
        EXPECT_EQ(rerises, 0);
    }
}

TEST(SearchPattern, LawnMowerCoversAreaWithFootprintSpacing) {
    const float spacing = track_spacing(0.5f, 2.f, 0.8f);
    EXPECT_NEAR(spacing, 2.f * 1.5f * 0.8f, 1e-6f);
    SearchArea area{Eigen::Vector2f(0.f, 100.f), 20.f};
    Eigen::Vector2f pts[64];
    const size_t n = make_pattern(PatternType::LawnMower, area, spacing, 1.5f, pts, 64);
    ASSERT_GE(n, 4u);
    ASSERT_EQ(n % 2, 0u);
    // Tracks run north-south past both borders, neighbours at most one spacing apart, borders
    // within half a spacing of the outer tracks.
    for (size_t i = 0; i + 1 < n; i += 2) {
        EXPECT_FLOAT_EQ(pts[i].y(), pts[i + 1].y());
        EXPECT_NEAR(std::fabs(pts[i].x() - pts[i + 1].x()), 20.f + 3.f, 1e-4f);
        if (i + 2 < n) {
            EXPECT_LE(std::fabs(pts[i + 2].y() - pts[i].y()), spacing + 1e-4f);
        }
    }
    EXPECT_LE(pts[0].y() - 90.f, 0.5f * spacing + 1e-4f);
    EXPECT_GT(pts[0].y(), 90.f);
    EXPECT_LE(110.f - pts[n - 1].y(), 0.5f * spacing + 1e-4f);
    EXPECT_LT(pts[n - 1].y(), 110.f);
    // The course's 3 m region under a 2.7 m swath: two tracks, a quarter of the region in from each border.
    SearchArea small{Eigen::Vector2f(0.f, 100.f), 3.f};
    const size_t m = make_pattern(PatternType::LawnMower, small, 2.7f, 1.5f, pts, 64);
    ASSERT_EQ(m, 4u);
    EXPECT_NEAR(pts[0].y(), 99.25f, 1e-4f);
    EXPECT_NEAR(pts[2].y(), 100.75f, 1e-4f);
}

TEST(SearchPattern, SecondSweepFliesTheStripsBorders) {
    // 20 m, 0.05-0.3 m in 5 m/s wind from 270 deg, seed 184 (never found, then home): a 5.5 cm
    // top centred at 109.97 m east, 3 cm inside the region's border. Searched at 3.5 m, the
    // swath is 0.8576 m of footprint at the 0.3 m top (2.9716 m of spacing: 7 strips of 2.857 m).
    SearchArea area{Eigen::Vector2f(0.f, 100.f), 20.f};
    const float r = 1.34f * 3.2f / 5.f;
    const float spacing = track_spacing(r, 2.f, 0.8f);
    Eigen::Vector2f first[64];
    Eigen::Vector2f second[64];
    const size_t n0 = make_pattern(PatternType::LawnMower, area, spacing, 1.9f, first, 64, 0);
    const size_t n1 = make_pattern(PatternType::LawnMower, area, spacing, 1.9f, second, 64, 1);
    ASSERT_EQ(n0, 14u);
    ASSERT_EQ(n1, 16u);  // one more track, on every strip's border
    for (size_t k = 0; k < 7; ++k) EXPECT_NEAR(first[2 * k].y(), 90.f + 20.f * (k + 0.5f) / 7.f, 1e-4f);
    for (size_t k = 0; k < 8; ++k) {
        EXPECT_NEAR(second[2 * k].y(), 90.f + 20.f * k / 7.f, 1e-4f);
        EXPECT_FLOAT_EQ(second[2 * k].y(), second[2 * k + 1].y());
        EXPECT_NEAR(std::fabs(second[2 * k].x() - second[2 * k + 1].x()), 20.f + 3.8f, 1e-4f);
    }
    // Every point of the region lies within a quarter strip of a track of one sweep or the other.
    for (float y = 90.f; y <= 110.f; y += 0.05f) {
        float best = 1e9f;
        for (size_t i = 0; i < n0; i += 2) best = std::fmin(best, std::fabs(first[i].y() - y));
        for (size_t i = 0; i < n1; i += 2) best = std::fmin(best, std::fabs(second[i].y() - y));
        EXPECT_LE(best, 0.25f * 20.f / 7.f + 1e-3f) << y;
    }
    // The vehicle holds 0.1 rad against the wind (its cone's axis leans 0.1 east of down, 0.32 m
    // at 3.2 m) and flies 0.15 m east of its track (SITL). A 5.5 cm top against the 3.1 cm "on"
    // threshold shows only on the segment of depth 0.024 / sin(0.0997) = 0.241 m on the west rim:
    // from the axis's point r west to g - r = -0.617 m east of it.
    const Eigen::Vector2f lean(0.f, 0.1f);
    const float west = SonarGeometry::sensitive_reach(r, lean, Eigen::Vector2f(0.f, -1.f), 0.055f, 0.031f);
    const float east = SonarGeometry::sensitive_reach(r, lean, Eigen::Vector2f(0.f, 1.f), 0.055f, 0.031f);
    EXPECT_NEAR(west, r, 1e-4f);
    EXPECT_NEAR(east, 0.024f * std::sqrt(1.f + 0.01f) / 0.1f - r, 2e-3f);
    const float pad_west = 109.97f - 1.f;
    const float pad_east = 109.97f + 1.f;
    const auto sees = [&](const Eigen::Vector2f* pts, size_t n) {
        for (size_t i = 0; i < n; i += 2) {
            const float axis = pts[i].y() + 0.15f + 0.1f * 3.2f;
            if (axis + east > pad_west && axis - west < pad_east) return true;
        }
        return false;
    };
    EXPECT_FALSE(sees(first, n0));  // its nearest track, 108.57 m, sees up to 108.42 m
    EXPECT_TRUE(sees(second, n1));  // the border's track, 110 m: 109.61-109.85 m
}

TEST(SearchPattern, SpiralGrowsFromCentreAndCoversArea) {
    SearchArea area{Eigen::Vector2f(0.f, 100.f), 20.f};
    Eigen::Vector2f pts[64];
    const float spacing = 2.f;
    const size_t n = make_pattern(PatternType::Spiral, area, spacing, 1.5f, pts, 64);
    ASSERT_GT(n, 8u);
    EXPECT_EQ(pts[0], area.centre);
    // Every point of the area is within half a spacing (plus tolerance) of some leg: sample a grid.
    for (float x = -10.f; x <= 10.f; x += 0.5f) {
        for (float y = 90.f; y <= 110.f; y += 0.5f) {
            const Eigen::Vector2f q(x, y);
            float best = 1e9f;
            for (size_t i = 0; i + 1 < n; ++i) {
                const Eigen::Vector2f a = pts[i], b = pts[i + 1];
                const float t = std::fmax(0.f, std::fmin(1.f, (q - a).dot(b - a) / (b - a).squaredNorm()));
                best = std::fmin(best, (a + t * (b - a) - q).norm());
            }
            EXPECT_LE(best, 0.5f * spacing + 1e-3f) << x << "," << y;
        }
    }
}

// The course's 3 m region and a 20 m one, both patterns, platforms at random places and heights:
// the vehicle must touch down on the pad, close to its centre, and report done.
TEST(SonarLanding, FindsAndLandsOnPlatform3mAnd20mRegions) {
    std::mt19937 rng(1234);
    for (float region : {3.f, 20.f}) {
        for (PatternType pattern : {PatternType::LawnMower, PatternType::Spiral}) {
            for (int trial = 0; trial < 4; ++trial) {
                std::uniform_real_distribution<float> off(-0.5f * region, 0.5f * region), height(0.8f, 1.3f);
                const Eigen::Vector2f centre(off(rng), 100.f + off(rng));
                SyntheticWorld world(centre, height(rng), rng());
                SonarLandingController slc;
                slc.configure(config_for(region, pattern));
                const Flight f = fly(slc, world, 900.0);
                SCOPED_TRACE(testing::Message() << "region " << region << " pattern " << static_cast<int>(pattern)
                                                << " trial " << trial << " centre " << centre.transpose());
                ASSERT_EQ(f.final_state, SonarLandingController::State::Done);
                // The estimate within its own 3 sigma (and a centimetre for the sonar's raggedness),
                // and the touchdown on it.
                EXPECT_LT((slc.centre_estimate() - centre).norm(), 3.f * slc.centre_sigma() + 0.01f);
                EXPECT_LT((f.touchdown.head<2>() - centre).norm(), 0.1f);
                EXPECT_NEAR(f.touchdown.z(), -world.platform_height, 1e-4f);
                EXPECT_GE(slc.passes_flown(), 2u);
                EXPECT_LE(slc.passes_flown(), 8u);
            }
        }
    }
}

TEST(SonarLanding, ASweepWithoutAFindIsFlownAgainOnTheStripsBorders) {
    // Nothing to find: the first sweep's tracks are centred in their strips (inside the 3 m
    // region's borders, 98.5 and 101.5 m east), the second's on the strips' borders, the region's
    // own borders first and last, one track more; then it gives up.
    SyntheticWorld world(Eigen::Vector2f(500.f, 500.f), 1.f, 3);
    SonarLandingController slc;
    slc.configure(config_for(3.f, PatternType::LawnMower));
    std::vector<std::vector<float>> sweeps;
    const Flight f = fly(slc, world, 600.0, [&](const SonarLandingController& c) {
        std::vector<float> east;
        for (size_t i = 0; i < c.pattern_size(); ++i) east.push_back(c.pattern_point(i).y());
        if (sweeps.empty() || sweeps.back() != east) sweeps.push_back(east);
    });
    EXPECT_EQ(f.final_state, SonarLandingController::State::Failed);
    ASSERT_EQ(sweeps.size(), 2u);
    const std::vector<float>& a = sweeps[0];
    const std::vector<float>& b = sweeps[1];
    ASSERT_GE(a.size(), 2u);
    ASSERT_EQ(b.size(), a.size() + 2);
    EXPECT_GT(a.front(), 98.5f);
    EXPECT_LT(a.back(), 101.5f);
    EXPECT_NEAR(b.front(), 98.5f, 1e-4f);
    EXPECT_NEAR(b.back(), 101.5f, 1e-4f);
    // Each of the second sweep's inner tracks halfway between two of the first's.
    for (size_t k = 1; 2 * k < a.size(); ++k) EXPECT_NEAR(b[2 * k], 0.5f * (a[2 * k - 2] + a[2 * k]), 1e-4f);
}

TEST(SonarLanding, GivesUpWhenThereIsNoPlatform) {
    SyntheticWorld world(Eigen::Vector2f(500.f, 500.f), 1.f, 3);
    SonarLandingController slc;
    slc.configure(config_for(3.f, PatternType::LawnMower));
    const Flight f = fly(slc, world, 600.0);
    EXPECT_EQ(f.final_state, SonarLandingController::State::Failed);
}

// #17 (3 m region, 0.05-0.3 m tops in wind, seeds 147 and 185): a step in a pass's run-up, metres
// from an estimate known to centimetres (the cone's axis tilted a metre ahead by the turn into
// the pass), ended the pass, and another was flown for the pad, 5 s more. Here a 15 cm top at the
// region's centre, and readings 6 cm short while the vehicle is 2.8-3.25 m east of it (a strip
// the search never flies: its tracks at 99.25 and 100.75 m, the footprint 0.94 m), in the run-up
// of every pass flown west; a goal of 1.2 cm keeps the passes coming, so the east axis is flown
// both ways. The false step is seen, and no pass ends on it.
TEST(SonarLanding, AStepOffThePadInARunUpDoesNotEndThePass) {
    int false_rises = 0;
    int passes_ended_on_it = 0;
    int west_passes = 0;
    SyntheticWorld world(Eigen::Vector2f(0.f, 100.f), 0.15f, 7);
    world.glitch_min = Eigen::Vector2f(-0.5f, 102.8f);
    world.glitch_max = Eigen::Vector2f(0.5f, 103.25f);
    world.glitch_m = 0.06f;
    SonarLandingController::Config config = config_for(3.f, PatternType::LawnMower);
    config.platform_min_height_m = 0.05f;
    config.platform_max_height_m = 0.3f;
    config.centre_sigma_m = 0.012f;
    config.max_passes = 6;
    SonarLandingController slc;
    slc.configure(config);
    SonarLandingController::State last = SonarLandingController::State::Idle;
    bool was_on = false;
    bool flying_west = false;
    const Flight f = fly(slc, world, 600.0, [&](const SonarLandingController& c) {
        // A rising edge seen over the strip, on a pass flown west.
        const bool west = c.planned_axis() == 1 && c.planned_direction() < 0.f;
        const bool on = c.detector().on_platform();
        if (c.state() == SonarLandingController::State::Pass && west && on && !was_on &&
            c.detector().edge_position().y() > 102.f) {
            ++false_rises;
        }
        was_on = on;
        // The planner has moved on to the next pass when this one ends: its direction as flown.
        if (last == SonarLandingController::State::Pass && c.state() != last && flying_west) {
            ++west_passes;
            if (c.detector().edge_position().y() > 102.f) ++passes_ended_on_it;
        }
        if (c.state() == SonarLandingController::State::Pass) flying_west = west;
        last = c.state();
    });
    ASSERT_EQ(f.final_state, SonarLandingController::State::Done);
    EXPECT_GE(west_passes, 1);
    EXPECT_GE(false_rises, 1);
    EXPECT_EQ(passes_ended_on_it, 0);
    EXPECT_LT((f.touchdown.head<2>() - world.platform_centre).norm(), 0.1f);
}

// #17, 3 m region, 0.05-0.3 m tops in wind, seed 101 (0.204 m off): the three east chords' west
// edges, the upwind one, blurred whichever way they were flown (sigmas 0.18-0.33 m) and all
// placed short (99.441, 99.637, 99.791 m against the truth's 99.402 m), the east edges sharp
// (101.377, 101.409, 101.582 m against 101.402 m). With a prior of a tenth of the side (0.2 m on
// the half side) they shrank it to 0.91 m and the sharp edges set the centre 0.109 m east of the
// truth (100.402 m), sigma 0.067 (by hand, the filter's three updates: 100.511 m). With the low
// top's prior (2 % of the side: 0.04 m) the centre is 0.047 m off (100.449 m, sigma 0.041).
TEST(SonarLanding, ALowTopsSideIsThePadsAsConfigured) {
    SonarLandingController::Config low = config_for(3.f, PatternType::LawnMower);
    low.platform_min_height_m = 0.05f;
    low.platform_max_height_m = 0.3f;
    SonarLandingController slc;
    slc.configure(low);
    slc.start(Eigen::Vector3f(0.f, 70.f, -8.f));
    EXPECT_NEAR(slc.estimator().half_side_sigma(), 0.04f, 1e-6f);
    SonarLandingController tall;
    tall.configure(config_for(3.f, PatternType::LawnMower));
    tall.start(Eigen::Vector3f(0.f, 70.f, -8.f));
    EXPECT_NEAR(tall.estimator().half_side_sigma(), 0.2f, 1e-6f);

    const auto east_after_seed_101 = [](float half_side_sigma) {
        EdgeEstimator e;
        e.reset(Eigen::Vector2f(-1.467f, 100.872f), 1.886f, 1.f, half_side_sigma);
        const float chords[3][4] = {
            {99.441f, 0.303f, 101.377f, 0.041f}, {99.637f, 0.179f, 101.409f, 0.036f}, {99.791f, 0.334f, 101.582f, 0.069f}};
        for (const auto& c : chords) {
            e.add_edge(1, -1.f, c[0], c[1]);
            e.add_edge(1, 1.f, c[2], c[3]);
        }
        return e;
    };
    constexpr float kTrueEast = 100.402f;
    const EdgeEstimator tenth = east_after_seed_101(0.2f);
    EXPECT_NEAR(tenth.centre().y(), 100.511f, 0.001f);
    EXPECT_GT(tenth.centre().y() - kTrueEast, 0.1f);
    const EdgeEstimator as_built = east_after_seed_101(slc.estimator().half_side_sigma());
    EXPECT_NEAR(as_built.centre().y(), 100.449f, 0.001f);
    EXPECT_LT(std::fabs(as_built.centre().y() - kTrueEast), 0.05f);
    EXPECT_LT(std::fabs(as_built.centre().y() - kTrueEast), 1.5f * as_built.centre_sigma(1));
}
