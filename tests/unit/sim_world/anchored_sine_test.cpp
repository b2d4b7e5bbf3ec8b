#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim_host/world/anchored_sine.hpp"
#include "sim_host/world/rng.hpp"
#include "sim_host/world/truck.hpp"

namespace {

// Against libm's sin and cos of the same angle, walking in physics steps as the truck does and
// jumping about, for the truck's kinds of frequency (speed variation per second, lateral bias
// per metre, the road's 1 / radius, either sense) and none.
TEST(SimAnchoredSine, MatchesLibmWithinAFewUnitsInTheLastPlace) {
    const double omegas[] = {0.314, 0.0524, 0.02, -0.02, 1.7, 0.0};
    std::mt19937_64 jump(3);
    std::uniform_real_distribution<double> anywhere(-700.0, 700.0);
    for (const double omega : omegas) {
        const sim::AnchoredSine f(omega, 0.8);
        std::vector<double> xs;
        for (double x = -3; x < 300; x += 0.0037) xs.push_back(x);
        for (int i = 0; i < 2000; ++i) xs.push_back(anywhere(jump));
        for (const double x : xs) {
            double s = 0, c = 0;
            f.at(x, s, c);
            const double a = omega * x + 0.8;
            // libm's angle carries an error of its own of |a| units of 2^-53 (the product and
            // sum rounded): the two agree to that and a few units more.
            const double tol = 4e-16 * (4 + std::fabs(a));
            ASSERT_NEAR(s, std::sin(a), tol) << omega << " " << x;
            ASSERT_NEAR(c, std::cos(a), tol) << omega << " " << x;
        }
    }
}

// The cached anchor never shows: the same x gives the same bits whatever was asked for before
// (so a log or a referee reading the truck cannot change a flight).
TEST(SimAnchoredSine, SameXSameBitsWhateverCameBefore) {
    const sim::AnchoredSine walked(0.0524, 2.1);
    std::vector<double> xs, s1, c1;
    for (double x = 0; x < 80; x += 0.013) xs.push_back(x);
    for (const double x : xs) {
        double s = 0, c = 0;
        walked.at(x, s, c);
        s1.push_back(s);
        c1.push_back(c);
    }
    std::vector<size_t> order(xs.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937_64(5));
    const sim::AnchoredSine jumped(0.0524, 2.1);
    for (const size_t i : order) {
        double s = 0, c = 0;
        jumped.at(xs[i], s, c);
        ASSERT_EQ(s, s1[i]) << xs[i];
        ASSERT_EQ(c, c1[i]) << xs[i];
    }
}

TEST(SimAnchoredSine, NanInNanOut) {
    const sim::AnchoredSine f(0.1, 0.0);
    double s = 0, c = 0;
    f.at(std::nan(""), s, c);
    EXPECT_TRUE(std::isnan(s));
    EXPECT_TRUE(std::isnan(c));
    f.at(1.0, s, c);  // and the next call is itself again
    EXPECT_NEAR(s, std::sin(0.1), 1e-16);
}

// The truck's variations: the anchored sums against the closed forms term by term.
TEST(SimSmoothVariation, AnchoredSumsAreTheClosedForms) {
    sim::Rng rng(7);
    const sim::SmoothVariation f(rng, 40.0);
    for (double x = -50; x < 400; x += 0.37) {
        double v = 0, d = 0;
        f.anchored_value_and_derivative(x, v, d);
        EXPECT_NEAR(v, f.value(x), 1e-14) << x;
        EXPECT_NEAR(d, f.derivative(x), 1e-14) << x;
        EXPECT_NEAR(f.anchored_integral(x), f.integral(x), 1e-12) << x;
        // and the derivative is the value's slope (central difference)
        EXPECT_NEAR(d, (f.value(x + 1e-4) - f.value(x - 1e-4)) / 2e-4, 1e-6) << x;
    }
}

}  // namespace
