#pragma once
#include <Eigen/Core>

namespace failsafe {

// Return to the take-off point, as a setpoint generator: climb straight up to the return height
// (or stay higher, if the vehicle already is), fly home level at the return speed, and ask to
// land once over home. Positions are local NED; heights are above home.
class ReturnPlanner {
public:
    enum class Stage : uint8_t { Climb,
                                 Transit,
                                 Land };
    struct Config {
        float height_m = 15.f;  // FS_RTL_ALT
        float speed_m_s = 5.f;  // FS_RTL_SPD
        float arrive_radius_m = 1.f;
    };
    struct Output {
        Eigen::Vector3f position_m = Eigen::Vector3f::Zero();
        float max_speed_m_s = 0.f;
        Stage stage = Stage::Climb;
    };

    void start(const Eigen::Vector3f& position, const Eigen::Vector3f& home, const Config& config);
    Output update(const Eigen::Vector3f& position);

private:
    Config config_;
    Eigen::Vector3f home_ = Eigen::Vector3f::Zero();
    Eigen::Vector3f climb_to_ = Eigen::Vector3f::Zero();
    Stage stage_ = Stage::Climb;
};

}  // namespace failsafe
