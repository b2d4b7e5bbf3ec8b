#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "firmware/app/flight_app.hpp"
#include "firmware/core/scheduler.hpp"
#include "firmware/modules/flight_stack.hpp"
#include "module_fixture.hpp"
#include "rigid_body.hpp"

namespace {

using test_support::RigidBody;

// A board whose sensors read the rigid body (ideal IMU at every tick, a 10 Hz position fix) and
// whose motors drive it: the whole flight stack in closed loop, in lockstep with the test.
struct BodyBoard {
    test_support::ManualClock clock;
    RigidBody body;
    hal::MotorCommand motors_cmd;
    float gimbal_pitch = 0.f, gimbal_yaw = 0.f;
    int ticks = 0;

    struct Serial : hal::Serial {
        size_t read(uint8_t*, size_t) override { return 0; }
        size_t write(const uint8_t*, size_t len) override { return len; }
    } serial;
    struct Store : hal::ParamStore {
        size_t capacity() const override { return 0; }
        size_t read(uint8_t*, size_t) override { return 0; }
        bool write(const uint8_t*, size_t) override { return false; }
    } store;
    struct Imu : hal::Imu {
        BodyBoard* b;
        bool read(hal::ImuSample& s) override {
            s.timestamp_us = b->clock.now;
            const Eigen::Vector3f f = b->body.q.conjugate() * (b->body.a - Eigen::Vector3f(0.f, 0.f, test_support::kG));
            for (int i = 0; i < 3; ++i) {
                s.gyro_rad_s[i] = b->body.w(i);
                s.accel_m_s2[i] = f(i);
            }
            return true;
        }
    } imu;
    struct Fix : hal::PositionFix {
        BodyBoard* b;
        bool read(hal::PositionFixSample& s) override {
            if (b->ticks % 25 != 0) return false;
            s.timestamp_us = b->clock.now;
            for (int i = 0; i < 3; ++i) {
                s.position_m[i] = b->body.p(i);
                s.velocity_m_s[i] = b->body.v(i);
            }
            s.valid = true;
            return true;
        }
    } fix;
    // A magnetometer at 50 Hz (every fifth tick) reading a fixed field; wired only by the tests
    // that want one (board.magnetometer is null otherwise, as on a board without a compass).
    struct Mag : hal::Magnetometer {
        BodyBoard* b;
        bool read(hal::MagSample& s) override {
            if (b->ticks % 5 != 0) return false;
            s.timestamp_us = b->clock.now - 1000;  // measured a millisecond before it is read
            s.field_gauss[0] = 0.21f;
            s.field_gauss[1] = -0.02f;
            s.field_gauss[2] = 0.45f;
            return true;
        }
    } mag;
    struct Motors : hal::Motors {
        BodyBoard* b;
        void write(const hal::MotorCommand& c) override { b->motors_cmd = c; }
    } motors;
    struct Camera : hal::Camera {
        bool read(hal::CameraDetection&) override { return false; }
    } camera;
    struct Range : hal::RangeFinder {
        BodyBoard* b;
        bool read(hal::RangeSample& s) override {
            if (b->ticks % 12 != 0) return false;
            s.timestamp_us = b->clock.now;
            s.distance_m = -b->body.p.z();
            s.min_range_m = 0.02f;
            s.max_range_m = 5.f;
            s.valid = s.distance_m >= 0.02f && s.distance_m <= 5.f;
            return true;
        }
    } range;
    struct Gimbal : hal::Gimbal {
        BodyBoard* b;
        void command(float p, float y) override {
            b->gimbal_pitch = p;
            b->gimbal_yaw = y;
        }
        hal::GimbalStatus reported;  // what the driver says: nothing until a test sets it
        hal::GimbalStatus status() const override { return reported; }
    } gimbal;
    struct Io : hal::IoService {
        void service(uint64_t) override {}
    } io;
    struct Downlink : hal::Telemetry {
        std::vector<hal::TargetTelemetry> sent;
        std::vector<uint64_t> sent_at;
        void send_target(const hal::TargetTelemetry& e, uint64_t now_us) override {
            sent.push_back(e);
            sent_at.push_back(now_us);
        }
    } downlink;
    hal::Platform platform{clock, serial, store, "body board"};
    hal::Devices devices{imu, fix, motors, camera, gimbal, io, nullptr, &downlink};

    BodyBoard() {
        devices.sensors.sonar = &range;
        imu.b = fix.b = mag.b = motors.b = range.b = gimbal.b = this;
        body.on_ground = true;
    }
};

// The flight stack as the application runs it: its task table, its scheduler.
struct FlightStackTest : ::testing::Test {
    BodyBoard b;
    app::FlightApp app{b.platform};
    modules::FlightStack& stack = app.stack();
    core::ParamRegistry& params = app.params();
    core::TopicList& list = app.topics();
    core::Scheduler& scheduler = app.scheduler();
    core::NullPrinter out;

    void SetUp() override {
        ASSERT_TRUE(app.init());
        ASSERT_TRUE(app.start(b.devices));
        ASSERT_GT(scheduler.task_count(), 10u);
    }
    const core::TaskStats& stats(const char* task) const {
        for (size_t k = 0; k < scheduler.task_count(); ++k) {
            if (std::strcmp(scheduler.task(k).name, task) == 0) return scheduler.stats(k);
        }
        ADD_FAILURE() << "no task " << task;
        return scheduler.stats(0);
    }
    bool console(const char* line) {
        static char buf[128];
        std::strncpy(buf, line, sizeof(buf) - 1);
        core::Args args;
        for (char* w = std::strtok(buf, " "); w != nullptr && args.count < core::Args::kMaxWords; w = std::strtok(nullptr, " "))
            args.word[args.count++] = w;
        return mission::DronecourseCommand::run(&stack.dronecourse(), args, out);
    }
    void run_s(float s) {
        for (int k = 0; k < static_cast<int>(s * 250); ++k) {
            b.clock.now += 4000;
            Eigen::Vector4f thr;
            for (int i = 0; i < 4; ++i) thr(i) = b.motors_cmd.armed ? b.motors_cmd.throttle[i] : 0.f;
            b.body.step(thr, 0.004f);
            ++b.ticks;
            app.tick();
        }
    }
};

}  // namespace

TEST_F(FlightStackTest, EveryTopicIsListedByItsConsoleName) {
    EXPECT_EQ(list.size(), 31u);
    EXPECT_NE(list.find("battery_status"), nullptr);
    EXPECT_NE(list.find("sensor_baro"), nullptr);  // by its registration alone
    EXPECT_NE(list.find("vehicle_local_position"), nullptr);
    EXPECT_NE(list.find("estimator_status"), nullptr);
    EXPECT_NE(list.find("sensor_mag"), nullptr);
    EXPECT_NE(list.find("failsafe_status"), nullptr);
    EXPECT_NE(params.find("EST_FIX_DELAY").index, core::ParamHandle::kInvalid);
    EXPECT_NE(list.find("target_position_ned_filtered"), nullptr);
    EXPECT_NE(params.find("POS_GAIN").index, core::ParamHandle::kInvalid);
    EXPECT_NE(params.find("TRK_SIG_VX").index, core::ParamHandle::kInvalid);
}

// `dronecourse pos X Y Z` from the ground: the mission takes off first, then the position
// controller flies there, with the estimator and the control loops in the loop on the rigid body.
TEST_F(FlightStackTest, DronecoursePosFliesThereFromTheGround) {
    run_s(1.f);
    EXPECT_FALSE(b.motors_cmd.armed);
    ASSERT_TRUE(console("dronecourse pos 6 -4 -8"));
    run_s(40.f);
    EXPECT_TRUE(b.motors_cmd.armed);
    EXPECT_LT((b.body.p - Eigen::Vector3f(6.f, -4.f, -8.f)).norm(), 0.5f) << b.body.p.transpose();
    const msg::VehicleLocalPosition& lp = stack.topics().vehicle_local_position.latest();
    EXPECT_LT((Eigen::Vector3f(lp.position_m[0], lp.position_m[1], lp.position_m[2]) - b.body.p).norm(), 0.2f);
    EXPECT_EQ(stack.topics().mission_status.latest().phase, msg::MissionPhase::Done);
    EXPECT_EQ(stats("sensors").runs, stats("control").runs);  // sensors and control at the base rate
}

TEST_F(FlightStackTest, NoMagnetometerNoSensorMag) {
    run_s(1.f);
    EXPECT_EQ(stack.topics().sensor_mag.generation(), 0u);
    EXPECT_GT(stack.topics().sensor_imu.generation(), 200u);
}

TEST_F(FlightStackTest, MagnetometerSamplesArePublishedOnSensorMag) {
    b.devices.magnetometer = &b.mag;
    run_s(1.f);
    EXPECT_EQ(stack.topics().sensor_mag.generation(), 50u);
    const msg::SensorMag& m = stack.topics().sensor_mag.latest();
    EXPECT_EQ(m.timestamp_us, b.clock.now - 1000);  // the sample's own time, not the tick's
    EXPECT_FLOAT_EQ(m.field_gauss[0], 0.21f);
    EXPECT_FLOAT_EQ(m.field_gauss[1], -0.02f);
    EXPECT_FLOAT_EQ(m.field_gauss[2], 0.45f);
}

TEST_F(FlightStackTest, GimbalCommandsReachTheBoard) {
    ASSERT_TRUE(console("dronecourse gimbal -0.4 0.3"));
    run_s(0.2f);
    EXPECT_FLOAT_EQ(b.gimbal_pitch, -0.4f);
    EXPECT_FLOAT_EQ(b.gimbal_yaw, 0.3f);
    EXPECT_FALSE(console("dronecourse gimbal sideways"));
    EXPECT_FALSE(console("dronecourse pos 1 2"));
    EXPECT_FALSE(console("dronecourse"));
    EXPECT_TRUE(console("dronecourse gimbal auto"));
}

// The tracked target leaves on the board's downlink at 10 Hz once there is a track, as the
// filter holds it; before the first detection nothing is sent.
TEST_F(FlightStackTest, TrackedTargetGoesOutOnTheDownlinkAtTenHertz) {
    run_s(1.0f);
    EXPECT_TRUE(b.downlink.sent.empty());
    msg::TargetPositionNed det;
    det.timestamp_us = b.clock.now;
    det.position_m[0] = 10.f;
    det.position_m[1] = 20.f;
    det.position_m[2] = -1.f;
    det.covariance_m2[0] = det.covariance_m2[4] = det.covariance_m2[8] = 1.f;
    stack.topics().target_position_ned.publish(det);
    run_s(1.0f);
    ASSERT_EQ(b.downlink.sent.size(), 10u);
    EXPECT_EQ(b.downlink.sent_at[1] - b.downlink.sent_at[0], 100000u);
    const hal::TargetTelemetry& last = b.downlink.sent.back();
    const msg::TargetPositionNedFiltered& track = stack.topics().target_position_ned_filtered.latest();
    EXPECT_TRUE(last.valid);
    EXPECT_NEAR(last.position_m[0], 10.f, 1e-3f);  // initialised at the detection, no velocity yet
    EXPECT_NEAR(last.position_m[1], 20.f, 1e-3f);
    EXPECT_NEAR(last.position_m[2], -1.f, 1e-3f);
    // The estimate of at most 100 ms ago: without corrections its variance only grows since.
    EXPECT_LE(b.clock.now - last.timestamp_us, 100000u);
    EXPECT_GT(last.var_position_m2[0], 1.f);
    EXPECT_LE(last.var_position_m2[0], track.var_position_m2[0]);
}

// The driver says a silent gimbal is offline with its last reading's time: that is news, and the
// topic carries it (the failsafe watches it), not only a newer reading.
TEST_F(FlightStackTest, AGimbalGoneSilentIsPublishedOfflineWithItsLastReading) {
    run_s(0.1f);
    EXPECT_EQ(stack.topics().gimbal_status.generation(), 0u);  // nothing said yet: nothing published
    b.gimbal.reported = hal::GimbalStatus{500000, -1.f, 0.5f, true};
    run_s(0.1f);
    const uint32_t online_publications = stack.topics().gimbal_status.generation();
    EXPECT_EQ(online_publications, 1u);
    EXPECT_TRUE(stack.topics().gimbal_status.latest().online);
    b.gimbal.reported.online = false;  // the same reading, now stale
    run_s(0.1f);
    EXPECT_EQ(stack.topics().gimbal_status.generation(), online_publications + 1);
    EXPECT_FALSE(stack.topics().gimbal_status.latest().online);
    EXPECT_FLOAT_EQ(stack.topics().gimbal_status.latest().pitch_rad, -1.f);
}
