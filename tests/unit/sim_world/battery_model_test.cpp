#include <gtest/gtest.h>

#include <cmath>

#include "sim_host/world/battery_model.hpp"

namespace {

constexpr double kNoThrust[4] = {0, 0, 0, 0};

// Runs the model for `seconds` at a 2 ms step under constant thrusts.
void run(sim::BatteryModel& m, double seconds, const double (&thrust)[4]) {
    hal::BatterySample s;
    const int steps = static_cast<int>(std::lround(seconds / 0.002));
    for (int k = 1; k <= steps; ++k) m.step(static_cast<uint64_t>(k) * 2000u, 0.002, thrust, s);
}

}  // namespace

TEST(BatteryModel, OpenCircuitCurveIsThePiecewiseLinearTable) {
    EXPECT_DOUBLE_EQ(sim::cell_open_circuit_v(1.0), 4.2);
    EXPECT_DOUBLE_EQ(sim::cell_open_circuit_v(0.0), 3.0);
    EXPECT_NEAR(sim::cell_open_circuit_v(0.5), 3.80, 1e-12);    // half-way 3.75 .. 3.85
    EXPECT_NEAR(sim::cell_open_circuit_v(0.15), 3.575, 1e-12);  // half-way 3.50 .. 3.65
    EXPECT_DOUBLE_EQ(sim::cell_open_circuit_v(1.7), 4.2);       // clamped
}

// By hand, the trapezoids of the table: 0.05*3.15 + 0.05*3.4 + 0.1*3.575 + 0.2*3.7 + 0.2*3.8 +
// 0.2*3.925 + 0.2*4.1 = 3.79 V (per unit of charge), so 1 Ah of cell holds 3.79 * 3600 J.
TEST(BatteryModel, EnergyIsTheCurvesIntegralByHandAndByQuadrature) {
    EXPECT_NEAR(sim::cell_energy_j(1.0, 1.0), 3.79 * 3600.0, 1e-6);
    EXPECT_DOUBLE_EQ(sim::cell_energy_j(0.0, 1.0), 0.0);
    // A second method at an arbitrary charge: the midpoint rule over a fine grid.
    const double soc = 0.337;
    const int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += sim::cell_open_circuit_v((i + 0.5) * soc / n) * soc / n;
    EXPECT_NEAR(sim::cell_energy_j(soc, 5.1), sum * 5.1 * 3600.0, 1e-3);
}

// Momentum theory by hand: a 0.127 m propeller sweeps pi 0.127^2 = 0.050671 m^2; at 4 N each
// rotor needs 4^1.5 / sqrt(2 * 1.225 * 0.050671) = 8 / 0.352341 = 22.705 W induced; four at an
// efficiency of 0.5 draw 181.64 W.
TEST(BatteryModel, PropulsionPowerFromMomentumTheory) {
    sim::BatteryModel m{sim::BatteryConfig{}};
    const double four_newton[4] = {4, 4, 4, 4};
    EXPECT_NEAR(m.electrical_power_w(four_newton), 181.64, 0.02);
    const double one_rotor[4] = {4, 0, 0, 0};
    EXPECT_NEAR(m.electrical_power_w(one_rotor), 181.64 / 4, 0.01);
}

// Under load the terminal voltage is the stable root of V (E - V) / R = P: the current it gives
// (E - V) / R times V is the power asked, and the sag E - V is I R.
TEST(BatteryModel, VoltageSagsByTheCurrentThroughTheResistance) {
    sim::BatteryConfig c;
    c.resistance_ohm = 0.05;
    sim::BatteryModel m{c};
    const double hover[4] = {3.68, 3.68, 3.68, 3.68};
    hal::BatterySample s;
    m.step(2000, 0.002, hover, s);
    const double e = 3 * sim::cell_open_circuit_v(m.state_of_charge());
    const double p = m.electrical_power_w(hover) + c.avionics_a * e;
    EXPECT_NEAR(m.current_a() * m.terminal_voltage_v(), p, 0.5);  // E moved by one step's charge
    EXPECT_NEAR(e - m.terminal_voltage_v(), m.current_a() * c.resistance_ohm, 1e-3);
    EXPECT_GT(m.terminal_voltage_v(), 0.5 * e);  // the stable root, not the collapsed one
    EXPECT_NEAR(s.voltage_v, m.terminal_voltage_v(), 1e-4);
}

// Coulomb counting, closed form: with no resistance and only the avionics, the current is
// avionics_a exactly, and an hour draws avionics_a ampere-hours.
TEST(BatteryModel, ChargeDrawnIsTheCurrentsIntegral) {
    sim::BatteryConfig c;
    c.resistance_ohm = 0.0;
    c.avionics_a = 0.8;
    c.capacity_ah = 4.0;
    sim::BatteryModel m{c};
    run(m, 3600.0, kNoThrust);
    EXPECT_NEAR(m.drawn_ah(), 0.8, 1e-6);
    EXPECT_NEAR(m.state_of_charge(), 1.0 - 0.8 / 4.0, 1e-6);
}

TEST(BatteryModel, MonitorReportsTheEnergyLeftAtItsRate) {
    sim::BatteryConfig c;
    c.rate_hz = 10.0;
    c.initial_charge = 0.6;
    sim::BatteryModel m{c};
    hal::BatterySample s;
    int samples = 0;
    for (int k = 1; k <= 500; ++k) samples += m.step(static_cast<uint64_t>(k) * 2000u, 0.002, kNoThrust, s) ? 1 : 0;
    EXPECT_EQ(samples, 10);  // one second at 10 Hz
    EXPECT_NEAR(s.full_energy_j, 3 * 3.79 * 3600.0 * 5.1, 1.0);
    EXPECT_NEAR(s.energy_j, 3 * sim::cell_energy_j(m.state_of_charge(), 5.1), 1.0);
    EXPECT_LT(hal::remaining_fraction(s), 0.6);  // the knee: 60 % of the charge is less of the energy
}

// Flown flat, the pack's voltage under the hover's load falls below the ESCs' cut-off before the
// charge is gone, and the cut-off stays (the ESCs do not restart when the sag recovers).
TEST(BatteryModel, LowVoltageCutOffLatches) {
    sim::BatteryConfig c;
    c.capacity_ah = 0.05;  // a few seconds of hover
    sim::BatteryModel m{c};
    const double hover[4] = {3.68, 3.68, 3.68, 3.68};
    run(m, 5.0, hover);
    EXPECT_FALSE(m.cut_off());
    for (int k = 0; k < 600 && !m.cut_off(); ++k) run(m, 0.1, hover);
    ASSERT_TRUE(m.cut_off());
    EXPECT_GT(m.state_of_charge(), 0.0);  // the sag, not the charge, ends the flight
    EXPECT_LT(m.lowest_voltage_v(), 3 * c.cut_off_cell_v);
    run(m, 1.0, hover);  // unloaded now, its voltage recovers; the motors stay off
    EXPECT_TRUE(m.cut_off());
}
