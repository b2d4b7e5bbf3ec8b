#pragma once
#include <cstdint>

#include "firmware/core/params.hpp"
#include "firmware/core/topic.hpp"
#include "firmware/modules/gimbal/gimbal_pointer.hpp"
#include "firmware/core/param_set.hpp"
#include "firmware/msg/gimbal_command.hpp"
#include "firmware/msg/gimbal_request.hpp"
#include "firmware/msg/target_position_ned_filtered.hpp"
#include "firmware/msg/vehicle_attitude.hpp"
#include "firmware/msg/vehicle_local_position.hpp"
#include "hal/clock.hpp"
#include "firmware/modules/module_context.hpp"

namespace gimbal {

// The gimbal controller task (course 5.1): manual angles (set_command, or a gimbal_request with
// automatic = false) or automatic pointing at the filtered target (GimbalPointer), the track
// predicted to now from the instant its state is for. Until the first command it watches
// (GMB_WATCH): it points at any track corrected lately and otherwise rests looking ahead, so a
// truck seen in passing, in any phase, stays in view and its track stays fresh. Publishes
// gimbal_command every run, angles clamped to the gimbal's range.
class GimbalModule {
public:
    // Every parameter of the module, named as the table in the .cpp names it.
    struct Params {
        core::FloatParam pitch_min;   // GMB_PITCH_MIN
        core::FloatParam pitch_max;   // GMB_PITCH_MAX
        core::FloatParam yaw_rate;    // GMB_YAW_RATE
        core::IntParam watch;         // GMB_WATCH
        core::FloatParam rest_pitch;  // GMB_REST_PITCH
        core::FloatParam lead;        // GMB_LEAD
    };

    static constexpr uint16_t kRateHz = 50;

    explicit GimbalModule(const modules::ModuleContext& context);

    bool init();
    void update();

    // A manual command overrides the automatic mode, as in the course.
    void set_command(float pitch_rad, float yaw_rad);
    void set_automatic();
    bool automatic() const { return automatic_; }

private:
    bool watching() const;
    void point_at(const msg::TargetPositionNedFiltered& t, uint64_t now, float dt);

    core::Subscription<msg::GimbalRequest> request_;
    core::Subscription<msg::TargetPositionNedFiltered> target_;
    core::Subscription<msg::VehicleAttitude> attitude_;
    core::Subscription<msg::VehicleLocalPosition> position_;
    core::Topic<msg::GimbalCommand>& out_;
    core::ParamRegistry& registry_;
    const hal::Clock& clock_;
    core::ParamBinding params_;
    Params p_;
    GimbalPointer pointer_;
    uint64_t last_update_us_ = 0;
    bool pointing_ = false;  // the pointer runs (automatic, with a target): reset it on entry
    bool automatic_ = false;
    bool commanded_ = false;  // a command (manual or automatic) ends the watch
    float pitch_ = -0.5f;
    float yaw_ = 0.f;
};

}  // namespace gimbal
