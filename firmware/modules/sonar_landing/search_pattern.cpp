#include "firmware/modules/sonar_landing/search_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace sonar_landing {

float track_spacing(float footprint_radius_m, float pad_size_m, float overlap) {
    return 2.f * (footprint_radius_m + 0.5f * pad_size_m) * overlap;
}

namespace {

size_t lawn_mower(const SearchArea& area, float spacing, float margin, bool on_borders, Eigen::Vector2f* out,
                  size_t capacity) {
    const float half = 0.5f * area.size_m;
    // Enough tracks that every point of the area is within half a spacing of one: each track
    // covers a strip of one spacing, centred in it (the first strip starts at the border).
    // on_borders: on the strips' borders instead (one more track), where the centred tracks'
    // swaths are thinnest.
    const int strips = std::max(1, static_cast<int>(std::ceil(area.size_m / spacing)));
    const int tracks = on_borders ? strips + 1 : strips;
    const float offset = on_borders ? 0.f : 0.5f;
    size_t n = 0;
    for (int k = 0; k < tracks; ++k) {
        const float east =
            area.centre.y() - half + area.size_m * (static_cast<float>(k) + offset) / static_cast<float>(strips);
        const float south_end = area.centre.x() - half - margin;
        const float north_end = area.centre.x() + half + margin;
        const bool northbound = (k % 2) == 0;
        if (n + 2 > capacity) return n;
        out[n++] = Eigen::Vector2f(northbound ? south_end : north_end, east);
        out[n++] = Eigen::Vector2f(northbound ? north_end : south_end, east);
    }
    return n;
}

size_t spiral(const SearchArea& area, float spacing, float margin, Eigen::Vector2f* out, size_t capacity) {
    // Legs east, north, west, south... of 1, 1, 2, 2, 3, 3 spacings (an Ulam-style square spiral).
    const Eigen::Vector2f directions[4] = {Eigen::Vector2f(0.f, 1.f), Eigen::Vector2f(1.f, 0.f),
                                           Eigen::Vector2f(0.f, -1.f), Eigen::Vector2f(-1.f, 0.f)};
    const float reach = 0.5f * area.size_m + margin;
    size_t n = 0;
    Eigen::Vector2f p = area.centre;
    if (capacity == 0) return 0;
    out[n++] = p;
    for (int leg = 0; n < capacity; ++leg) {
        const int ring = leg / 2 + 1;  // every two legs the spiral grows by one spacing
        const float length = spacing * static_cast<float>(ring);
        p += directions[leg % 4] * length;
        out[n++] = p;
        // Finished once the spiral's last full ring lies outside the area plus margin on every side.
        if (static_cast<float>(ring) * spacing * 0.5f > reach + spacing && leg % 4 == 3) break;
    }
    return n;
}

}  // namespace

size_t make_pattern(PatternType type, const SearchArea& area, float spacing_m, float margin_m,
                    Eigen::Vector2f* out, size_t capacity, int sweep) {
    if (!(spacing_m > 0.f) || !(area.size_m >= 0.f)) return 0;
    return type == PatternType::Spiral ? spiral(area, spacing_m, margin_m, out, capacity)
                                       : lawn_mower(area, spacing_m, margin_m, sweep % 2 == 1, out, capacity);
}

}  // namespace sonar_landing
