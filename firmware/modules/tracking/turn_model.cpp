#include "firmware/modules/tracking/turn_model.hpp"

#include <cmath>

namespace tracking {

namespace {
// sin(w t)/w, (1 - cos(w t))/w and their derivatives in w, with the series where w t is so small
// that the closed forms would cancel to noise in float.
struct TurnTerms {
    float a = 0.f;   // sin(wt)/w
    float b = 0.f;   // (1 - cos(wt))/w
    float da = 0.f;  // d a / d w
    float db = 0.f;  // d b / d w
    float c = 1.f;   // cos(wt)
    float s = 0.f;   // sin(wt)
};

TurnTerms terms(float w, float t) {
    TurnTerms r;
    const float wt = w * t;
    r.c = std::cos(wt);
    r.s = std::sin(wt);
    if (std::fabs(wt) < 1e-2f) {
        const float t2 = t * t, wt2 = wt * wt;
        r.a = t * (1.f - wt2 / 6.f);
        r.b = w * t2 * 0.5f * (1.f - wt2 / 12.f);
        r.da = -w * t2 * t / 3.f * (1.f - wt2 / 10.f);
        r.db = t2 * 0.5f * (1.f - wt2 / 4.f);
    } else {
        r.a = r.s / w;
        r.b = (1.f - r.c) / w;
        r.da = (t * r.c * w - r.s) / (w * w);
        r.db = (t * r.s * w - (1.f - r.c)) / (w * w);
    }
    return r;
}
}  // namespace

TurnVector turn_transition(const TurnVector& x, float tau_s) {
    const TurnTerms k = terms(x(6), tau_s);
    TurnVector out = x;
    out(0) = x(0) + k.a * x(3) - k.b * x(4);
    out(1) = x(1) + k.b * x(3) + k.a * x(4);
    out(2) = x(2) + tau_s * x(5);
    out(3) = k.c * x(3) - k.s * x(4);
    out(4) = k.s * x(3) + k.c * x(4);
    return out;
}

TurnMatrix turn_jacobian(const TurnVector& x, float tau_s) {
    const TurnTerms k = terms(x(6), tau_s);
    TurnMatrix f = TurnMatrix::Identity();
    f(0, 3) = k.a;
    f(0, 4) = -k.b;
    f(1, 3) = k.b;
    f(1, 4) = k.a;
    f(2, 5) = tau_s;
    f(3, 3) = k.c;
    f(3, 4) = -k.s;
    f(4, 3) = k.s;
    f(4, 4) = k.c;
    f(0, 6) = k.da * x(3) - k.db * x(4);
    f(1, 6) = k.db * x(3) + k.da * x(4);
    f(3, 6) = -tau_s * (k.s * x(3) + k.c * x(4));
    f(4, 6) = tau_s * (k.c * x(3) - k.s * x(4));
    return f;
}

TurnMatrix turn_process_noise(const TurnNoise& noise, float tau_s) {
    const float t = std::fabs(tau_s);
    TurnMatrix q = TurnMatrix::Zero();
    for (int i = 0; i < 3; ++i) {
        const float sv2 = noise.sigma_velocity(i) * noise.sigma_velocity(i);
        const float sp2 = noise.sigma_position(i) * noise.sigma_position(i);
        q(i, i) = sp2 * t + sv2 * t * t * t / 3.f;
        q(i, i + 3) = q(i + 3, i) = sv2 * t * t / 2.f;
        q(i + 3, i + 3) = sv2 * t;
    }
    q(6, 6) = noise.sigma_turn_rate * noise.sigma_turn_rate * t;
    return q;
}

TurnMatrix manoeuvre_noise(const TurnVector& x, float sigma_a, float tau_s) {
    TurnMatrix q = TurnMatrix::Zero();
    const float a2 = sigma_a * sigma_a;
    const float t = std::fabs(tau_s);
    for (int i = 0; i < 2; ++i) {
        q(i, i) = a2 * t * t * t * t / 4.f;
        q(i, i + 3) = q(i + 3, i) = a2 * t * t * t / 2.f;
        q(i + 3, i + 3) = a2 * t * t;
    }
    // The turn rate jumped by d_omega at the interval's start (sigma: sa / |v|): the velocity has
    // turned since by d_omega tau along v's perpendicular, the position by half that times tau,
    // all of it together. Rank one, so one detection corrects the turn rate at once.
    const float speed = std::fmax(1.f, std::hypot(x(3), x(4)));
    const float var_w = a2 / (speed * speed);
    TurnVector g = TurnVector::Zero();
    g(0) = -x(4) * t * t / 2.f;
    g(1) = x(3) * t * t / 2.f;
    g(3) = -x(4) * t;
    g(4) = x(3) * t;
    g(6) = 1.f;
    q += var_w * g * g.transpose();
    return q;
}

}  // namespace tracking
