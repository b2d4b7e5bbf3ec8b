#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace test_support {

constexpr float kG = 9.80665f;

// An Iris-like rigid body for closed-loop tests: 1.5 kg, 0.25 m arms at 45 degrees, motors with
// linear throttle -> thrust (hover at 0.5), drag torque 0.016 m per newton, first-order motor lag,
// and flat ground at z = 0 (or a floor height) that stops it.
struct RigidBody {
    float mass = 1.5f, arm = 0.25f, km = 0.016f, tau = 0.02f;
    Eigen::Vector3f inertia = Eigen::Vector3f(0.029f, 0.029f, 0.055f);
    float max_thrust = 1.5f * kG / (4 * 0.5f);
    float floor_z = 0.f;
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero(), w = Eigen::Vector3f::Zero();
    Eigen::Vector3f a = Eigen::Vector3f::Zero();
    Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
    Eigen::Vector4f motor = Eigen::Vector4f::Zero();
    bool on_ground = false;

    void step(const Eigen::Vector4f& throttle, float dt) {
        motor += (throttle - motor) * (dt / tau);
        // Positions x, y and spin (+1 CCW reaction pushes body yaw positive) for motors 1..4.
        const float d = arm * std::sqrt(0.5f);
        const float xs[4] = {d, -d, d, -d}, ys[4] = {d, -d, -d, d}, spin[4] = {1.f, 1.f, -1.f, -1.f};
        Eigen::Vector3f torque = Eigen::Vector3f::Zero();
        float thrust = 0.f;
        for (int i = 0; i < 4; ++i) {
            const float f = motor(i) * max_thrust;
            thrust += f;
            torque += Eigen::Vector3f(xs[i], ys[i], 0.f).cross(Eigen::Vector3f(0.f, 0.f, -f));
            torque.z() += spin[i] * km * f;
        }
        a = q * Eigen::Vector3f(0.f, 0.f, -thrust / mass) + Eigen::Vector3f(0.f, 0.f, kG);
        if (on_ground && a.z() >= 0.f) {
            // Resting on the ground: no motion, no rotation.
            a.setZero();
            v.setZero();
            w.setZero();
            return;
        }
        on_ground = false;
        const Eigen::Vector3f wdot = (torque - w.cross(inertia.cwiseProduct(w))).cwiseQuotient(inertia);
        w += wdot * dt;
        if (w.norm() > 0.f) q = (q * Eigen::Quaternionf(Eigen::AngleAxisf(w.norm() * dt, w.normalized()))).normalized();
        v += a * dt;
        p += v * dt;
        if (p.z() >= floor_z) {
            p.z() = floor_z;
            v.setZero();
            w.setZero();
            a.setZero();
            on_ground = true;
        }
    }
};

}  // namespace test_support
