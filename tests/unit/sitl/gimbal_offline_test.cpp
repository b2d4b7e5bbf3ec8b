// SIM_GMB_OFF_*: in the SITL an offline gimbal says nothing on the bus (no status, no heartbeat)
// for the window, and speaks again after it.
#include <vector>

#include <gtest/gtest.h>

#include "sim_host/can/frame_sink.hpp"
#include "sim_host/sitl/sitl_vehicle.hpp"

namespace {

// Sim times at which frames from one Cyphal node (source node-ID: the CAN ID's low 7 bits) crossed.
class NodeFrames : public simcan::FrameSink {
public:
    NodeFrames(const sitl::SitlVehicle& vehicle, uint32_t node_id) : vehicle_(vehicle), node_id_(node_id) {}
    void write(const hal::CanFrame& frame) override {
        if ((frame.id & 0x7Fu) == node_id_) times_s.push_back(vehicle_.sim().time_s());
    }
    std::vector<double> times_s;

private:
    const sitl::SitlVehicle& vehicle_;
    uint32_t node_id_;
};

TEST(SitlGimbalOffline, NoFrameFromTheGimbalInTheWindow) {
    sitl::VehicleSetup setup;
    setup.sim_config.gimbal.offline = {1.0, 2.0};
    sitl::SitlVehicle vehicle(setup);
    NodeFrames frames(vehicle, simcan::SimGimbalNodeConfig{}.node_id);
    vehicle.bus().add_tap(frames);
    while (vehicle.sim().time_s() < 4.0) vehicle.tick();
    int before = 0, in = 0, after = 0;
    for (double t : frames.times_s) {
        if (t < 1.0) ++before;
        // The tick that finds it offline may still carry what was queued before.
        else if (t >= 1.0 + 0.004 && t < 3.0) ++in;
        else if (t >= 3.0 + 0.004) ++after;
    }
    EXPECT_GT(before, 40);  // 50 Hz status and a heartbeat
    EXPECT_EQ(in, 0);
    EXPECT_GT(after, 40);
}

}  // namespace
