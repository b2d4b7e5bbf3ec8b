// Per-call cost of the flight stack's hot paths: Kalman predict and correct, the target
// detector's image -> NED transform with covariance, Van Loan discretisation, and one full control
// tick (velocity PID -> attitude -> rates -> mixer). Run: bench_flight --benchmark_min_time=0.2s
#include <benchmark/benchmark.h>

#include "firmware/modules/control/attitude_controller.hpp"
#include "firmware/modules/control/mixer.hpp"
#include "firmware/modules/control/rate_controller.hpp"
#include "firmware/modules/control/velocity_controller.hpp"
#include "firmware/modules/detection/pinhole.hpp"
#include "firmware/modules/gimbal/pointing.hpp"
#include "firmware/modules/tracking/constant_velocity_model.hpp"

namespace {

tracking::TargetFilter make_filter() {
    tracking::TargetFilter kf;
    tracking::TargetFilter::StateVector w;
    w << 0.f, 0.f, 0.f, 0.8f, 0.8f, 0.1f;
    kf.init(tracking::constant_velocity_f(), tracking::position_measurement_h(), 0.02f,
            tracking::TargetFilter::StateVector::Zero(), tracking::TargetFilter::StateVector::Constant(10.f), w);
    return kf;
}

void BM_KalmanPredict(benchmark::State& state) {
    tracking::TargetFilter kf = make_filter();
    for (auto _ : state) {
        kf.predict();
        benchmark::DoNotOptimize(kf.covariance().data());
    }
}
BENCHMARK(BM_KalmanPredict);

void BM_KalmanCorrect(benchmark::State& state) {
    tracking::TargetFilter kf = make_filter();
    const Eigen::Vector3f z(1.f, 2.f, 0.f);
    const Eigen::Matrix3f r = Eigen::Matrix3f::Identity();
    for (auto _ : state) {
        // A predict keeps P from collapsing over millions of corrections; its cost is measured above.
        kf.predict();
        benchmark::DoNotOptimize(kf.correct(z, r));
    }
}
BENCHMARK(BM_KalmanCorrect);

void BM_VanLoanDiscretise(benchmark::State& state) {
    tracking::TargetFilter kf = make_filter();
    tracking::TargetFilter::StateVector w;
    w << 0.f, 0.f, 0.f, 0.8f, 0.8f, 0.1f;
    for (auto _ : state) {
        kf.set_system_noise(w);
        benchmark::DoNotOptimize(kf.q().data());
    }
}
BENCHMARK(BM_VanLoanDiscretise);

void BM_DetectorImageToNed(benchmark::State& state) {
    const detection::CameraModel cam = detection::make_camera(1.0f, 640.f, 480.f);
    detection::CameraPose pose;
    pose.q_body_to_ned = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
    pose.vehicle_position_ned = Eigen::Vector3f(1.f, 2.f, -10.f);
    pose.gimbal_pitch_rad = -0.7f;
    const detection::ImageMeasurement m{400.f, 200.f, 20.f, 16.f, 16.f, 4.f};
    for (auto _ : state) {
        const detection::PointEstimate p = detection::image_to_ned(cam, m, pose);
        benchmark::DoNotOptimize(p.covariance.data());
    }
}
BENCHMARK(BM_DetectorImageToNed);

void BM_GimbalPointAt(benchmark::State& state) {
    const Eigen::Quaternionf q(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
    const Eigen::Vector3f t(10.f, 5.f, 8.f);
    for (auto _ : state) benchmark::DoNotOptimize(gimbal::point_at(t, q, 0.f));
}
BENCHMARK(BM_GimbalPointAt);

void BM_ControlTick(benchmark::State& state) {
    control::VelocityController vc;
    vc.configure(control::VelocityController::Config{});
    control::AttitudeController att;
    control::RateController rate;
    rate.configure(control::RateController::Config{});
    control::QuadXMixer mixer;
    const Eigen::Quaternionf q(Eigen::AngleAxisf(0.05f, Eigen::Vector3f::UnitX()));
    const Eigen::Vector3f v(1.f, 0.5f, 0.f), a(0.1f, 0.f, 0.f), w(0.01f, 0.02f, 0.f), v_sp(2.f, 0.f, -0.5f);
    for (auto _ : state) {
        const Eigen::Vector3f thrust = vc.update(v_sp, v, a, 0.004f);
        const Eigen::Quaternionf q_sp = control::attitude_from_thrust(thrust, 0.2f);
        const Eigen::Vector3f rates_sp = att.update(q, q_sp);
        const Eigen::Vector3f torque = rate.update(rates_sp, w, Eigen::Vector3f::Zero(), 0.004f);
        const control::QuadXMixer::Result r = mixer.mix(torque, thrust.norm());
        benchmark::DoNotOptimize(r.throttle.data());
    }
}
BENCHMARK(BM_ControlTick);

}  // namespace

BENCHMARK_MAIN();
