#pragma once
#include <cstdint>

#include "hal/battery.hpp"
#include "sim_host/world/profiled.hpp"

namespace sim {

// A lithium-polymer flight pack (Iris-class: 3S, 5.1 Ah). Its state is the charge drawn; the
// open-circuit voltage per cell follows a fixed discharge curve of the state of charge, and the
// terminal voltage sags under load by the internal resistance: V = E - I R with I = P / V, the
// propulsion's electrical power P. Solved for V: V = (E + sqrt(E^2 - 4 P R)) / 2, the stable
// root; where E^2 < 4 P R the pack cannot deliver P at all and gives its most, E / 2 at
// I = E / (2 R). The energy left is the integral of the open-circuit voltage over the charge
// left (what a battery monitor's coulomb counting and its cell model report).
//
// Power: each rotor's induced power from momentum theory, T^1.5 / sqrt(2 rho A), divided by the
// propulsion efficiency (figure of merit times motor and ESC), plus the avionics' constant draw.
// With the defaults the hover (4 x 3.68 N) takes 160 W for the rotors and 9 W for the avionics:
// about 15 A at 11.4 V, some 20 minutes on a full pack.
//
// Below the cut-off voltage per cell (under load) the ESCs stop their motors, as their
// low-voltage protection does: cut_off() says so and the vehicle loses its thrust. Nothing here
// draws a random number.
struct BatteryConfig {
    int cells = 3;                  // SIM_BAT_CELLS, in series
    double capacity_ah = 5.1;       // SIM_BAT_CAP_AH
    double initial_charge = 1.0;    // SIM_BAT_SOC0: state of charge at start, 0..1
    double resistance_ohm = 0.03;   // SIM_BAT_R: the pack's internal resistance
    double avionics_a = 0.8;        // SIM_BAT_AVION_A: flight controller, sensors, camera, gimbal
    double efficiency = 0.5;        // SIM_BAT_EFF: electrical power to induced power
    double rotor_radius_m = 0.127;  // SIM_BAT_PROP_R: a 10-inch propeller
    double air_density_kg_m3 = 1.225;
    double cut_off_cell_v = 3.0;  // SIM_BAT_CUT_V: ESC low-voltage cut-off, per cell under load
    double rate_hz = 10.0;        // SIM_BAT_RATE: the monitor's publication rate (0 = off)
};

// The open-circuit voltage of one cell at a state of charge (0..1, clamped).
double cell_open_circuit_v(double state_of_charge);
// The energy one cell of capacity_ah holds between empty and state_of_charge, in joule.
double cell_energy_j(double state_of_charge, double capacity_ah);

class BatteryModel {
public:
    explicit BatteryModel(const BatteryConfig& config);

    // Advances by dt under the given rotor thrusts (N); true when a monitor sample is due, then
    // written to out, stamped now_us.
    SIM_PROFILED bool step(uint64_t now_us, double dt_s, const double (&rotor_thrust_n)[4], hal::BatterySample& out);

    double state_of_charge() const { return soc_; }
    double terminal_voltage_v() const { return voltage_v_; }
    double current_a() const { return current_a_; }
    double drawn_ah() const { return drawn_ah_; }
    double lowest_voltage_v() const { return lowest_v_; }
    bool cut_off() const { return cut_off_; }
    // The power drawn at these thrusts (W), as step() computes it.
    double electrical_power_w(const double (&rotor_thrust_n)[4]) const;
    const BatteryConfig& config() const { return config_; }

private:
    // Terminal voltage and current at this power, the pack's open-circuit voltage being e.
    void settle(double power_w, double e);

    BatteryConfig config_;
    double soc_ = 1.0;
    double voltage_v_ = 0.0;
    double current_a_ = 0.0;
    double drawn_ah_ = 0.0;
    double lowest_v_ = 0.0;
    bool cut_off_ = false;
    uint64_t next_sample_us_ = 0;
    double induced_w_per_n15_ = 0.0;  // 1 / sqrt(2 rho A): induced power per N^1.5 of thrust
    double full_energy_j_ = 0.0;      // of the whole pack, fixed by its cells and capacity
};

}  // namespace sim
