#include <gtest/gtest.h>

#include "drivers/camera/cyphal_camera.hpp"
#include "drivers/cyphal_types/detection.hpp"
#include "two_nodes.hpp"

namespace {

// Node b (id 22) plays the camera; the driver on node a accepts any source unless told otherwise.
struct CameraRig : TwoNodes {
    camera::CyphalCameraConfig config() {
        camera::CyphalCameraConfig c;
        c.source_node_id = 22;
        return c;
    }
    camera::CyphalCamera camera{a, config()};
    int pub = b.advertise(1310, "dronecourse.vision.Detection.1.0");

    cyphal::Detection detection(float u) {
        cyphal::Detection d;
        d.timestamp_us = 1234567;
        d.u_px = u;
        d.v_px = 200.25f;
        d.distance_m = 37.5f;
        d.var_u_px2 = 16.f;
        d.var_v_px2 = 16.f;
        d.var_distance_m2 = 14.0625f;  // (0.1 * 37.5)^2, exact in float16
        d.gimbal_pitch_rad = -0.7853982f;
        d.gimbal_yaw_rad = 2.5f;
        return d;
    }
    void send(const cyphal::Detection& d, size_t size = cyphal::kDetectionSize) {
        uint8_t buf[cyphal::kDetectionSize];
        ASSERT_EQ(cyphal::serialize(d, buf, sizeof buf), cyphal::kDetectionSize);
        ASSERT_TRUE(b.publish(pub, buf, size, now));
    }
};

}  // namespace

TEST(CyphalCamera, DetectionCrossesTheBusIntact) {
    CameraRig r;
    ASSERT_TRUE(r.camera.subscribed());
    r.send(r.detection(320.5f));
    hal::CameraDetection d;
    EXPECT_FALSE(r.camera.read(d));  // five frames: nothing until the last has arrived
    r.run_ms(3);
    ASSERT_TRUE(r.camera.read(d));
    EXPECT_EQ(d.timestamp_us, 1234567u);  // the capture time, not the arrival time
    EXPECT_EQ(d.u_px, 320.5f);
    EXPECT_EQ(d.v_px, 200.25f);
    EXPECT_EQ(d.distance_m, 37.5f);
    EXPECT_EQ(d.var_u_px2, 16.f);
    EXPECT_EQ(d.var_distance_m2, 14.0625f);
    EXPECT_EQ(d.gimbal_pitch_rad, -0.7853982f);  // float32 on the wire: bit-exact
    EXPECT_EQ(d.gimbal_yaw_rad, 2.5f);
    EXPECT_FALSE(r.camera.read(d));  // read once
    EXPECT_EQ(r.camera.detections(), 1u);
}

TEST(CyphalCamera, NewerDetectionReplacesAnUnreadOneAndTheLossIsCounted) {
    CameraRig r;
    r.send(r.detection(100.f));
    r.run_ms(3);
    r.send(r.detection(200.f));
    r.run_ms(3);
    hal::CameraDetection d;
    ASSERT_TRUE(r.camera.read(d));
    EXPECT_EQ(d.u_px, 200.f);
    EXPECT_EQ(r.camera.overwritten(), 1u);
    EXPECT_EQ(r.camera.detections(), 2u);
}

TEST(CyphalCamera, TruncatedTransferIsCountedAndDropped) {
    CameraRig r;
    r.send(r.detection(100.f), 20);  // stops inside the variances: not a detection with zeros
    r.run_ms(3);
    hal::CameraDetection d;
    EXPECT_FALSE(r.camera.read(d));
    EXPECT_EQ(r.camera.truncated(), 1u);
    r.send(r.detection(150.f));  // and the driver still takes the next whole one
    r.run_ms(3);
    ASSERT_TRUE(r.camera.read(d));
    EXPECT_EQ(d.u_px, 150.f);
}

TEST(CyphalCamera, OtherSourcesAreIgnored) {
    TwoNodes r;
    camera::CyphalCameraConfig c;
    c.source_node_id = 99;  // the publisher is node 22
    camera::CyphalCamera strict{r.a, c};
    int pub = r.b.advertise(c.subject_id, "detection");
    cyphal::Detection det;
    det.distance_m = 10.f;
    uint8_t buf[cyphal::kDetectionSize];
    ASSERT_TRUE(r.b.publish(pub, buf, cyphal::serialize(det, buf, sizeof buf), r.now));
    r.run_ms(3);
    hal::CameraDetection d;
    EXPECT_FALSE(strict.read(d));
    EXPECT_EQ(strict.ignored_sources(), 1u);
}
