// Google Benchmark of the navigation filter's parts: the strapdown step alone, a filter predict
// (nominal plus the decimated covariance), the covariance prediction itself, and each fusion.
#include <benchmark/benchmark.h>

#include "firmware/modules/estimator/nav_filter.hpp"

namespace {

estimator::ImuDelta hover_delta(uint64_t k) {
    estimator::ImuDelta d;
    d.time_us = (k + 1) * 4000u;
    d.dt = 0.004f;
    d.delta_angle = Eigen::Vector3f(0.001f, -0.0005f, 0.0002f);
    d.delta_velocity = Eigen::Vector3f(0.01f, 0.f, -9.80665f) * d.dt;
    return d;
}

estimator::NavFilter started_filter() {
    estimator::NavFilter f;
    f.reset(estimator::NavState{}, 0.1f, true);
    return f;
}

void BM_NavStrapdownStep(benchmark::State& state) {
    estimator::NavState s;
    uint64_t k = 0;
    for (auto _ : state) {
        estimator::propagate(s, hover_delta(k++));
        benchmark::DoNotOptimize(s);
    }
}
BENCHMARK(BM_NavStrapdownStep);

// One IMU sample as the filter takes it at 250 Hz: every fifth one also predicts the covariance.
void BM_NavPredict(benchmark::State& state) {
    estimator::NavFilter f = started_filter();
    uint64_t k = 0;
    for (auto _ : state) {
        f.predict(hover_delta(k++));
        benchmark::DoNotOptimize(f.state());
    }
}
BENCHMARK(BM_NavPredict);

void BM_NavCovariancePredict(benchmark::State& state) {
    estimator::NavFilter f = started_filter();
    uint64_t k = 0;
    for (auto _ : state) {
        estimator::NavFilterConfig c = f.config();
        c.cov_interval_s = 1.f;  // no flush inside predict: only the explicit one is timed
        f.configure(c);
        f.predict(hover_delta(k++));
        f.flush_covariance();
        benchmark::DoNotOptimize(f.covariance());
    }
}
BENCHMARK(BM_NavCovariancePredict);

void BM_NavFusePositionAxis(benchmark::State& state) {
    estimator::NavFilter f = started_filter();
    int axis = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(f.fuse_position(axis, 0.01f, 0.0025f, 5.f));
        axis = (axis + 1) % 3;
    }
}
BENCHMARK(BM_NavFusePositionAxis);

void BM_NavFuseVelocityAxis(benchmark::State& state) {
    estimator::NavFilter f = started_filter();
    int axis = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(f.fuse_velocity(axis, 0.01f, 0.0025f, 5.f));
        axis = (axis + 1) % 3;
    }
}
BENCHMARK(BM_NavFuseVelocityAxis);

void BM_NavFuseHeading(benchmark::State& state) {
    estimator::NavFilter f = started_filter();
    const Eigen::Vector3f field(0.25f, 0.01f, 0.43f);
    for (auto _ : state) benchmark::DoNotOptimize(f.fuse_heading(field, 0.05f, 0.0025f, 5.f));
}
BENCHMARK(BM_NavFuseHeading);

}  // namespace
