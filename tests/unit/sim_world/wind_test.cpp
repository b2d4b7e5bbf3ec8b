#include "sim_host/world/wind.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim_host/world/quadrotor.hpp"
#include "sim_host/world/sim_params.hpp"
#include "sim_host/world/simulation.hpp"
#include "sim_host/world/world.hpp"

namespace {

using sim::Vec3;

TEST(SimWind, DirectionIsWhereTheWindComesFrom) {
    sim::WindConfig w;
    w.speed_m_s = 5;
    w.direction_deg = 0;  // from the north: the air moves south
    EXPECT_NEAR(w.velocity_ned().x(), -5.0, 1e-12);
    EXPECT_NEAR(w.velocity_ned().y(), 0.0, 1e-12);
    w.direction_deg = 270;  // from the west: the air moves east
    EXPECT_NEAR(w.velocity_ned().x(), 0.0, 1e-9);
    EXPECT_NEAR(w.velocity_ned().y(), 5.0, 1e-12);
    EXPECT_EQ(w.velocity_ned().z(), 0.0);
}

// A level vehicle at hover throttle in a wind from the west: only the drag acts horizontally,
// m dv/dt = c (w - v), so v(t) = w (1 - exp(-c t / m)) and it drifts with the air in the end.
TEST(SimWind, LevelHoverDriftsWithTheAirAsTheClosedForm) {
    sim::World world{sim::WorldConfig{}};
    sim::Quadrotor quad(world, sim::QuadrotorConfig{});
    const auto& c = quad.config();
    const double hover = c.mass_kg * 9.80665 / (4 * c.thrust_max_n);
    sim::VehicleState start;
    start.position_ned = Vec3(0, 0, -50);
    quad.reset(start, hover);
    hal::MotorCommand cmd;
    cmd.armed = true;
    for (float& t : cmd.throttle) t = static_cast<float>(hover);
    quad.set_command(cmd);
    sim::WindConfig wind;
    wind.speed_m_s = 5;
    wind.direction_deg = 270;
    quad.set_wind(wind.velocity_ned());

    const double tau = c.mass_kg / c.drag_xy_n_s_m;  // 6 s
    const int steps_per_tau = static_cast<int>(std::lround(tau / world.dt()));
    for (int k = 1; k <= 3; ++k) {
        for (int i = 0; i < steps_per_tau; ++i) {
            quad.apply_forces(world.dt());
            world.step();
            quad.after_step(world.dt());
        }
        const auto s = quad.state();
        const double expected = 5.0 * (1.0 - std::exp(-static_cast<double>(k)));
        EXPECT_NEAR(s.velocity_ned.y(), expected, 2e-3) << k << " time constants";
        EXPECT_NEAR(s.velocity_ned.x(), 0.0, 1e-9);
        // Displacement: w (t - tau (1 - exp(-t / tau))).
        const double t = k * tau;
        EXPECT_NEAR(s.position_ned.y(), 5.0 * (t - tau * (1.0 - std::exp(-t / tau))), 0.02);
        EXPECT_NEAR(s.angular_velocity_frd.norm(), 0.0, 1e-9);  // drag at the centre: no torque
    }
}

TEST(SimWind, ParametersReachTheVehicle) {
    sim::SimConfig config;
    ASSERT_EQ(sim::set_sim_param_from_text(config, "SIM_WIND_SPD", "5"), sim::SimParamResult::Ok);
    ASSERT_EQ(sim::set_sim_param_from_text(config, "SIM_WIND_DIR", "90"), sim::SimParamResult::Ok);
    sim::Simulation sim(config, 1);
    EXPECT_NEAR(sim.quadrotor().wind().y(), -5.0, 1e-9);  // from the east, towards the west
    sim::SimConfig still;
    sim::Simulation calm(still, 1);
    EXPECT_EQ(calm.quadrotor().wind().norm(), 0.0);
}

}  // namespace
