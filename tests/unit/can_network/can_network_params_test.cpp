#include "boards/common/network/can_network_params.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "boards/common/lockstep_clock.hpp"

namespace {

struct Network : ::testing::Test {
    core::ParamRegistry r;
    boards::CanNetworkSettings settings;
    void SetUp() override { ASSERT_TRUE(settings.add(r)); }
};

}  // namespace

TEST_F(Network, DefaultsMatchTheDriversOwnDefaults) {
    const can_network::CanNetworkConfig c = settings.config();
    const can_network::CanNetworkConfig drivers;  // each driver's config as it defaults itself
    EXPECT_EQ(c.node.node_id, 1);
    EXPECT_EQ(c.sonar.subject_id, drivers.sonar.subject_id);
    EXPECT_EQ(c.sonar.source_node_id, drivers.sonar.source_node_id);
    EXPECT_EQ(c.sonar.timeout_us, drivers.sonar.timeout_us);
    EXPECT_FLOAT_EQ(c.sonar.min_range_m, drivers.sonar.min_range_m);
    EXPECT_FLOAT_EQ(c.sonar.max_range_m, drivers.sonar.max_range_m);
    EXPECT_EQ(c.gimbal.command_subject_id, drivers.gimbal.command_subject_id);
    EXPECT_EQ(c.gimbal.status_subject_id, drivers.gimbal.status_subject_id);
    EXPECT_EQ(c.gimbal.command_period_us, drivers.gimbal.command_period_us);
    EXPECT_EQ(c.gimbal.timeout_us, drivers.gimbal.timeout_us);
    EXPECT_EQ(c.nav.source_node_id, drivers.nav.source_node_id);
    EXPECT_EQ(c.nav.gyro_subject_id, drivers.nav.gyro_subject_id);
    EXPECT_EQ(c.nav.accel_subject_id, drivers.nav.accel_subject_id);
    EXPECT_EQ(c.nav.fix_subject_id, drivers.nav.fix_subject_id);
    EXPECT_EQ(c.mag.subject_id, drivers.mag.subject_id);
    EXPECT_EQ(c.esc.setpoint_subject_id, drivers.esc.setpoint_subject_id);
    EXPECT_EQ(c.esc.readiness_subject_id, drivers.esc.readiness_subject_id);
    EXPECT_EQ(c.camera.source_node_id, drivers.camera.source_node_id);
    EXPECT_EQ(c.camera.subject_id, drivers.camera.subject_id);
    EXPECT_EQ(c.telemetry.target_subject_id, drivers.telemetry.target_subject_id);
}

TEST_F(Network, ParametersReachTheConfigs) {
    r.set("CAN_NODE_ID", 42);
    r.set("CAN_SONAR_SUBJ", 2000);
    r.set("CAN_GMB_RATE_HZ", 25);
    r.set("CAN_SONAR_TMO_MS", 350);
    r.set("CAN_FIX_SUBJ", 777);
    r.set("CAN_ESC_SP_SUBJ", 888);
    r.set("CAN_NAV_NODE", 30);
    r.set("CAN_CAM_NODE", 31);
    r.set("CAN_CAM_SUBJ", 999);
    r.set("CAN_TGT_EST_SUBJ", 1234);
    r.set("CAN_MAG_SUBJ", 1444);
    const can_network::CanNetworkConfig c = settings.config();
    EXPECT_EQ(c.node.node_id, 42);
    EXPECT_EQ(c.sonar.subject_id, 2000);
    EXPECT_EQ(c.gimbal.command_period_us, 40000u);  // 1 / 25 Hz
    EXPECT_EQ(c.sonar.timeout_us, 350000u);
    EXPECT_EQ(c.nav.fix_subject_id, 777);
    EXPECT_EQ(c.esc.setpoint_subject_id, 888);
    EXPECT_EQ(c.nav.source_node_id, 30);
    EXPECT_EQ(c.camera.source_node_id, 31);
    EXPECT_EQ(c.camera.subject_id, 999);
    EXPECT_EQ(c.telemetry.target_subject_id, 1234);
    EXPECT_EQ(c.mag.subject_id, 1444);
    EXPECT_EQ(c.mag.source_node_id, 30);  // the magnetometer speaks as the navigation node
}

TEST_F(Network, OutOfRangeIdsAreRefusedWithTheirRange) {
    EXPECT_EQ(r.set("CAN_NODE_ID", 128), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(r.set("CAN_SONAR_SUBJ", 6144), core::ParamSetResult::OutOfRange);
    EXPECT_EQ(settings.config().node.node_id, 1);
}

// Every subject-ID the network's defaults use is used once: a subject shared by two messages
// makes the node refuse the second subscription (the battery's first default, 1500, was the HIL
// step time's, and the HIL board could not start).
TEST(NetworkSubjects, DefaultSubjectIdsAreDistinct) {
    std::vector<std::pair<std::string, int>> subjects;
    for (const auto& f : boards::kCanNetworkParams) {
        const std::string name = f.def.name;
        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_SUBJ") == 0)
            subjects.emplace_back(name, static_cast<int>(f.def.default_value));
    }
    for (const core::ParamDef& d : boards::kCanSensorIdParams) {
        const std::string name = d.name;
        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_SUBJ") == 0)
            subjects.emplace_back(name, static_cast<int>(d.default_value));
    }
    for (const auto& f : boards::kHilParams) {
        const std::string name = f.def.name;
        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_SUBJ") == 0)
            subjects.emplace_back(name, static_cast<int>(f.def.default_value));
    }
    ASSERT_GE(subjects.size(), 12u);
    for (size_t i = 0; i < subjects.size(); ++i)
        for (size_t j = i + 1; j < subjects.size(); ++j)
            EXPECT_NE(subjects[i].second, subjects[j].second) << subjects[i].first << " and " << subjects[j].first;
}

// The registration (hal/can_sensors.hpp) gives each sensor CAN_<X>_NODE then CAN_<X>_SUBJ, with
// its driver's defaults, and they reach that sensor's configuration and no other's.
TEST_F(Network, EveryRegisteredSensorsIdsReachItsConfig) {
    ASSERT_EQ(boards::kCanSensorIdParamCount, 2u * hal::kCanSensorCount);
    int k = 0;
#define SET_IDS(sensor, Sample, topic)                                                                           \
    EXPECT_EQ(r.set(can_sensors::SensorDriver<hal::Sample>::kNode.name, 100 + k), core::ParamSetResult::Ok);     \
    EXPECT_EQ(r.set(can_sensors::SensorDriver<hal::Sample>::kSubject.name, 3000 + k), core::ParamSetResult::Ok); \
    ++k;
    HAL_CAN_SENSORS(SET_IDS)
#undef SET_IDS
    const can_network::CanNetworkConfig c = settings.config();
    const can_network::CanNetworkConfig drivers;
    k = 0;
#define CHECK_IDS(sensor, Sample, topic)                       \
    EXPECT_EQ(c.sensor.source_node_id, 100 + k) << #sensor;    \
    EXPECT_EQ(c.sensor.subject_id, 3000 + k) << #sensor;       \
    EXPECT_NE(drivers.sensor.subject_id, 3000 + k) << #sensor; \
    ++k;
    HAL_CAN_SENSORS(CHECK_IDS)
#undef CHECK_IDS
}

TEST_F(Network, RegisteredSensorsDefaultToTheirDriversIds) {
    const can_network::CanNetworkConfig c = settings.config();
    const can_network::CanNetworkConfig drivers;
#define CHECK_DEFAULTS(name, Sample, topic)                                 \
    EXPECT_EQ(c.name.source_node_id, drivers.name.source_node_id) << #name; \
    EXPECT_EQ(c.name.subject_id, drivers.name.subject_id) << #name;
    HAL_CAN_SENSORS(CHECK_DEFAULTS)
#undef CHECK_DEFAULTS
}

// Names as the convention says (CAN_<X>_NODE, CAN_<X>_SUBJ, at most 16 characters), node-IDs
// within 0..127 and subject-IDs within the unregulated 0..6143.
TEST(NetworkRegistration, IdParametersFollowTheConvention) {
    for (size_t k = 0; k < boards::kCanSensorIdParamCount; ++k) {
        const core::ParamDef& d = boards::kCanSensorIdParams[k];
        const std::string name = d.name;
        const std::string suffix = k % 2 == 0 ? "_NODE" : "_SUBJ";
        EXPECT_EQ(name.rfind("CAN_", 0), 0u) << name;
        ASSERT_GT(name.size(), suffix.size()) << name;
        EXPECT_EQ(name.substr(name.size() - suffix.size()), suffix) << name;
        EXPECT_LE(name.size(), core::ParamRegistry::kMaxNameLength) << name;
        EXPECT_EQ(d.max_value, k % 2 == 0 ? 127.f : 6143.f) << name;
        EXPECT_GE(d.default_value, 0.f) << name;
        EXPECT_LE(d.default_value, d.max_value) << name;
    }
}

// Every node-ID the defaults give is one node's: two sensors on one ID would each take the
// other's transfers for their own (the drivers filter by source).
TEST(NetworkNodes, DefaultNodeIdsAreDistinct) {
    std::vector<std::pair<std::string, int>> nodes;
    for (const auto& f : boards::kCanNetworkParams) {
        const std::string name = f.def.name;
        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_NODE") == 0)
            nodes.emplace_back(name, static_cast<int>(f.def.default_value));
    }
    for (const core::ParamDef& d : boards::kCanSensorIdParams) {
        const std::string name = d.name;
        if (name.size() > 5 && name.compare(name.size() - 5, 5, "_NODE") == 0)
            nodes.emplace_back(name, static_cast<int>(d.default_value));
    }
    nodes.emplace_back("CAN_NODE_ID", 1);
    ASSERT_GE(nodes.size(), 6u);
    for (size_t i = 0; i < nodes.size(); ++i)
        for (size_t j = i + 1; j < nodes.size(); ++j)
            EXPECT_NE(nodes[i].second, nodes[j].second) << nodes[i].first << " and " << nodes[j].first;
}
