#pragma once
#include "firmware/modules/detection/pinhole.hpp"

namespace detection {

// A detection seen with a known bed height: the ray through the pixels meets the plane
// z = plane_down_m, and the camera's distance says where along the ray too. Both are combined
// by their variances as the weighted least-squares point of the four observations (u, v, the
// distance, the plane's height) with their noise variances, by Gauss-Newton from the course's
// point (which satisfies the first three exactly). Its covariance is the inverse of the
// information J^T W J. Where the plane is steep to the ray (looking down) the plane fixes the
// point to its own few centimetres; at a grazing ray it weighs little, and the distance keeps
// its say. Without a plane (infinite variance) it is the course's point.
// False (out untouched) when the geometry is degenerate (target behind the camera, singular
// information).
bool intersect_with_plane(const CameraModel& camera, const ImageMeasurement& m, const CameraPose& pose,
                          float plane_down_m, float plane_var_m2, PointEstimate& out);

}  // namespace detection
