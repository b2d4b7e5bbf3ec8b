#include "firmware/modules/estimator/estimator_module.hpp"

namespace estimator {

const core::ParamDef kEstimatorParams[] = {
    {"ATT_KP", core::ParamType::Float, 1.0f, 0.f, 20.f, "1/s", "attitude: accelerometer tilt correction gain"},
    {"ATT_KI", core::ParamType::Float, 0.005f, 0.f, 5.f, "1/s^2", "attitude: gyro bias learning gain"},
    {"ATT_HDG_KP", core::ParamType::Float, 0.5f, 0.f, 10.f, "1/s", "heading correction gain from fix acceleration"},
    {"ATT_HDG_KI", core::ParamType::Float, 0.001f, 0.f, 2.f, "1/s^2", "z gyro bias learning from heading"},
    {"ATT_HDG_MIN_ACC", core::ParamType::Float, 0.6f, 0.1f, 10.f, "m/s^2",
     "horizontal acceleration needed to observe heading"},
    {"ATT_HDG_TAU", core::ParamType::Float, 0.5f, 0.05f, 5.f, "s", "low-pass of the heading aiding signals"},
    {"EKF_ACC_NOISE", core::ParamType::Float, 0.35f, 0.01f, 10.f, "m/s^2", "acceleration input noise"},
    {"EKF_BIAS_WALK", core::ParamType::Float, 0.02f, 0.f, 1.f, "m/s^3", "accelerometer bias random walk"},
    {"EKF_GATE", core::ParamType::Float, 8.f, 1.f, 100.f, "sigma", "position fix innovation gate"},
};
const size_t kEstimatorParamCount = sizeof(kEstimatorParams) / sizeof(kEstimatorParams[0]);

}  // namespace estimator
