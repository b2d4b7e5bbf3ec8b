#include "firmware/modules/estimator/estimator_module.hpp"

#include <cmath>

namespace estimator {

namespace {

constexpr float kDegToRad = 0.0174532925f;

enum Param : int {
    kGyroNoise, kAccelNoise, kGyroBiasNoise, kAccelBiasNoise, kPosNoise, kVelNoise, kHeadingNoise,
    kPosGate, kVelGate, kHeadingGate, kFixDelay, kResetTime, kCovInterval, kMagEnable, kMagDecl,
    kMagOffsetX, kMagOffsetY, kMagOffsetZ, kAlignTime, kGyroBiasInit, kAccelBiasInit, kAccelClip, kClipNoise, kMagStrength, kMagIncl, kMagStrTol, kMagIncTol, kMagClean, kParamCount
};

const core::ParamDef kParams[] = {
    {"EST_GYR_NOISE", core::ParamType::Float, 0.003f, 1e-4f, 1.f, "rad/s", "gyro noise per IMU sample"},
    {"EST_ACC_NOISE", core::ParamType::Float, 0.05f, 0.01f, 10.f, "m/s^2", "accelerometer noise per IMU sample"},
    {"EST_GB_NOISE", core::ParamType::Float, 1e-6f, 0.f, 0.01f, "rad/s^2", "gyro bias random walk (per sqrt s)"},
    {"EST_AB_NOISE", core::ParamType::Float, 3e-5f, 0.f, 0.1f, "m/s^3", "accel bias random walk (per sqrt s)"},
    {"EST_POS_NOISE", core::ParamType::Float, 0.05f, 0.001f, 50.f, "m", "position fix noise floor"},
    {"EST_VEL_NOISE", core::ParamType::Float, 0.05f, 0.001f, 10.f, "m/s", "fix velocity noise floor"},
    {"EST_HDG_NOISE", core::ParamType::Float, 0.012f, 0.001f, 1.f, "rad", "magnetometer heading noise"},
    {"EST_POS_GATE", core::ParamType::Float, 5.f, 1.f, 100.f, "SD", "position innovation gate"},
    {"EST_VEL_GATE", core::ParamType::Float, 5.f, 1.f, 100.f, "SD", "velocity innovation gate"},
    {"EST_HDG_GATE", core::ParamType::Float, 5.f, 1.f, 100.f, "SD", "heading innovation gate"},
    {"EST_FIX_DELAY", core::ParamType::Float, 0.1f, 0.f, 0.3f, "s", "position fix delay (fusion horizon)"},
    {"EST_RESET_TIME", core::ParamType::Float, 5.f, 0.5f, 60.f, "s", "rejected this long: reset to the sensor"},
    {"EST_COV_DT", core::ParamType::Float, 0.02f, 0.004f, 0.1f, "s", "covariance prediction interval"},
    {"EST_MAG_EN", core::ParamType::Int32, 1.f, 0.f, 1.f, "", "fuse magnetometer heading (0 off)"},
    {"EST_MAG_DECL", core::ParamType::Float, 3.f, -180.f, 180.f, "deg", "magnetic declination"},
    {"CAL_MAG_XOFF", core::ParamType::Float, 0.f, -2.f, 2.f, "gauss", "magnetometer offset x (hard iron)"},
    {"CAL_MAG_YOFF", core::ParamType::Float, 0.f, -2.f, 2.f, "gauss", "magnetometer offset y (hard iron)"},
    {"CAL_MAG_ZOFF", core::ParamType::Float, 0.f, -2.f, 2.f, "gauss", "magnetometer offset z (hard iron)"},
    {"EST_ALIGN_TIME", core::ParamType::Float, 0.2f, 0.004f, 5.f, "s", "accelerometer averaged to align tilt"},
    {"EST_GB_INIT", core::ParamType::Float, 0.002f, 1e-4f, 0.1f, "rad/s", "gyro bias uncertainty at start (SD)"},
    {"EST_AB_INIT", core::ParamType::Float, 0.05f, 0.001f, 2.f, "m/s^2", "accel bias uncertainty at start (SD)"},
    {"EST_ACC_CLIP", core::ParamType::Float, 150.f, 10.f, 1000.f, "m/s^2", "accel axis at this counts as clipped"},
    {"EST_CLIP_NOISE", core::ParamType::Float, 0.5f, 0.f, 10.f, "m/s", "velocity uncertainty per clipped sample"},
    {"EST_MAG_STR", core::ParamType::Float, 0.5f, 0.01f, 1.f, "gauss", "expected field strength (world model)"},
    {"EST_MAG_INCL", core::ParamType::Float, 60.f, -90.f, 90.f, "deg", "expected field inclination (down +)"},
    {"EST_MAG_STR_TOL", core::ParamType::Float, 0.02f, 0.f, 1.f, "gauss", "strength off by more: disturbed (0 off)"},
    {"EST_MAG_INC_TOL", core::ParamType::Float, 3.f, 0.1f, 90.f, "deg", "inclination off by more: disturbed"},
    {"EST_MAG_CLEAN", core::ParamType::Float, 1.f, 0.f, 30.f, "s", "field clean this long before first use"},
};
static_assert(sizeof(kParams) / sizeof(kParams[0]) == kParamCount, "one definition per parameter index");

Eigen::Vector3f vec(const float v[3]) { return Eigen::Vector3f(v[0], v[1], v[2]); }

void store(const Eigen::Vector3f& v, float out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = v(i);
}

}  // namespace

EstimatorModule::EstimatorModule(const Topics& topics, core::ParamRegistry& params, const hal::Clock& clock)
    : imu_(topics.imu),
      fix_(topics.fix),
      mag_(topics.mag),
      attitude_(topics.attitude),
      position_(topics.position),
      status_(topics.status),
      registry_(params),
      clock_(clock) {}

bool EstimatorModule::init() {
    static_assert(sizeof(handles_) / sizeof(handles_[0]) == kParamCount, "a handle per parameter");
    return table_.add(registry_, kParams, handles_);
}

void EstimatorModule::configure() {
    NavEstimatorConfig c;
    c.filter.gyro_noise = table_.f(handles_[kGyroNoise]);
    c.filter.accel_noise = table_.f(handles_[kAccelNoise]);
    c.filter.gyro_bias_noise = table_.f(handles_[kGyroBiasNoise]);
    c.filter.accel_bias_noise = table_.f(handles_[kAccelBiasNoise]);
    c.filter.cov_interval_s = table_.f(handles_[kCovInterval]);
    c.pos_noise_m = table_.f(handles_[kPosNoise]);
    c.vel_noise_m_s = table_.f(handles_[kVelNoise]);
    c.heading_noise_rad = table_.f(handles_[kHeadingNoise]);
    c.pos_gate = table_.f(handles_[kPosGate]);
    c.vel_gate = table_.f(handles_[kVelGate]);
    c.heading_gate = table_.f(handles_[kHeadingGate]);
    c.fix_delay_s = table_.f(handles_[kFixDelay]);
    c.reset_timeout_s = table_.f(handles_[kResetTime]);
    c.use_mag = table_.i(handles_[kMagEnable]) != 0;
    c.declination_rad = table_.f(handles_[kMagDecl]) * kDegToRad;
    c.align_time_s = table_.f(handles_[kAlignTime]);
    c.filter.init_gyro_bias_sd = table_.f(handles_[kGyroBiasInit]);
    c.filter.init_accel_bias_sd = table_.f(handles_[kAccelBiasInit]);
    c.accel_clip_m_s2 = table_.f(handles_[kAccelClip]);
    c.filter.clip_velocity_sd = table_.f(handles_[kClipNoise]);
    c.mag_strength_gauss = table_.f(handles_[kMagStrength]);
    c.mag_inclination_rad = table_.f(handles_[kMagIncl]) * kDegToRad;
    c.mag_strength_tol_gauss = table_.f(handles_[kMagStrTol]);
    c.mag_inclination_tol_rad = table_.f(handles_[kMagIncTol]) * kDegToRad;
    c.mag_clean_time_s = table_.f(handles_[kMagClean]);
    nav_.configure(c);
    mag_offset_ = Eigen::Vector3f(table_.f(handles_[kMagOffsetX]), table_.f(handles_[kMagOffsetY]),
                                  table_.f(handles_[kMagOffsetZ]));
}

void EstimatorModule::read_fix() {
    msg::SensorPositionFix fix;
    if (!fix_.update(fix) || !fix.valid) return;
    FixMeasurement m;
    m.time_us = fix.timestamp_us;
    m.position = vec(fix.position_m);
    m.velocity = vec(fix.velocity_m_s);
    m.position_sd = std::isfinite(fix.position_std_m) ? fix.position_std_m : 0.f;
    m.velocity_sd = std::isfinite(fix.velocity_std_m_s) ? fix.velocity_std_m_s : 0.f;
    m.has_velocity = m.velocity.allFinite();
    if (!m.position.allFinite()) {
        ++rejected_;
        return;
    }
    nav_.add_fix(m);
}

void EstimatorModule::read_mag() {
    msg::SensorMag mag;
    if (!mag_.update(mag)) return;
    const Eigen::Vector3f field = vec(mag.field_gauss);
    if (!field.allFinite()) {
        ++rejected_;
        return;
    }
    nav_.add_mag(MagMeasurement{mag.timestamp_us, field - mag_offset_});
}

void EstimatorModule::update() {
    if (table_.changed()) configure();
    read_fix();
    read_mag();

    msg::SensorImu imu;
    if (!imu_.update(imu)) return;
    const Eigen::Vector3f gyro = vec(imu.gyro_rad_s);
    const Eigen::Vector3f accel = vec(imu.accel_m_s2);
    const bool first = last_imu_us_ == 0;
    const float dt = first ? 0.f : static_cast<float>(imu.timestamp_us - last_imu_us_) * 1e-6f;
    if (!gyro.allFinite() || !accel.allFinite() || (!first && (imu.timestamp_us <= last_imu_us_ || dt > 0.05f))) {
        ++rejected_;
        if (gyro.allFinite() && accel.allFinite()) last_imu_us_ = imu.timestamp_us;  // resync after a gap
        return;
    }
    last_imu_us_ = imu.timestamp_us;
    // The first sample has no interval: it only starts the clock (its nominal period would do,
    // but a board's first sample may come from any moment).
    if (first) return;
    nav_.add_imu(imu.timestamp_us, gyro, accel, dt);
    publish(clock_.now_us());
}

void EstimatorModule::publish(uint64_t now_us) {
    const NavState& s = nav_.output();
    msg::VehicleAttitude att;
    att.timestamp_us = now_us;
    att.q[0] = s.q.w();
    att.q[1] = s.q.x();
    att.q[2] = s.q.y();
    att.q[3] = s.q.z();
    store(nav_.rates(), att.rates_rad_s);
    store(nav_.filter().state().gyro_bias, att.gyro_bias_rad_s);
    attitude_.publish(att);

    msg::VehicleLocalPosition lp;
    lp.timestamp_us = now_us;
    store(s.position, lp.position_m);
    store(s.velocity, lp.velocity_m_s);
    store(nav_.acceleration_ned(), lp.acceleration_m_s2);
    lp.valid = nav_.tilt_aligned() && nav_.position_valid();
    position_.publish(lp);

    msg::EstimatorStatus st;
    nav_.fill_status(st);
    st.timestamp_us = now_us;
    st.rejected_samples = rejected_;
    status_.publish(st);
}

}  // namespace estimator
