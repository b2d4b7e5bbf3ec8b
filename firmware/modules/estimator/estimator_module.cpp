#include "firmware/modules/estimator/estimator_module.hpp"

#include <cmath>

namespace estimator {

namespace {

constexpr float kDegToRad = 0.0174532925f;


constexpr core::ParamField<EstimatorModule::Params> kParams[] = {
    core::param(&EstimatorModule::Params::gyr_noise, "EST_GYR_NOISE", 0.003f, 1e-4f, 1.f, "rad/s", "gyro noise per IMU sample"),
    core::param(&EstimatorModule::Params::acc_noise, "EST_ACC_NOISE", 0.05f, 0.01f, 10.f, "m/s^2", "accelerometer noise per IMU sample"),
    core::param(&EstimatorModule::Params::gb_noise, "EST_GB_NOISE", 1e-6f, 0.f, 0.01f, "rad/s^2", "gyro bias random walk (per sqrt s)"),
    core::param(&EstimatorModule::Params::ab_noise, "EST_AB_NOISE", 3e-5f, 0.f, 0.1f, "m/s^3", "accel bias random walk (per sqrt s)"),
    core::param(&EstimatorModule::Params::pos_noise, "EST_POS_NOISE", 0.05f, 0.001f, 50.f, "m", "position fix noise floor"),
    core::param(&EstimatorModule::Params::vel_noise, "EST_VEL_NOISE", 0.05f, 0.001f, 10.f, "m/s", "fix velocity noise floor"),
    core::param(&EstimatorModule::Params::hdg_noise, "EST_HDG_NOISE", 0.012f, 0.001f, 1.f, "rad", "magnetometer heading noise"),
    core::param(&EstimatorModule::Params::pos_gate, "EST_POS_GATE", 5.f, 1.f, 100.f, "SD", "position innovation gate"),
    core::param(&EstimatorModule::Params::vel_gate, "EST_VEL_GATE", 5.f, 1.f, 100.f, "SD", "velocity innovation gate"),
    core::param(&EstimatorModule::Params::hdg_gate, "EST_HDG_GATE", 5.f, 1.f, 100.f, "SD", "heading innovation gate"),
    core::param(&EstimatorModule::Params::fix_delay, "EST_FIX_DELAY", 0.1f, 0.f, 0.3f, "s", "position fix delay (fusion horizon)"),
    core::param(&EstimatorModule::Params::reset_time, "EST_RESET_TIME", 5.f, 0.5f, 60.f, "s", "rejected this long: reset to the sensor"),
    core::param(&EstimatorModule::Params::cov_dt, "EST_COV_DT", 0.02f, 0.004f, 0.1f, "s", "covariance prediction interval"),
    core::param(&EstimatorModule::Params::mag_en, "EST_MAG_EN", 1.f, 0.f, 1.f, "", "fuse magnetometer heading (0 off)"),
    core::param(&EstimatorModule::Params::mag_decl, "EST_MAG_DECL", 3.f, -180.f, 180.f, "deg", "magnetic declination"),
    core::param(&EstimatorModule::Params::mag_xoff, "CAL_MAG_XOFF", 0.f, -2.f, 2.f, "gauss", "magnetometer offset x (hard iron)"),
    core::param(&EstimatorModule::Params::mag_yoff, "CAL_MAG_YOFF", 0.f, -2.f, 2.f, "gauss", "magnetometer offset y (hard iron)"),
    core::param(&EstimatorModule::Params::mag_zoff, "CAL_MAG_ZOFF", 0.f, -2.f, 2.f, "gauss", "magnetometer offset z (hard iron)"),
    core::param(&EstimatorModule::Params::align_time, "EST_ALIGN_TIME", 0.2f, 0.004f, 5.f, "s", "accelerometer averaged to align tilt"),
    core::param(&EstimatorModule::Params::gb_init, "EST_GB_INIT", 0.002f, 1e-4f, 0.1f, "rad/s", "gyro bias uncertainty at start (SD)"),
    core::param(&EstimatorModule::Params::ab_init, "EST_AB_INIT", 0.05f, 0.001f, 2.f, "m/s^2", "accel bias uncertainty at start (SD)"),
    core::param(&EstimatorModule::Params::acc_clip, "EST_ACC_CLIP", 150.f, 10.f, 1000.f, "m/s^2", "accel axis at this counts as clipped"),
    core::param(&EstimatorModule::Params::clip_noise, "EST_CLIP_NOISE", 0.5f, 0.f, 10.f, "m/s", "velocity uncertainty per clipped sample"),
    core::param(&EstimatorModule::Params::gap_noise, "EST_GAP_NOISE", 0.3f, 0.f, 10.f, "m/s", "velocity uncertainty per IMU sample lost near a surface"),
    core::param(&EstimatorModule::Params::gap_hagl, "EST_GAP_HAGL", 1.f, 0.f, 10.f, "m", "near a surface: the sonar reads at most this"),
    core::param(&EstimatorModule::Params::mag_str, "EST_MAG_STR", 0.5f, 0.01f, 1.f, "gauss", "expected field strength (world model)"),
    core::param(&EstimatorModule::Params::mag_incl, "EST_MAG_INCL", 60.f, -90.f, 90.f, "deg", "expected field inclination (down +)"),
    core::param(&EstimatorModule::Params::mag_str_tol, "EST_MAG_STR_TOL", 0.02f, 0.f, 1.f, "gauss", "strength off by more: disturbed (0 off)"),
    core::param(&EstimatorModule::Params::mag_inc_tol, "EST_MAG_INC_TOL", 3.f, 0.1f, 90.f, "deg", "inclination off by more: disturbed"),
    core::param(&EstimatorModule::Params::mag_clean, "EST_MAG_CLEAN", 1.f, 0.f, 30.f, "s", "field clean this long before first use"),
};

Eigen::Vector3f vec(const float v[3]) { return Eigen::Vector3f(v[0], v[1], v[2]); }

void store(const Eigen::Vector3f& v, float out[3]) {
    for (int i = 0; i < 3; ++i) out[i] = v(i);
}

}  // namespace

EstimatorModule::EstimatorModule(const modules::ModuleContext& c)
    : imu_(c.topics.sensor_imu), fix_(c.topics.sensor_position_fix), mag_(c.topics.sensor_mag),
      sonar_(c.topics.distance_sensor), land_(c.topics.vehicle_land_detected), attitude_(c.topics.vehicle_attitude), position_(c.topics.vehicle_local_position),
      status_(c.topics.estimator_status), registry_(c.params), clock_(c.clock) {}

bool EstimatorModule::init() {
    return params_.add(registry_, kParams, p_);
}

void EstimatorModule::configure() {
    NavEstimatorConfig c;
    c.filter.gyro_noise = params_.get(p_.gyr_noise);
    c.filter.accel_noise = params_.get(p_.acc_noise);
    c.filter.gyro_bias_noise = params_.get(p_.gb_noise);
    c.filter.accel_bias_noise = params_.get(p_.ab_noise);
    c.filter.cov_interval_s = params_.get(p_.cov_dt);
    c.pos_noise_m = params_.get(p_.pos_noise);
    c.vel_noise_m_s = params_.get(p_.vel_noise);
    c.heading_noise_rad = params_.get(p_.hdg_noise);
    c.pos_gate = params_.get(p_.pos_gate);
    c.vel_gate = params_.get(p_.vel_gate);
    c.heading_gate = params_.get(p_.hdg_gate);
    c.fix_delay_s = params_.get(p_.fix_delay);
    c.reset_timeout_s = params_.get(p_.reset_time);
    c.use_mag = params_.get(p_.mag_en) != 0;
    c.declination_rad = params_.get(p_.mag_decl) * kDegToRad;
    c.align_time_s = params_.get(p_.align_time);
    c.filter.init_gyro_bias_sd = params_.get(p_.gb_init);
    c.filter.init_accel_bias_sd = params_.get(p_.ab_init);
    c.accel_clip_m_s2 = params_.get(p_.acc_clip);
    c.filter.clip_velocity_sd = params_.get(p_.clip_noise);
    c.filter.gap_velocity_sd = params_.get(p_.gap_noise);
    c.mag_strength_gauss = params_.get(p_.mag_str);
    c.mag_inclination_rad = params_.get(p_.mag_incl) * kDegToRad;
    c.mag_strength_tol_gauss = params_.get(p_.mag_str_tol);
    c.mag_inclination_tol_rad = params_.get(p_.mag_inc_tol) * kDegToRad;
    c.mag_clean_time_s = params_.get(p_.mag_clean);
    nav_.configure(c);
    mag_offset_ = Eigen::Vector3f(params_.get(p_.mag_xoff), params_.get(p_.mag_yoff),
                                  params_.get(p_.mag_zoff));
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
    if (params_.changed()) configure();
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
    nav_.set_near_surface(near_surface(imu.timestamp_us));
    nav_.add_imu(imu.timestamp_us, gyro, accel, dt);
    publish(clock_.now_us());
}

bool EstimatorModule::near_surface(uint64_t now_us) {
    msg::DistanceSensor range;
    if (sonar_.update(range)) surface_.take(range);
    const bool sonar_close = surface_.within(params_.get(p_.gap_hagl), now_us, 1000000u);
    const bool down = land_.published() && (land_.peek().maybe_landed || land_.peek().landed);
    return sonar_close || down;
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
