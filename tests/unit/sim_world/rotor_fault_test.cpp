// One rotor losing thrust: in its window, its steady thrust is the fraction times what the
// command asks (thrust_max * throttle, the ESC's linearised law); the others are untouched.
#include <gtest/gtest.h>

#include "sim_host/world/simulation.hpp"

namespace {

TEST(SimRotorFault, ThrustIsTheFractionOfTheCommandedInTheWindow) {
    sim::SimConfig c;
    c.vehicle.rotor_fault.rotor = 3;
    c.vehicle.rotor_fault.fraction = 0.7;
    c.vehicle.rotor_fault.window = {0.5, 1.0};
    sim::Simulation sim(c, 1);
    sim::VehicleState high;
    high.position_ned = sim::Vec3(0, 0, -100);
    sim.reset_vehicle(high, 0.4);
    hal::MotorCommand cmd;
    cmd.armed = true;
    for (float& t : cmd.throttle) t = 0.4f;
    sim.set_motor_command(cmd);
    const double commanded = c.vehicle.thrust_max_n * 0.4f;
    auto run_to = [&](double t_s) {
        while (sim.time_s() < t_s - 1e-9) sim.step();
    };
    run_to(0.4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(sim.quadrotor().rotor_thrust(i), commanded, 1e-6) << i;
    run_to(1.4);
    EXPECT_NEAR(sim.quadrotor().rotor_thrust(2), 0.7 * commanded, 1e-6);
    for (int i : {0, 1, 3}) EXPECT_NEAR(sim.quadrotor().rotor_thrust(i), commanded, 1e-6) << i;
    run_to(1.6);
    EXPECT_NEAR(sim.quadrotor().rotor_thrust(2), commanded, 1e-6);
}

}  // namespace
