#pragma once
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

namespace tracking {

// Matrix exponential by scaling and squaring with a Taylor series: scale A by 2^-s until its
// 1-norm is at most 0.5, sum 12 terms (truncation below 1e-13 relative), square s times. Written
// here instead of Eigen's MatrixFunctions, whose Pade solve pulls a blocked triangular solver with
// a heap fallback into the image: the boards link without malloc.
template <int K>
Eigen::Matrix<float, K, K> matrix_exponential(const Eigen::Matrix<float, K, K>& a) {
    using Mat = Eigen::Matrix<float, K, K>;
    const float norm = a.cwiseAbs().colwise().sum().maxCoeff();
    int squarings = 0;
    float scale = 1.f;
    while (norm * scale > 0.5f && squarings < 30) {
        scale *= 0.5f;
        ++squarings;
    }
    const Mat as = a * scale;
    Mat term = Mat::Identity();
    Mat sum = Mat::Identity();
    for (int k = 1; k <= 12; ++k) {
        term = (term * as) / static_cast<float>(k);
        sum += term;
    }
    for (int i = 0; i < squarings; ++i) sum = sum * sum;
    return sum;
}

// Linear Kalman filter with M states and N measurements on fixed-size Eigen matrices (course
// chapter 4). The continuous model x' = F x + G u is discretised with Van Loan's method
// (eq. 4.8-4.12): B = expm([-F, G G^T; 0, F^T] dt), Phi = B22^T, Q = Phi B12.
// Allocation-free for N <= 4 (the inverse of S is closed-form there).
template <int M, int N>
class KalmanFilter {
public:
    using StateVector = Eigen::Matrix<float, M, 1>;
    using StateMatrix = Eigen::Matrix<float, M, M>;
    using MeasurementVector = Eigen::Matrix<float, N, 1>;
    using MeasurementMatrix = Eigen::Matrix<float, N, N>;
    using MeasurementModel = Eigen::Matrix<float, N, M>;

    // f: dynamic matrix, h: measurement matrix, dt: prediction period, x0: initial state,
    // p0_variances: the initial covariance's diagonal, w: system-noise standard deviations (the
    // diagonal of G).
    void init(const StateMatrix& f, const MeasurementModel& h, float dt, const StateVector& x0,
              const StateVector& p0_variances, const StateVector& w) {
        f_ = f;
        h_ = h;
        dt_ = dt;
        x_ = x0;
        p_ = p0_variances.asDiagonal();
        set_system_noise(w);
    }

    void set_system_noise(const StateVector& w) {
        using Block = Eigen::Matrix<float, 2 * M, 2 * M>;
        const StateMatrix g = w.asDiagonal();
        Block a = Block::Zero();
        a.template topLeftCorner<M, M>() = -f_;
        a.template topRightCorner<M, M>() = g * g.transpose();
        a.template bottomRightCorner<M, M>() = f_.transpose();
        a *= dt_;
        const Block b = matrix_exponential<2 * M>(a);
        phi_ = b.template bottomRightCorner<M, M>().transpose();
        q_ = phi_ * b.template topRightCorner<M, M>();
        q_ = 0.5f * (q_ + q_.transpose());  // exact maths is symmetric; float rounding is not
        ++discretisations_;
    }

    void predict() {
        x_ = phi_ * x_;
        p_ = phi_ * p_ * phi_.transpose() + q_;
    }

    // The extended filter's prediction, for a model whose transition is nonlinear (the turn
    // model): the mean moved by the model itself, the covariance by its Jacobian and the step's
    // noise. Leaves the Van Loan Phi and Q of the linear model alone.
    void predict(const StateVector& x_next, const StateMatrix& jacobian, const StateMatrix& q) {
        x_ = x_next;
        p_ = jacobian * p_ * jacobian.transpose() + q;
        p_ = 0.5f * (p_ + p_.transpose());
    }

    void set_measurement_model(const MeasurementModel& h) { h_ = h; }

    // The innovation z - H x and its normalised square y^T S^-1 y against S = H P H^T + R, the
    // statistic a gate compares with a chi-square quantile of N degrees of freedom. False (and
    // nis untouched) when S is not positive definite.
    bool normalised_innovation(const MeasurementVector& z, const MeasurementMatrix& r, float& nis) const {
        if (!z.allFinite() || !r.allFinite()) return false;
        const MeasurementMatrix s = h_ * p_ * h_.transpose() + r;
        if (!positive_definite(s)) return false;
        const MeasurementVector y = z - h_ * x_;
        nis = y.dot(s.inverse() * y);
        return std::isfinite(nis);
    }

    // K = P H^T (H P H^T + R)^-1, x += K (z - H x), P = (I - K H) P. Refuses (false, nothing
    // changed) a non-finite z or R, or an innovation covariance that is not positive definite.
    bool correct(const MeasurementVector& z, const MeasurementMatrix& r) {
        if (!z.allFinite() || !r.allFinite()) return false;
        const MeasurementMatrix s = h_ * p_ * h_.transpose() + r;
        if (!positive_definite(s)) return false;
        // The gain uses S's fixed-size inverse (closed form up to 4x4), so that no blocked
        // solver with a heap fallback is linked.
        const Eigen::Matrix<float, M, N> k = p_ * h_.transpose() * s.inverse();
        x_ = x_ + k * (z - h_ * x_);
        p_ = (StateMatrix::Identity() - k * h_) * p_;
        p_ = 0.5f * (p_ + p_.transpose());
        return true;
    }

    // Sylvester's criterion: every leading principal minor positive. Closed-form determinants for
    // the sizes used; Eigen's LLT would link a blocked solver (and malloc) into board images.
    static bool positive_definite(const MeasurementMatrix& s) {
        static_assert(N <= 4, "closed-form minors only up to 4x4");
        if (!(s(0, 0) > 0.f)) return false;
        if constexpr (N >= 2) {
            if (!(s.template topLeftCorner<2, 2>().determinant() > 0.f)) return false;
        }
        if constexpr (N >= 3) {
            if (!(s.template topLeftCorner<3, 3>().determinant() > 0.f)) return false;
        }
        if constexpr (N >= 4) {
            if (!(s.template topLeftCorner<4, 4>().determinant() > 0.f)) return false;
        }
        return true;
    }

    const StateVector& state() const { return x_; }
    StateVector variances() const { return p_.diagonal(); }
    const StateMatrix& covariance() const { return p_; }
    const StateMatrix& phi() const { return phi_; }
    const StateMatrix& q() const { return q_; }
    float dt() const { return dt_; }
    unsigned discretisations() const { return discretisations_; }

    void set_state(const StateVector& x) { x_ = x; }
    void set_covariance(const StateMatrix& p) { p_ = p; }

private:
    StateMatrix f_ = StateMatrix::Zero();
    MeasurementModel h_ = MeasurementModel::Zero();
    StateMatrix phi_ = StateMatrix::Identity();
    StateMatrix q_ = StateMatrix::Zero();
    StateMatrix p_ = StateMatrix::Identity();
    StateVector x_ = StateVector::Zero();
    float dt_ = 0.f;
    unsigned discretisations_ = 0;
};

}  // namespace tracking
