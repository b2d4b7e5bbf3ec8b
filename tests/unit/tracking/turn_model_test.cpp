#include <gtest/gtest.h>

#include <cmath>

#include "firmware/modules/tracking/constant_velocity_model.hpp"
#include "firmware/modules/tracking/turn_model.hpp"

using tracking::TurnMatrix;
using tracking::TurnVector;

namespace {
TurnVector state(float pn, float pe, float vn, float ve, float w) {
    TurnVector x;
    x << pn, pe, -1.f, vn, ve, 0.f, w;
    return x;
}
}  // namespace

// On a circle: from the origin heading north at v with turn rate w (positive: north towards
// east, about the down axis) the vehicle is at (R sin wt, R (1 - cos wt)), R = v / w, always R
// from the centre (0, R), heading w t, and back at the start after 2 pi / w.
TEST(TurnModel, FollowsTheClosedFormCircle) {
    const float v = 4.2f, radius = 50.f, w = v / radius;
    const TurnVector x0 = state(0.f, 0.f, v, 0.f, w);
    for (float t : {0.02f, 1.f, 10.f, 37.f}) {
        const TurnVector x = tracking::turn_transition(x0, t);
        EXPECT_NEAR(x(0), radius * std::sin(w * t), 2e-3f * radius) << t;
        EXPECT_NEAR(x(1), radius * (1.f - std::cos(w * t)), 2e-3f * radius) << t;
        EXPECT_NEAR(std::hypot(x(0), x(1) - radius), radius, 1e-3f * radius) << t;
        EXPECT_NEAR(x(3), v * std::cos(w * t), 1e-4f * v) << t;
        EXPECT_NEAR(x(4), v * std::sin(w * t), 1e-4f * v) << t;
        EXPECT_FLOAT_EQ(x(6), w);
    }
    const TurnVector lap = tracking::turn_transition(x0, 2.f * static_cast<float>(M_PI) / w);
    EXPECT_NEAR(lap(0), 0.f, 0.05f);
    EXPECT_NEAR(lap(1), 0.f, 0.05f);
    // Backwards along the same circle: the point a quarter lap before is (-R, R).
    const TurnVector back = tracking::turn_transition(x0, -0.5f * static_cast<float>(M_PI) / w);
    EXPECT_NEAR(back(0), -radius, 0.05f);
    EXPECT_NEAR(back(1), radius, 0.05f);
    // The centripetal acceleration: v^2 / R towards the centre (east at the start).
    const Eigen::Vector3f a = tracking::turn_acceleration(x0);
    EXPECT_NEAR(a.x(), 0.f, 1e-6f);
    EXPECT_NEAR(a.y(), v * v / radius, 1e-5f);
}

// No turn rate: a straight line p + v t, and the same transition as the constant-velocity
// model's Phi; a turn rate tiny enough for the series gives the same to its order.
TEST(TurnModel, StraightLineWithoutTurn) {
    TurnVector x0 = state(3.f, -50.f, -1.5f, 4.2f, 0.f);
    x0(5) = 0.3f;
    const tracking::TargetFilter::StateMatrix f = tracking::constant_velocity_f();
    for (float t : {0.02f, 1.f, 12.f}) {
        const TurnVector x = tracking::turn_transition(x0, t);
        const tracking::TargetFilter::StateMatrix phi = tracking::TargetFilter::StateMatrix::Identity() + f * t;
        const tracking::TargetFilter::StateVector cv = phi * x0.head<6>();
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(x(i), cv(i), 1e-4f) << i << " at " << t;
        TurnVector slow = x0;
        slow(6) = 1e-7f;
        const TurnVector xs = tracking::turn_transition(slow, t);
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(xs(i), cv(i), 1e-3f) << i << " at " << t;
    }
}

// The analytic Jacobian against central differences of the transition, on both branches (the
// closed form and the small-angle series).
TEST(TurnModel, JacobianMatchesFiniteDifferences) {
    for (float w : {0.15f, -0.4f, 2e-3f, 0.f}) {
        for (float t : {0.02f, 0.7f, 3.f}) {
            const TurnVector x0 = state(3.f, -50.f, -1.5f, 4.2f, w);
            const TurnMatrix j = tracking::turn_jacobian(x0, t);
            for (int k = 0; k < tracking::kTurnStates; ++k) {
                const float h = k == 6 ? 1e-3f : 1e-2f;
                TurnVector a = x0, b = x0;
                a(k) += h;
                b(k) -= h;
                const TurnVector d = (tracking::turn_transition(a, t) - tracking::turn_transition(b, t)) / (2.f * h);
                for (int i = 0; i < tracking::kTurnStates; ++i)
                    EXPECT_NEAR(j(i, k), d(i), 2e-3f * (1.f + std::fabs(d(i)))) << "w " << w << " t " << t << " d" << i << "/d" << k;
            }
        }
    }
}

// The step's noise is the constant-velocity model's Van Loan Q on the six kinematic states (two
// methods: closed form against the matrix exponential) and sw^2 t on the turn rate.
TEST(TurnModel, ProcessNoiseMatchesVanLoan) {
    tracking::TurnNoise n;
    n.sigma_position = Eigen::Vector3f(0.1f, 0.f, 0.05f);
    n.sigma_velocity = Eigen::Vector3f(0.3f, 0.2f, 0.1f);
    n.sigma_turn_rate = 0.05f;
    const float dt = 0.2f;
    tracking::TargetFilter kf;
    tracking::TargetFilter::StateVector w;
    w << n.sigma_position, n.sigma_velocity;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), dt,
            tracking::TargetFilter::StateVector::Zero(), tracking::TargetFilter::StateVector::Ones(), w);
    const TurnMatrix q = tracking::turn_process_noise(n, dt);
    for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(q(i, k), kf.q()(i, k), 1e-6f) << i << "," << k;
    EXPECT_NEAR(q(6, 6), 0.05f * 0.05f * dt, 1e-9f);
    EXPECT_FLOAT_EQ(tracking::turn_process_noise(n, -dt)(6, 6), q(6, 6));  // noise grows either way
}

// The manoeuvre's covariance against a Monte Carlo of the manoeuvre itself: a constant
// horizontal acceleration N(0, sa^2) held over tau, plus a jump of the turn rate N(0, (sa/|v|)^2)
// at the interval's start, the state carried by the model's exact transition. The sample
// covariance of the end state's spread matches the closed form to first order in the jump.
TEST(TurnModel, ManoeuvreNoiseMatchesAMonteCarloOfTheManoeuvre) {
    const TurnVector x0 = state(3.f, -2.f, 5.f, 3.f, 0.08f);
    const float sa = 0.5f, tau = 0.5f;
    const float speed = std::hypot(5.f, 3.f);
    const TurnVector nominal = tracking::turn_transition(x0, tau);
    uint32_t seed = 12345u;
    auto uniform = [&seed]() {
        seed = seed * 1664525u + 1013904223u;
        return (static_cast<float>(seed >> 8) + 0.5f) / 16777216.f;
    };
    auto gauss = [&]() { return std::sqrt(-2.f * std::log(uniform())) * std::cos(6.2831853f * uniform()); };
    const int n = 40000;
    Eigen::Matrix<double, 7, 7> c = Eigen::Matrix<double, 7, 7>::Zero();
    for (int k = 0; k < n; ++k) {
        TurnVector x = x0;
        x(6) += sa / speed * gauss();
        TurnVector end = tracking::turn_transition(x, tau);
        const float an = sa * gauss(), ae = sa * gauss();
        end(0) += an * tau * tau / 2.f;
        end(1) += ae * tau * tau / 2.f;
        end(3) += an * tau;
        end(4) += ae * tau;
        const Eigen::Matrix<double, 7, 1> d = (end - nominal).cast<double>();
        c += d * d.transpose();
    }
    c /= n;
    const TurnMatrix q = tracking::manoeuvre_noise(x0, sa, tau);
    for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) {
            const double scale = std::sqrt(std::fmax(1e-12, c(i, i) * c(j, j)));
            EXPECT_NEAR(q(i, j), c(i, j), 0.05 * scale + 1e-9) << "element " << i << "," << j;
        }
    }
    // Nothing vertical: the road is flat.
    EXPECT_EQ(q(2, 2), 0.f);
    EXPECT_EQ(q(5, 5), 0.f);
}
