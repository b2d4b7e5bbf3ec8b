// Prints how many physics steps per second this machine runs: the bare world (ODE, ground,
// hovering quadrotor) and the full Simulation (platform, truck, all sensors). A measurement for
// the README and reports, not a test: nothing is asserted.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "sim_host/world/simulation.hpp"

namespace {

template <typename Step>
double steps_per_second(int steps, Step&& step) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) step();
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
    return steps / wall.count();
}

hal::MotorCommand hover() {
    hal::MotorCommand c;
    c.armed = true;
    for (float& t : c.throttle) t = 0.5f;
    return c;
}

}  // namespace

int main(int argc, char** argv) {
    const int steps = argc > 1 ? std::atoi(argv[1]) : 50000;
    if (steps <= 0) {
        std::fprintf(stderr, "usage: %s [STEPS]\n", argv[0]);
        return 2;
    }

    sim::World world(sim::WorldConfig{});
    sim::Quadrotor quad(world, sim::QuadrotorConfig{});
    sim::VehicleState s;
    s.position_ned = sim::Vec3(0, 0, -10);
    quad.reset(s, 0.5);
    quad.set_command(hover());
    const double bare = steps_per_second(steps, [&] {
        quad.apply_forces(world.dt());
        world.step();
        quad.after_step(world.dt());
    });

    sim::SimConfig config;
    config.start.altitude_m = 3.0;  // within sonar range, so every ray is cast and hits
    config.start.throttle = 0.5;
    sim::Simulation simulation(config, 1);
    simulation.set_motor_command(hover());
    const double full = steps_per_second(steps, [&] { simulation.step(); });

    const double dt = world.dt();
    std::printf("bare world:      %.0f steps/s (%.0fx real time at %.0f us/step)\n", bare,
                bare * dt, dt * 1e6);
    std::printf("full simulation: %.0f steps/s (%.0fx real time)\n", full, full * dt);
    return 0;
}
