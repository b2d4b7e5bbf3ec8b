#include <gtest/gtest.h>

#include <cmath>

#include "drivers/cyphal_types/actuator_setpoint.hpp"
#include "drivers/esc/cyphal_motors.hpp"
#include "two_nodes.hpp"

namespace {

// The ESC side, as the simulator's ESC node would see the traffic.
struct EscListener {
    cyphal::ActuatorSetpoint4 last;
    int setpoints = 0;
    cyphal::Readiness readiness = cyphal::Readiness::Sleep;
    int readiness_msgs = 0;
    static void on_sp(void* c, const cyphal::Transfer& t) {
        auto* self = static_cast<EscListener*>(c);
        self->last = cyphal::deserialize_actuator_setpoint4(t.payload, t.size);
        ++self->setpoints;
    }
    static void on_ready(void* c, const cyphal::Transfer& t) {
        auto* self = static_cast<EscListener*>(c);
        self->readiness = cyphal::deserialize_readiness(t.payload, t.size);
        ++self->readiness_msgs;
    }
};

struct MotorRig : TwoNodes {
    esc::CyphalMotors motors{a, esc::CyphalMotorsConfig{}};
    EscListener esc;
    MotorRig() {
        b.subscribe(1400, 8, "sp", &EscListener::on_sp, &esc);
        b.subscribe(1401, 1, "ready", &EscListener::on_ready, &esc);
    }
    void write(bool armed, float t0, float t1, float t2, float t3) {
        hal::MotorCommand c;
        c.armed = armed;
        c.throttle[0] = t0;
        c.throttle[1] = t1;
        c.throttle[2] = t2;
        c.throttle[3] = t3;
        c.timestamp_us = now;
        motors.write(c);
    }
};

}  // namespace

TEST(CyphalMotors, ArmedSetpointsArriveWithinHalfPrecision) {
    MotorRig r;
    ASSERT_TRUE(r.motors.ready());
    r.motors.service(r.now);
    r.write(true, 0.5f, 0.51f, 0.123f, 1.0f);
    r.run_ms(3);
    ASSERT_EQ(r.esc.setpoints, 1);
    const float expect[4] = {0.5f, 0.51f, 0.123f, 1.0f};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.esc.last.value[i], expect[i], expect[i] / 1024.f) << i;
}

TEST(CyphalMotors, DisarmedOrInvalidThrottleGoesOutAsSafe) {
    MotorRig r;
    r.write(false, 0.7f, 0.7f, 0.7f, 0.7f);
    r.run_ms(3);
    for (float v : r.esc.last.value) EXPECT_EQ(v, 0.f);
    r.write(true, NAN, -0.3f, 1.7f, 0.2f);
    r.run_ms(3);
    EXPECT_EQ(r.esc.last.value[0], 0.f);
    EXPECT_EQ(r.esc.last.value[1], 0.f);
    EXPECT_EQ(r.esc.last.value[2], 1.f);
}

TEST(CyphalMotors, ReadinessAtTenHertzFollowsArming) {
    MotorRig r;
    r.motors.service(r.now);
    for (int k = 0; k < 1000; ++k) {  // one second
        r.motors.service(r.now);
        r.run_ms(1);
    }
    EXPECT_EQ(r.esc.readiness, cyphal::Readiness::Standby);
    EXPECT_NEAR(r.esc.readiness_msgs, 10, 1);
    r.write(true, 0.5f, 0.5f, 0.5f, 0.5f);
    r.motors.service(r.now);
    r.run_ms(2);
    EXPECT_EQ(r.esc.readiness, cyphal::Readiness::Engaged);  // at once, not at the next period
}
