#pragma once
#include "firmware/modules/tracking/kalman_filter.hpp"

namespace tracking {

// The course's target model (eq. 4.1-4.3): state (px, py, pz, vx, vy, vz), constant velocity,
// position measured.
using TargetFilter = KalmanFilter<6, 3>;

inline TargetFilter::StateMatrix constant_velocity_f() {
    TargetFilter::StateMatrix f = TargetFilter::StateMatrix::Zero();
    f.topRightCorner<3, 3>().setIdentity();
    return f;
}

inline TargetFilter::MeasurementModel position_measurement_h() {
    TargetFilter::MeasurementModel h = TargetFilter::MeasurementModel::Zero();
    h.leftCols<3>().setIdentity();
    return h;
}

}  // namespace tracking
