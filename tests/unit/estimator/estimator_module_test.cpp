#include "firmware/modules/estimator/estimator_module.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr float kG = 9.80665f;

// The estimator on synthetic sensors of a vehicle circling level at constant speed (radius 20 m,
// 5 m/s, nose along the velocity): centripetal acceleration 1.25 m/s^2 makes heading observable.
struct CircleRig {
    core::ParamRegistry params;
    core::Topic<msg::SensorImu> imu{"sensor_imu"};
    core::Topic<msg::SensorPositionFix> fix{"sensor_position_fix"};
    core::Topic<msg::VehicleAttitude> att{"vehicle_attitude"};
    core::Topic<msg::VehicleLocalPosition> pos{"vehicle_local_position"};
    estimator::EstimatorModule est{params, imu, fix, att, pos};
    const float r = 20.f, v = 5.f;

    float yaw_at(float t) const { return v / r * t + static_cast<float>(M_PI) / 2; }
    uint64_t step = 0;  // 4 ms each; time from the integer count, never accumulated in float
    void run(float seconds, float& t) {
        const float w = v / r;
        for (uint64_t end = step + static_cast<uint64_t>(seconds * 250); step < end; ++step) {
            uint64_t us = step * 4000u;
            t = static_cast<float>(step) * 0.004f;
            Eigen::Matrix3f rot = Eigen::AngleAxisf(yaw_at(t), Eigen::Vector3f::UnitZ()).toRotationMatrix();
            Eigen::Vector3f p(r * std::cos(w * t), r * std::sin(w * t), -10.f);
            Eigen::Vector3f vel(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.f);
            Eigen::Vector3f acc = -w * w * Eigen::Vector3f(p.x(), p.y(), 0.f);
            Eigen::Vector3f f_body = rot.transpose() * (acc - Eigen::Vector3f(0, 0, kG));
            msg::SensorImu s;
            s.timestamp_us = us;
            s.gyro_rad_s[2] = w;
            for (int i = 0; i < 3; ++i) s.accel_m_s2[i] = f_body[i];
            imu.publish(s);
            if (us % 100000 == 0) {
                msg::SensorPositionFix fx;
                fx.timestamp_us = us;
                for (int i = 0; i < 3; ++i) {
                    fx.position_m[i] = p[i];
                    fx.velocity_m_s[i] = vel[i];
                }
                fx.position_std_m = 0.05f;
                fx.velocity_std_m_s = 0.05f;
                fx.valid = true;
                fix.publish(fx);
            }
            est.update();
        }
    }
    float yaw_error(float t) const {
        const msg::VehicleAttitude& a = att.latest();
        Eigen::Quaternionf q(a.q[0], a.q[1], a.q[2], a.q[3]);
        Eigen::Quaternionf truth(Eigen::AngleAxisf(yaw_at(t), Eigen::Vector3f::UnitZ()));
        return q.angularDistance(truth);
    }
};

}  // namespace

TEST(EstimatorModule, HeadingIsFoundFromTheFixWhileTurning) {
    CircleRig rig;
    ASSERT_TRUE(rig.est.params_ok());
    float t = 0.f;
    rig.run(1.f, t);
    // The estimate started at yaw 0 while the truth is pi/2 + w t: a large initial error.
    EXPECT_GT(rig.yaw_error(t), 1.f);
    rig.run(90.f, t);
    // What is left is the aiding's low-pass seen on a turning vector plus a little learnt bias.
    EXPECT_LT(rig.yaw_error(t), 0.05f);
    const msg::VehicleLocalPosition& lp = rig.pos.latest();
    ASSERT_TRUE(lp.valid);
    EXPECT_NEAR(std::hypot(lp.position_m[0], lp.position_m[1]), rig.r, 0.1f);
    EXPECT_NEAR(std::hypot(lp.velocity_m_s[0], lp.velocity_m_s[1]), rig.v, 0.1f);
}

TEST(EstimatorModule, PublishesAttitudeAtImuRateAndPositionOnlyAfterAFix) {
    core::ParamRegistry params;
    core::Topic<msg::SensorImu> imu{"sensor_imu"};
    core::Topic<msg::SensorPositionFix> fix{"sensor_position_fix"};
    core::Topic<msg::VehicleAttitude> att{"vehicle_attitude"};
    core::Topic<msg::VehicleLocalPosition> pos{"vehicle_local_position"};
    estimator::EstimatorModule est{params, imu, fix, att, pos};
    for (int k = 0; k < 100; ++k) {
        msg::SensorImu s;
        s.timestamp_us = static_cast<uint64_t>(k) * 4000u;
        s.accel_m_s2[2] = -kG;
        imu.publish(s);
        est.update();
    }
    EXPECT_EQ(att.generation(), 99u);  // the first sample aligns
    EXPECT_EQ(pos.generation(), 0u);
    EXPECT_NE(params.find("EKF_ACC_NOISE").valid(), false);
}
