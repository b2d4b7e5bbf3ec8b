#include "firmware/core/format.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

namespace {

template <class... A>
std::string ours(const char* fmt, A... a) {
    char buf[256];
    core::format(buf, sizeof(buf), fmt, a...);
    return buf;
}
template <class... A>
std::string libc(const char* fmt, A... a) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), fmt, a...);
    return buf;
}

}  // namespace

// The C library is the oracle for every conversion the subset supports.
TEST(Format, IntegersMatchLibc) {
    const char* fmts[] = {"%d", "%5d", "%-5d|", "%05d", "%+d", "% d", "%.3d", "%x", "%X", "%08x", "%u"};
    const int values[] = {0, 1, -1, 42, -42, 123456, -2147483647 - 1, 2147483647};
    for (const char* f : fmts) {
        for (int v : values) EXPECT_EQ(ours(f, v), libc(f, v)) << f << " " << v;
    }
    EXPECT_EQ(ours("%ld %lu %lld %zu", -5L, 7UL, -9LL, size_t{11}), "-5 7 -9 11");
}

TEST(Format, FixedPointMatchesLibc) {
    const char* fmts[] = {"%f", "%.0f", "%.1f", "%.3f", "%8.2f", "%-8.2f|", "%08.3f", "%+.2f", "%.6f"};
    const double values[] = {0.0, 1.0, -1.5, 3.14159265, 2.5, 0.125, 1234.5678, -0.001, 99.995, 1e-7, 123456789.25};
    for (const char* f : fmts) {
        for (double v : values) EXPECT_EQ(ours(f, v), libc(f, v)) << f << " " << v;
    }
}

TEST(Format, RandomFixedValuesMatchLibc) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> dist(-1e5, 1e5);
    for (int k = 0; k < 2000; ++k) {
        double v = dist(rng);
        // Skip values within a hair of a rounding boundary, where libc's exact decimal
        // conversion and our double arithmetic may legitimately differ in the last digit.
        double scaled = v * 1000.0;
        if (std::abs(scaled - std::floor(scaled) - 0.5) < 1e-6) continue;
        EXPECT_EQ(ours("%.3f", v), libc("%.3f", v)) << v;
    }
}

TEST(Format, ExponentAndGeneral) {
    EXPECT_EQ(ours("%e", 12345.678), libc("%e", 12345.678));
    EXPECT_EQ(ours("%.2e", -0.00012), libc("%.2e", -0.00012));
    EXPECT_EQ(ours("%E", 1e30), libc("%E", 1e30));
    const double values[] = {0.5, 100.0, 1e-6, 0.0001, 123456.0, 1234567.0, 0.1, 20.0, -3.25, 9.9999999, 0.0, 1e20};
    for (double v : values) {
        EXPECT_EQ(ours("%g", v), libc("%g", v)) << v;
        EXPECT_EQ(ours("%.3g", v), libc("%.3g", v)) << v;
    }
}

TEST(Format, StringsCharsAndSpecials) {
    EXPECT_EQ(ours("%s|%5s|%-5s|%.2s", "ab", "ab", "ab", "abcdef"), libc("%s|%5s|%-5s|%.2s", "ab", "ab", "ab", "abcdef"));
    EXPECT_EQ(ours("%c%c%%", 'o', 'k'), "ok%");
    const char* volatile missing = nullptr;  // hidden from the format checker on purpose
    EXPECT_EQ(ours("%s", missing), "(null)");
    EXPECT_EQ(ours("%f", NAN), "nan");
    EXPECT_EQ(ours("%f", -INFINITY), "-inf");
    EXPECT_EQ(ours("%*d|%-*d", 4, 7, 3, 1), libc("%*d|%-*d", 4, 7, 3, 1));
}

TEST(Format, TruncatesLikeSnprintf) {
    char small[6];
    int n = core::format(small, sizeof(small), "%s", "abcdefghij");
    EXPECT_EQ(n, 10);
    EXPECT_STREQ(small, "abcde");
    EXPECT_EQ(core::format(nullptr, 0, "%d", 12345), 5);
}

// Found by the console fuzzer (`dronecourse gimbal 2e17 5`, echoed with %.3f): a value below
// 1e18 whose decimals do not fit a uint64 once scaled. It prints in exponent form, the same
// number as the C library's %e of it, with no undefined conversion on the way (UBSan checks
// that under the sanitizer build).
TEST(Format, FixedWhoseDecimalsOverflowPrintsInExponentForm) {
    for (double v : {2e17, -2.00000000078315670e17, 9.99e17, 1.9e16}) {
        EXPECT_EQ(ours("%.3f", v), libc("%.3e", v)) << v;
    }
    EXPECT_EQ(ours("%.3f", 1.8e14), libc("%.3f", 1.8e14));  // still fits: fixed, as libc
}
