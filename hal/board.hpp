#pragma once

#include "hal/camera.hpp"
#include "hal/can_network.hpp"
#include "hal/can_sensors.hpp"
#include "hal/clock.hpp"
#include "hal/gimbal.hpp"
#include "hal/imu.hpp"
#include "hal/magnetometer.hpp"
#include "hal/motors.hpp"
#include "hal/param_store.hpp"
#include "hal/position_fix.hpp"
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

// What the firmware has from power-up, before its parameters are read: time, the console and the
// parameter store. A board's main() (or the SITL's) hands it to the application at construction.
struct Platform {
    Clock& clock;
    Serial& console;
    ParamStore& param_store;
    const char* name = "unnamed board";  // printed in the boot banner
};

// The devices the firmware senses and drives, chosen once the parameters are loaded (a CAN
// driver needs its node- and subject-IDs) and handed to the application when it starts.
// can_status may be null on a board without a CAN network, telemetry on one without a downlink,
// magnetometer on one without a compass (the estimator then has no heading reference), mavlink
// on one without a ground-station link.
struct Devices {
    Imu& imu;
    PositionFix& position_fix;
    Motors& motors;
    Camera& camera;
    Gimbal& gimbal;
    IoService& io;
    CanNetworkStatus* can_status = nullptr;
    Telemetry* telemetry = nullptr;
    Magnetometer* magnetometer = nullptr;
    CanSensors sensors = {};  // the registered CAN sensors (hal/can_sensors.hpp), each null when absent
    // The ground-station link (MAVLink), null on a vehicle without one. mavlink_datagrams: it
    // carries datagrams (UDP), handed out in pieces, the last piece of each being a read() that
    // returns less than was asked (0 when it ended exactly): a frame open there was cut off.
    Serial* mavlink = nullptr;
    bool mavlink_datagrams = false;
};

}  // namespace hal
