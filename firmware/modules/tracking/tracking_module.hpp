#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/modules/tracking/constant_velocity_model.hpp"
#include "firmware/modules/tracking/detection_queue.hpp"
#include "firmware/modules/tracking/track_confirmation.hpp"
#include "firmware/modules/tracking/turn_model.hpp"
#include "firmware/msg/target_position_ned.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace tracking {

// The target tracker task. Two motion models in the one Kalman framework, TRK_MODEL choosing:
// the course's 6-state constant-velocity filter (Van Loan, re-discretised only when a TRK_SIG_*
// value really changes) and a road vehicle's coordinated turn (7 states, the turn rate added;
// extended filter), the default, because the truck drives bends and a straight-line model lags
// every one of them.
//
// Detections carry their exposure time and reach the tracker TRK_CAM_DELAY (plus up to one
// detector period) later. The filter therefore runs at a delayed horizon, now minus that latency
// (the scheme of the navigation filter's fix fusion): a detection waits in a small queue until
// the horizon reaches its exposure and is fused against the state of that instant; what is
// published is the horizon's state carried forward to now by the model, with its covariance.
// Each detection passes an innovation gate first (NIS against TRK_NIS_GATE, 3 degrees of
// freedom); TRK_GATE_RESET gated in a row means the track is wrong, and the next starts a new one.
// A track is published as confirmed (TrackConfirmation, TRK_CONF_*) once a run of detections at
// the camera's rate says it is the truck and not stray detections: what may be pursued.
class TrackingModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam sig_px;       // TRK_SIG_PX
        core::FloatParam sig_py;       // TRK_SIG_PY
        core::FloatParam sig_pz;       // TRK_SIG_PZ
        core::FloatParam sig_vx;       // TRK_SIG_VX
        core::FloatParam sig_vy;       // TRK_SIG_VY
        core::FloatParam sig_vz;       // TRK_SIG_VZ
        core::FloatParam init_var_p;   // TRK_INIT_VAR_P
        core::FloatParam init_var_v;   // TRK_INIT_VAR_V
        core::FloatParam lost_time;    // TRK_LOST_TIME
        core::IntParam model;          // TRK_MODEL
        core::FloatParam sig_w;        // TRK_SIG_W
        core::FloatParam sig_w_far;    // TRK_SIG_W_FAR
        core::FloatParam far_var;      // TRK_FAR_VAR
        core::FloatParam init_var_w;   // TRK_INIT_VAR_W
        core::FloatParam cam_delay;    // TRK_CAM_DELAY
        core::FloatParam nis_gate;     // TRK_NIS_GATE
        core::IntParam gate_reset;     // TRK_GATE_RESET
        core::FloatParam man_acc;      // TRK_MAN_ACC
        core::FloatParam man_nis;      // TRK_MAN_NIS
        core::FloatParam bed_h;        // TRK_BED_H
        core::FloatParam bed_sd;       // TRK_BED_SD
        core::FloatParam init_var_vz;  // TRK_INIT_VAR_VZ
        core::IntParam conf_hits;      // TRK_CONF_HITS
        core::FloatParam conf_gap;     // TRK_CONF_GAP
        core::FloatParam conf_age;     // TRK_CONF_AGE
        core::FloatParam conf_var;     // TRK_CONF_VAR
    };

    static constexpr uint16_t kRateHz = 50;
    static constexpr float kNoiseTolerance = 1e-5f;  // relative, see noise_changed()
    // The detector runs at 20 Hz: a detection waits up to one of its periods to be published.
    static constexpr float kDetectorLatencyS = 0.05f;
    enum class Model : uint8_t { ConstantVelocity = 0,
                                 ConstantTurn = 1 };
    using TurnFilter = KalmanFilter<kTurnStates, 3>;

    explicit TrackingModule(const modules::ModuleContext& context);

    bool init();
    void update();

    const TargetFilter& filter() const { return cv_; }
    const TurnFilter& turn_filter() const { return ct_; }
    Model model() const { return model_; }
    unsigned discretisations() const { return cv_.discretisations(); }
    uint32_t rejected() const { return rejected_; }
    uint32_t gated() const { return gated_; }
    uint32_t resets() const { return resets_; }
    uint32_t manoeuvres() const { return manoeuvres_; }
    bool confirmed() const { return initialised_ && confirmation_.confirmed(); }
    // The last detection fused was far (its mean variance over TRK_FAR_VAR): TRK_SIG_W_FAR applies.
    bool far() const { return far_; }
    // The instant the filter's state is for (the delayed horizon).
    uint64_t filter_time_us() const { return filter_time_us_; }

private:
    void refresh_params();
    void start_track(const PendingDetection& d);
    void advance_to(uint64_t horizon_us);
    void fuse(const PendingDetection& d);
    bool fresh(uint64_t now_us) const;  // corrected within TRK_LOST_TIME of now_us
    uint64_t latency_us() const;
    // The active filter's state and covariance in the turn model's 7 states (turn rate 0 and
    // certain for the constant-velocity model, which is the turn model with omega = 0).
    void horizon_state(TurnVector& x, TurnMatrix& p) const;
    void note_precision(const PendingDetection& d);  // far or near, by the detection's covariance
    TurnNoise current_noise() const;                 // the turn model's, quieter while far
    float horizontal_variance() const;               // the active filter's, at the horizon
    void publish(uint64_t now_us);

    core::Subscription<msg::TargetPositionNed> detections_;
    core::Topic<msg::TargetPositionNedFiltered>& estimate_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;

    TargetFilter cv_;
    TurnFilter ct_;
    TurnNoise turn_noise_;
    DetectionQueue queue_;
    TrackConfirmation confirmation_;
    Model model_ = Model::ConstantTurn;
    TargetFilter::StateVector noise_ = TargetFilter::StateVector::Zero();
    bool initialised_ = false;
    bool configured_ = false;
    bool far_ = false;
    uint64_t filter_time_us_ = 0;
    uint64_t last_correction_us_ = 0;
    uint32_t corrections_ = 0;
    uint32_t rejected_ = 0;
    uint32_t gated_ = 0;
    uint32_t gated_in_a_row_ = 0;
    uint32_t resets_ = 0;
    uint32_t manoeuvres_ = 0;  // gated detections taken as a manoeuvre
    float last_nis_ = 0.f;
};

}  // namespace tracking
