// The barometer end to end in the SITL, by its registration alone: the simulator's model, then in
// the direct SITL its latch and with --vehicle-bus its CAN node and the flight controller's driver,
// the topic sensor_baro and `listener`.
#include <string>

#include <gtest/gtest.h>

#include "sim_host/sitl/sitl_vehicle.hpp"
#include "sim_host/world/baro_model.hpp"

namespace {

void fly_one_second_and_check(bool vehicle_bus) {
    sitl::VehicleSetup setup;
    setup.vehicle_bus = vehicle_bus;
    setup.sim_config.baro.field_altitude_m = 1000.0;
    sitl::SitlVehicle vehicle(setup);
    while (vehicle.sim().time_s() < 1.0) vehicle.tick();
    const auto& topic = vehicle.firmware().stack().topics().sensor_baro;
    // 50 Hz: 50 samples in the second, the last few still in flight on the bus.
    EXPECT_GE(topic.generation(), 45u);
    EXPECT_LE(topic.generation(), 51u);
    const hal::BaroSample& s = topic.latest();
    // On the ground, 1000 m up: the ISA's 89874.6 Pa within the noise (1 Pa) and the drift.
    EXPECT_NEAR(s.pressure_pa, 89874.6, 6.0);
    EXPECT_NEAR(s.temperature_k, 281.65 + 5.0, 0.3);
    EXPECT_EQ(s.pressure_var_pa2, 1.f);
    EXPECT_NEAR(static_cast<double>(s.timestamp_us) * 1e-6, 1.0, 0.05);
    vehicle.command("listener sensor_baro 1");
    const std::string out = vehicle.console_tail();
    EXPECT_NE(out.find("sensor_baro #"), std::string::npos) << out;
    EXPECT_NE(out.find("pressure_pa"), std::string::npos) << out;
    EXPECT_NE(out.find("temperature_k"), std::string::npos) << out;
}

}  // namespace

TEST(SitlBaro, ReachesItsTopicInTheDirectSitl) { fly_one_second_and_check(false); }

TEST(SitlBaro, ReachesItsTopicOverTheVehicleBus) { fly_one_second_and_check(true); }
