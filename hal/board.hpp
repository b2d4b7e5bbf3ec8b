#pragma once

#include "hal/camera.hpp"
#include "hal/can_network.hpp"
#include "hal/clock.hpp"
#include "hal/gimbal.hpp"
#include "hal/imu.hpp"
#include "hal/magnetometer.hpp"
#include "hal/motors.hpp"
#include "hal/param_store.hpp"
#include "hal/position_fix.hpp"
#include "hal/range_finder.hpp"
#include "hal/serial.hpp"
#include "hal/telemetry.hpp"

namespace hal {

// Services a board's drivers once per I/O task run: drains CAN receive queues into the drivers,
// sends due outputs (heartbeat, gimbal command), checks timeouts.
class IoService {
public:
    virtual ~IoService() = default;
    virtual void service(uint64_t now_us) = 0;
};

// Everything the firmware may touch, chosen by a board's main() (or the SITL's). can_status may
// be null on a board without a CAN network, telemetry on one without a downlink, magnetometer on
// one without a compass (the estimator then has no heading reference). The magnetometer comes
// last so that a board without one can leave it out of its initialiser.
struct Board {
    Clock& clock;
    Serial& console;
    ParamStore& param_store;
    Imu& imu;
    PositionFix& position_fix;
    Motors& motors;
    Camera& camera;
    RangeFinder& range_finder;
    Gimbal& gimbal;
    IoService& io;
    CanNetworkStatus* can_status;
    Telemetry* telemetry;
    const char* name = "unnamed board";  // printed in the boot banner
    Magnetometer* magnetometer = nullptr;
};

}  // namespace hal
