#include "sim_host/world/sim_params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>

namespace sim {

namespace {

#define SIM_PARAM(NAME, FIELD, DEF, MIN, MAX, UNIT, DESC)                                   \
    SimParamDef {                                                                           \
        NAME, DEF, MIN, MAX, std::is_integral_v<std::decay_t<decltype(SimConfig{}.FIELD)>>, \
            UNIT, DESC, [](const SimConfig& c) { return static_cast<double>(c.FIELD); },    \
            [](SimConfig& c, double v) {                                                    \
                c.FIELD = static_cast<std::decay_t<decltype(c.FIELD)>>(v);                  \
            }                                                                               \
    }

const SimParamDef kTable[] = {
    SIM_PARAM("SIM_DT_US", world.step_us, 2000, 500, 10000, "us", "physics step"),
    SIM_PARAM("SIM_FRICTION", world.contact.friction, 1.0f, 0.0f, 5.0f, "", "contact friction coefficient"),
    SIM_PARAM("SIM_MASS", vehicle.mass_kg, 1.5f, 0.3f, 10.0f, "kg", "vehicle mass"),
    SIM_PARAM("SIM_ARM", vehicle.arm_m, 0.25f, 0.05f, 1.0f, "m", "centre to rotor axis"),
    SIM_PARAM("SIM_IXX", vehicle.inertia_kg_m2.x(), 0.029125f, 0.001f, 1.0f, "kg m^2", "roll moment of inertia"),
    SIM_PARAM("SIM_IYY", vehicle.inertia_kg_m2.y(), 0.029125f, 0.001f, 1.0f, "kg m^2", "pitch moment of inertia"),
    SIM_PARAM("SIM_IZZ", vehicle.inertia_kg_m2.z(), 0.055225f, 0.001f, 1.0f, "kg m^2", "yaw moment of inertia"),
    SIM_PARAM("SIM_THRUST_MAX", vehicle.thrust_max_n, 7.355f, 0.5f, 100.0f, "N", "thrust of one rotor at full throttle (hover = m g / 4 / this)"),
    SIM_PARAM("SIM_MOT_TAU", vehicle.motor_tau_s, 0.02f, 0.001f, 0.5f, "s", "rotor speed time constant"),
    SIM_PARAM("SIM_MOT_KM", vehicle.torque_per_thrust_m, 0.016f, 0.0f, 0.1f, "m", "rotor drag torque per newton of thrust"),
    SIM_PARAM("SIM_DRAG_XY", vehicle.drag_xy_n_s_m, 0.25f, 0.0f, 5.0f, "N s/m", "linear drag along body x and y"),
    SIM_PARAM("SIM_DRAG_Z", vehicle.drag_z_n_s_m, 0.35f, 0.0f, 5.0f, "N s/m", "linear drag along body z"),
    SIM_PARAM("SIM_DRAG_ANG", vehicle.angular_drag_n_m_s, 0.005f, 0.0f, 0.1f, "N m s/rad", "rotational damping"),
    SIM_PARAM("SIM_ROT_FAIL_N", vehicle.rotor_fault.rotor, 1, 1, 4, "", "rotor that loses thrust (1-4, as the motor outputs are numbered)"),
    SIM_PARAM("SIM_ROT_FAIL_F", vehicle.rotor_fault.fraction, 0.7f, 0.0f, 1.0f, "", "share of its thrust that rotor keeps"),
    SIM_PARAM("SIM_ROT_FAIL_S", vehicle.rotor_fault.window.start_s, -1.0f, -1.0f, 100000.0f, "s", "the rotor loses thrust from then (< 0 never)"),
    SIM_PARAM("SIM_ROT_FAIL_D", vehicle.rotor_fault.window.duration_s, 100000.0f, 0.0f, 100000.0f, "s", "rotor thrust loss duration"),
    SIM_PARAM("SIM_WIND_SPD", wind.speed_m_s, 0.0f, 0.0f, 30.0f, "m/s", "steady wind speed (acts through the drag)"),
    SIM_PARAM("SIM_WIND_DIR", wind.direction_deg, 0.0f, -180.0f, 360.0f, "deg", "direction the wind comes from (from north, towards east)"),
    SIM_PARAM("SIM_WIND_TURB", wind.turbulence_w20_m_s, 0.0f, 0.0f, 30.0f, "m/s", "Dryden turbulence: wind speed at 6 m (20 ft) setting its intensities (0 = off; light 7.7, moderate 15, severe 23)"),
    SIM_PARAM("SIM_HOME_X", start.north_m, 0.0f, -1000.0f, 1000.0f, "m", "vehicle start, north"),
    SIM_PARAM("SIM_HOME_Y", start.east_m, 0.0f, -1000.0f, 1000.0f, "m", "vehicle start, east"),
    SIM_PARAM("SIM_HOME_ALT", start.altitude_m, 0.0f, 0.0f, 500.0f, "m", "vehicle start height above ground (0 = landed)"),
    SIM_PARAM("SIM_HOME_YAW", start.yaw_rad, 0.0f, -3.1416f, 3.1416f, "rad", "vehicle start heading"),
    SIM_PARAM("SIM_PLAT_X", platform.region_north_m, 0.0f, -1000.0f, 1000.0f, "m", "platform search region centre, north"),
    SIM_PARAM("SIM_PLAT_Y", platform.region_east_m, 100.0f, -1000.0f, 1000.0f, "m", "platform search region centre, east"),
    SIM_PARAM("SIM_PLAT_AREA", platform.region_size_m, 3.0f, 0.0f, 100.0f, "m", "side of the square the platform centre is drawn in"),
    SIM_PARAM("SIM_PLAT_SIZE", platform.top_size_m, 2.0f, 0.3f, 10.0f, "m", "side of the platform's square top"),
    SIM_PARAM("SIM_PLAT_HMIN", platform.height_min_m, 0.8f, 0.05f, 4.0f, "m", "lowest platform height drawn"),
    SIM_PARAM("SIM_PLAT_HMAX", platform.height_max_m, 1.3f, 0.05f, 4.0f, "m", "highest platform height drawn"),
    SIM_PARAM("SIM_TRK_X0", truck.start_north_m, 0.0f, -1000.0f, 1000.0f, "m", "truck road start point, north"),
    SIM_PARAM("SIM_TRK_Y0", truck.start_east_m, -50.0f, -1000.0f, 1000.0f, "m", "truck road start point, east"),
    SIM_PARAM("SIM_TRK_S0", truck.start_s_m, 0.0f, 0.0f, 10000.0f, "m", "truck start along the road (arc length)"),
    SIM_PARAM("SIM_TRK_RADIUS", truck.road_radius_m, 50.0f, 5.0f, 500.0f, "m", "radius of the road's two loops"),
    SIM_PARAM("SIM_TRK_SPEED", truck.speed_m_s, 2.0f, 0.0f, 20.0f, "m/s", "truck nominal speed (0 = parked)"),
    SIM_PARAM("SIM_TRK_SPD_VAR", truck.speed_variation, 0.25f, 0.0f, 0.9f, "", "speed varies within nominal * (1 +- this)"),
    SIM_PARAM("SIM_TRK_SPD_PER", truck.speed_period_s, 40.0f, 1.0f, 1000.0f, "s", "typical period of the speed variation"),
    SIM_PARAM("SIM_TRK_LAT_MAX", truck.lateral_max_m, 1.0f, 0.0f, 5.0f, "m", "largest lateral bias from the road centre"),
    SIM_PARAM("SIM_TRK_LAT_PER", truck.lateral_period_m, 120.0f, 1.0f, 10000.0f, "m", "typical distance of one lateral swing"),
    SIM_PARAM("SIM_IMU_RATE", imu.rate_hz, 250.0f, 0.0f, 2000.0f, "Hz", "IMU sample rate (0 = off)"),
    SIM_PARAM("SIM_GYR_NOISE", imu.gyro_noise_rad_s, 0.003f, 0.0f, 1.0f, "rad/s", "gyro white noise per sample (std)"),
    SIM_PARAM("SIM_GYR_BIAS", imu.gyro_bias_rad_s, 0.002f, 0.0f, 0.5f, "rad/s", "gyro bias drawn at start (std)"),
    SIM_PARAM("SIM_GYR_RANGE", imu.gyro_range_rad_s, 34.9f, 1.0f, 100.0f, "rad/s", "gyro saturation"),
    SIM_PARAM("SIM_ACC_NOISE", imu.accel_noise_m_s2, 0.05f, 0.0f, 5.0f, "m/s^2", "accelerometer white noise per sample (std)"),
    SIM_PARAM("SIM_ACC_BIAS", imu.accel_bias_m_s2, 0.05f, 0.0f, 2.0f, "m/s^2", "accelerometer bias drawn at start (std)"),
    SIM_PARAM("SIM_ACC_RANGE", imu.accel_range_m_s2, 156.9f, 10.0f, 1000.0f, "m/s^2", "accelerometer saturation"),
    SIM_PARAM("SIM_POS_RATE", position_fix.rate_hz, 10.0f, 0.0f, 100.0f, "Hz", "position fix rate (0 = off)"),
    SIM_PARAM("SIM_POS_NOISE", position_fix.position_noise_m, 0.05f, 0.0f, 10.0f, "m", "position noise per axis (std)"),
    SIM_PARAM("SIM_VEL_NOISE", position_fix.velocity_noise_m_s, 0.05f, 0.0f, 10.0f, "m/s", "velocity noise per axis (std)"),
    SIM_PARAM("SIM_POS_DELAY", position_fix.delay_s, 0.1f, 0.0f, 0.5f, "s", "position fix latency: delivered this long after it was measured (timestamp = measurement)"),
    SIM_PARAM("SIM_POS_LOST_S", position_fix.faults.lost.start_s, -1.0f, -1.0f, 100000.0f, "s", "no position fix delivered from then (< 0 never)"),
    SIM_PARAM("SIM_POS_LOST_D", position_fix.faults.lost.duration_s, 10.0f, 0.0f, 100000.0f, "s", "position fix loss duration"),
    SIM_PARAM("SIM_POS_DEGR_S", position_fix.faults.degraded.start_s, -1.0f, -1.0f, 100000.0f, "s", "position fix noise multiplied from then (< 0 never; the reported std stays nominal)"),
    SIM_PARAM("SIM_POS_DEGR_D", position_fix.faults.degraded.duration_s, 10.0f, 0.0f, 100000.0f, "s", "degraded position fix duration"),
    SIM_PARAM("SIM_POS_DEGR_K", position_fix.faults.degraded_factor, 5.0f, 1.0f, 1000.0f, "", "degraded position fix: noise times this"),
    SIM_PARAM("SIM_POS_JUMP_S", position_fix.faults.jump.start_s, -1.0f, -1.0f, 100000.0f, "s", "position fix jumps by (SIM_POS_JUMP_N, SIM_POS_JUMP_E) from then (< 0 never)"),
    SIM_PARAM("SIM_POS_JUMP_D", position_fix.faults.jump.duration_s, 100000.0f, 0.0f, 100000.0f, "s", "position fix jump duration (then it jumps back)"),
    SIM_PARAM("SIM_POS_JUMP_N", position_fix.faults.jump_north_m, 5.0f, -1000.0f, 1000.0f, "m", "position fix jump, north"),
    SIM_PARAM("SIM_POS_JUMP_E", position_fix.faults.jump_east_m, 0.0f, -1000.0f, 1000.0f, "m", "position fix jump, east"),
    SIM_PARAM("SIM_MAG_RATE", magnetometer.rate_hz, 50.0f, 0.0f, 200.0f, "Hz", "magnetometer sample rate (0 = off)"),
    SIM_PARAM("SIM_MAG_STR", magnetometer.strength_gauss, 0.5f, 0.0f, 1.0f, "gauss", "Earth's field strength (total intensity)"),
    SIM_PARAM("SIM_MAG_DECL", magnetometer.declination_deg, 3.0f, -180.0f, 180.0f, "deg", "magnetic declination (east of true north positive)"),
    SIM_PARAM("SIM_MAG_INCL", magnetometer.inclination_deg, 60.0f, -90.0f, 90.0f, "deg", "magnetic inclination (field below the horizontal positive)"),
    SIM_PARAM("SIM_MAG_NOISE", magnetometer.noise_gauss, 0.003f, 0.0f, 0.1f, "gauss", "magnetometer white noise per axis (std)"),
    SIM_PARAM("SIM_MAG_BIAS_X", magnetometer.bias_gauss.x(), 0.02f, -1.0f, 1.0f, "gauss", "hard-iron offset, body x (forward)"),
    SIM_PARAM("SIM_MAG_BIAS_Y", magnetometer.bias_gauss.y(), -0.01f, -1.0f, 1.0f, "gauss", "hard-iron offset, body y (right)"),
    SIM_PARAM("SIM_MAG_BIAS_Z", magnetometer.bias_gauss.z(), 0.015f, -1.0f, 1.0f, "gauss", "hard-iron offset, body z (down)"),
    SIM_PARAM("SIM_MAG_DIST", magnetometer.disturbance_gauss, 0.0f, 0.0f, 2.0f, "gauss", "horizontal field near the ground, at ground level (0 = off)"),
    SIM_PARAM("SIM_MAG_DIST_H", magnetometer.disturbance_height_m, 1.0f, 0.01f, 50.0f, "m", "height at which the near-ground field has faded (linearly) to zero"),
    SIM_PARAM("SIM_MAG_DIST_AZ", magnetometer.disturbance_azimuth_deg, 90.0f, -180.0f, 180.0f, "deg", "direction of the near-ground field (from north, towards east)"),
    SIM_PARAM("SIM_MAG_EV_S", magnetometer.event.start_s, -1.0f, -1.0f, 100000.0f, "s", "a timed magnetic disturbance starts (< 0 never)"),
    SIM_PARAM("SIM_MAG_EV_D", magnetometer.event.duration_s, 10.0f, 0.0f, 100000.0f, "s", "timed magnetic disturbance duration"),
    SIM_PARAM("SIM_MAG_EV_STR", magnetometer.event_gauss, 0.3f, 0.0f, 2.0f, "gauss", "timed magnetic disturbance strength (horizontal)"),
    SIM_PARAM("SIM_MAG_EV_AZ", magnetometer.event_azimuth_deg, 90.0f, -180.0f, 180.0f, "deg", "direction of the timed disturbance (from north, towards east)"),
    SIM_PARAM("SIM_BAT_CELLS", battery.cells, 3, 1, 14, "", "battery cells in series"),
    SIM_PARAM("SIM_BAT_CAP_AH", battery.capacity_ah, 5.1f, 0.1f, 100.0f, "Ah", "battery capacity"),
    SIM_PARAM("SIM_BAT_SOC0", battery.initial_charge, 1.0f, 0.0f, 1.0f, "", "battery state of charge at start"),
    SIM_PARAM("SIM_BAT_R", battery.resistance_ohm, 0.03f, 0.0f, 1.0f, "ohm", "battery internal resistance (voltage sag under load)"),
    SIM_PARAM("SIM_BAT_AVION_A", battery.avionics_a, 0.8f, 0.0f, 10.0f, "A", "current the avionics draw"),
    SIM_PARAM("SIM_BAT_EFF", battery.efficiency, 0.5f, 0.05f, 1.0f, "", "propulsion efficiency, electrical to induced power"),
    SIM_PARAM("SIM_BAT_PROP_R", battery.rotor_radius_m, 0.127f, 0.02f, 1.0f, "m", "propeller radius (induced power)"),
    SIM_PARAM("SIM_BAT_CUT_V", battery.cut_off_cell_v, 3.0f, 0.0f, 4.2f, "V", "ESC low-voltage cut-off per cell under load: motors stop"),
    SIM_PARAM("SIM_BAT_RATE", battery.rate_hz, 10.0f, 0.0f, 100.0f, "Hz", "battery monitor publication rate (0 = no monitor)"),
    SIM_PARAM("SIM_BARO_RATE", baro.rate_hz, 50.0f, 0.0f, 200.0f, "Hz", "barometer sample rate (0 = no barometer)"),
    SIM_PARAM("SIM_BARO_ALT0", baro.field_altitude_m, 0.0f, -400.0f, 8000.0f, "m", "altitude of the ground plane above sea level (ISA)"),
    SIM_PARAM("SIM_BARO_OFF_PA", baro.offset_pa, 0.0f, -2000.0f, 2000.0f, "Pa", "barometer constant pressure error"),
    SIM_PARAM("SIM_BARO_DRIFT", baro.drift_pa_s, 0.01f, -10.0f, 10.0f, "Pa/s", "barometer pressure drift rate"),
    SIM_PARAM("SIM_BARO_NOISE", baro.noise_pa, 1.0f, 0.0f, 100.0f, "Pa", "barometer pressure noise (std)"),
    SIM_PARAM("SIM_BARO_T_OFF", baro.temp_offset_k, 5.0f, -50.0f, 50.0f, "K", "barometer temperature above the air's"),
    SIM_PARAM("SIM_BARO_T_NOISE", baro.temp_noise_k, 0.05f, 0.0f, 10.0f, "K", "barometer temperature noise (std)"),
    SIM_PARAM("SIM_SON_RATE", sonar.rate_hz, 20.0f, 0.0f, 100.0f, "Hz", "sonar rate (0 = off)"),
    SIM_PARAM("SIM_SON_MIN", sonar.min_range_m, 0.02f, 0.0f, 1.0f, "m", "sonar minimum range (dead zone below)"),
    SIM_PARAM("SIM_SON_MAX", sonar.max_range_m, 5.0f, 0.2f, 20.0f, "m", "sonar maximum range (dead zone above)"),
    SIM_PARAM("SIM_SON_RADIUS", sonar.cone_radius_m, 1.34f, 0.0f, 5.0f, "m", "sonar cone radius at maximum range"),
    SIM_PARAM("SIM_SON_NOISE", sonar.noise_m, 0.01f, 0.0f, 1.0f, "m", "sonar noise (std)"),
    SIM_PARAM("SIM_SON_RINGS", sonar.rings, 2, 0, 6, "", "rings of rays sampling the sonar cone"),
    SIM_PARAM("SIM_SON_RAYS", sonar.rays_per_ring, 8, 1, 32, "", "rays per ring"),
    SIM_PARAM("SIM_SON_DROP", sonar.faults.dropout_rate, 0.0f, 0.0f, 1.0f, "", "sonar dropout probability per reading (no echo)"),
    SIM_PARAM("SIM_SON_SPIKE", sonar.faults.spike_rate, 0.0f, 0.0f, 1.0f, "", "sonar false short echo probability per reading (uniform, min range to truth)"),
    SIM_PARAM("SIM_SON_STUCK_S", sonar.faults.stuck.start_s, -1.0f, -1.0f, 100000.0f, "s", "sonar stuck at its reading from then (< 0 never)"),
    SIM_PARAM("SIM_SON_STUCK_D", sonar.faults.stuck.duration_s, 10.0f, 0.0f, 100000.0f, "s", "sonar stuck duration"),
    SIM_PARAM("SIM_CAM_RATE", camera.rate_hz, 2.0f, 0.0f, 30.0f, "Hz", "camera capture rate (0 = off)"),
    SIM_PARAM("SIM_CAM_HFOV", camera.hfov_rad, 1.0f, 0.1f, 3.0f, "rad", "camera horizontal field of view"),
    SIM_PARAM("SIM_CAM_WIDTH", camera.width_px, 640.0f, 16.0f, 4096.0f, "px", "image width"),
    SIM_PARAM("SIM_CAM_HEIGHT", camera.height_px, 480.0f, 16.0f, 4096.0f, "px", "image height"),
    SIM_PARAM("SIM_CAM_PX_NOISE", camera.pixel_noise_px, 4.0f, 0.0f, 50.0f, "px", "detection noise on u and v (std)"),
    SIM_PARAM("SIM_CAM_D_NOISE", camera.distance_noise, 0.1f, 0.0f, 1.0f, "", "distance noise as a fraction of distance (std)"),
    SIM_PARAM("SIM_CAM_MIN", camera.min_range_m, 0.3f, 0.0f, 10.0f, "m", "nearest detectable target"),
    SIM_PARAM("SIM_CAM_MAX", camera.max_range_m, 80.0f, 1.0f, 1000.0f, "m", "farthest detectable target"),
    SIM_PARAM("SIM_CAM_DELAY", camera.delay_s, 0.1f, 0.0f, 0.5f, "s", "detection latency: delivered this long after the exposure (timestamp = exposure)"),
    SIM_PARAM("SIM_CAM_MISS", camera.faults.miss_rate, 0.0f, 0.0f, 1.0f, "", "camera missed detection probability per capture with the target in view"),
    SIM_PARAM("SIM_CAM_FALSE", camera.faults.false_rate, 0.0f, 0.0f, 1.0f, "", "camera false detection probability per capture (uniform in the image, at the ground's distance)"),
    SIM_PARAM("SIM_CAN_DROP", can.drop_rate, 0.0f, 0.0f, 1.0f, "", "CAN frame loss probability on the wire"),
    SIM_PARAM("SIM_CAN_CORRUPT", can.corrupt_rate, 0.0f, 0.0f, 1.0f, "", "CAN frame corruption caught by the CAN CRC (retried)"),
    SIM_PARAM("SIM_CAN_FLIP", can.flip_rate, 0.0f, 0.0f, 1.0f, "", "undetected CAN data bit flip probability"),
    SIM_PARAM("SIM_CAN_BABL_S", can.babble_start_s, -1.0f, -1.0f, 100000.0f, "s", "a babbling node starts (< 0 never)"),
    SIM_PARAM("SIM_CAN_BABL_D", can.babble_duration_s, 1.0f, 0.0f, 100000.0f, "s", "babbling node duration"),
    SIM_PARAM("SIM_CAN_BOFF_EP", can.bus_off_endpoint, -1, -1, 15, "", "bus endpoint forced bus-off (< 0 none; SITL 0 FC, 1 sonar, 2 gimbal)"),
    SIM_PARAM("SIM_CAN_BOFF_S", can.bus_off_at_s, 10.0f, 0.0f, 100000.0f, "s", "time of the bus-off"),
    SIM_PARAM("SIM_CAN_BOFF_MS", can.bus_off_recovery_ms, 100, 1, 60000, "ms", "bus-off duration before recovery"),
    SIM_PARAM("SIM_GMB_RATE", gimbal.rate_rad_s, 2.0f, 0.01f, 20.0f, "rad/s", "gimbal slew rate per axis"),
    SIM_PARAM("SIM_GMB_PMIN", gimbal.pitch_min_rad, -2.09439510f, -3.1416f, 0.0f, "rad", "lowest gimbal pitch (-pi/2 = down, below: tilted over nadir)"),
    SIM_PARAM("SIM_GMB_PMAX", gimbal.pitch_max_rad, 0.5f, -1.5708f, 3.1416f, "rad", "highest gimbal pitch"),
    SIM_PARAM("SIM_GMB_YMAX", gimbal.yaw_limit_rad, 3.14159265f, 0.0f, 3.1416f, "rad", "gimbal yaw limit either side"),
    SIM_PARAM("SIM_GMB_OFF_S", gimbal.offline.start_s, -1.0f, -1.0f, 100000.0f, "s", "gimbal offline from then: no status, no heartbeat (< 0 never)"),
    SIM_PARAM("SIM_GMB_OFF_D", gimbal.offline.duration_s, 10.0f, 0.0f, 100000.0f, "s", "gimbal offline duration"),
    SIM_PARAM("SIM_GMB_STK_S", gimbal.stuck.start_s, -1.0f, -1.0f, 100000.0f, "s", "gimbal stuck at its angles from then (< 0 never)"),
    SIM_PARAM("SIM_GMB_STK_D", gimbal.stuck.duration_s, 10.0f, 0.0f, 100000.0f, "s", "gimbal stuck duration"),
    SIM_PARAM("SIM_FENCE_RAD", outcome.geofence_radius_m, 300.0f, 1.0f, 100000.0f, "m", "referee: a flyaway beyond this horizontal distance from the start"),
    SIM_PARAM("SIM_CRASH_VZ", outcome.crash_vertical_speed_m_s, 3.0f, 0.1f, 100.0f, "m/s", "referee: a touchdown faster than this (vertical) is a crash"),
    SIM_PARAM("SIM_CRASH_TILT", outcome.crash_tilt_deg, 60.0f, 1.0f, 180.0f, "deg", "referee: tilted past this on contact is a crash"),
};

#undef SIM_PARAM

constexpr size_t kCount = sizeof(kTable) / sizeof(kTable[0]);

}  // namespace

const SimParamDef* sim_param_table() { return kTable; }
size_t sim_param_count() { return kCount; }

const SimParamDef* find_sim_param(const char* name) {
    if (name == nullptr) return nullptr;
    for (const SimParamDef& def : kTable)
        if (std::strcmp(def.name, name) == 0) return &def;
    return nullptr;
}

SimParamResult set_sim_param(SimConfig& config, const char* name, double value) {
    const SimParamDef* def = find_sim_param(name);
    if (def == nullptr) return SimParamResult::UnknownName;
    if (std::isnan(value)) return SimParamResult::NotANumber;
    if (def->integer && value != std::floor(value)) return SimParamResult::NotAnInteger;
    // The limits are floats: compared as a double, a limit typed as written (0.05) fell outside
    // its own float (0.0500000007).
    const float as_float = static_cast<float>(value);
    if (as_float < def->min_value || as_float > def->max_value) return SimParamResult::OutOfRange;
    def->set(config, value);
    return SimParamResult::Ok;
}

SimParamResult set_sim_param_from_text(SimConfig& config, const char* name, const char* text) {
    if (find_sim_param(name) == nullptr) return SimParamResult::UnknownName;
    if (text == nullptr || *text == '\0') return SimParamResult::NotANumber;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        return SimParamResult::NotANumber;
    return set_sim_param(config, name, value);
}

std::string explain_sim_param(SimParamResult result, const char* name, const char* text) {
    const std::string n = name ? name : "";
    const std::string t = text ? text : "";
    const SimParamDef* def = find_sim_param(name);
    auto range = [&] {
        return "[" + std::to_string(def->min_value) + " .. " + std::to_string(def->max_value) + "]" +
               (def->unit[0] ? std::string(" ") + def->unit : std::string());
    };
    switch (result) {
        case SimParamResult::Ok: return n + " = " + t;
        case SimParamResult::UnknownName: return "unknown parameter " + n;
        case SimParamResult::OutOfRange: return n + ": " + t + " is outside " + range();
        case SimParamResult::NotANumber: return n + ": '" + t + "' is not a number";
        case SimParamResult::NotAnInteger: return n + ": " + t + " is not an integer";
    }
    return n + ": refused";
}

std::string validate(const SimConfig& c) {
    if (c.platform.height_min_m > c.platform.height_max_m)
        return "SIM_PLAT_HMIN is above SIM_PLAT_HMAX";
    if (c.sonar.min_range_m >= c.sonar.max_range_m) return "SIM_SON_MIN is not below SIM_SON_MAX";
    if (c.camera.min_range_m >= c.camera.max_range_m) return "SIM_CAM_MIN is not below SIM_CAM_MAX";
    if (c.gimbal.pitch_min_rad > c.gimbal.pitch_max_rad) return "SIM_GMB_PMIN is above SIM_GMB_PMAX";
    if (c.world.step_us == 0) return "SIM_DT_US is zero";
    return {};
}

bool split_sets(const std::vector<std::pair<std::string, std::string>>& sets, SimConfig& config,
                std::vector<std::pair<std::string, std::string>>& firmware_sets, std::string& error) {
    for (const auto& [name, value] : sets) {
        if (name.rfind("SIM_", 0) != 0) {
            firmware_sets.emplace_back(name, value);
            continue;
        }
        const SimParamResult r = set_sim_param_from_text(config, name.c_str(), value.c_str());
        if (r != SimParamResult::Ok) {
            error = explain_sim_param(r, name.c_str(), value.c_str());
            return false;
        }
    }
    return true;
}

}  // namespace sim
