#include "boards/common/lockstep_clock.hpp"

#include "drivers/cyphal/dsdl_codec.hpp"

namespace boards {

const core::ParamField<HilParams> kHilParams[3] = {
    core::param(&HilParams::lockstep, "HIL_LOCKSTEP", 0.f, 0.f, 1.f, "",
                "1: run one tick per simulator time message instead of SysTick (HIL); next start"),
    core::param(&HilParams::time_subject, "HIL_TIME_SUBJ", 1500.f, 0.f, 8191.f, "",
                "subject of the simulator's time (uavcan.time.SynchronizedTimestamp.1.0)"),
    core::param(&HilParams::done_subject, "HIL_DONE_SUBJ", 1501.f, 0.f, 8191.f, "",
                "subject on which the board reports each lockstep tick done (same type)"),
};

bool LockstepClock::attach(cyphal::Node& node, uint16_t time_subject_id, uint16_t done_subject_id) {
    node_ = &node;
    done_publication_ = node.advertise(done_subject_id, "hil.step_done (SynchronizedTimestamp.1.0)");
    return done_publication_ >= 0 &&
           node.subscribe(time_subject_id, kPayloadBytes, "hil.time (SynchronizedTimestamp.1.0)", &on_transfer, this);
}

void LockstepClock::step_done() {
    if (node_ == nullptr || done_publication_ < 0) return;
    uint8_t payload[kPayloadBytes];
    cyphal::DsdlWriter writer(payload, sizeof payload);
    writer.put_uint(now_us_, kPayloadBytes);
    node_->publish(done_publication_, payload, sizeof payload, now_us_);
}

void LockstepClock::on_transfer(void* context, const cyphal::Transfer& transfer) {
    static_cast<LockstepClock*>(context)->on_time_message(transfer.payload, transfer.size);
}

void LockstepClock::on_time_message(const uint8_t* payload, size_t size) {
    if (size < kPayloadBytes) {
        ++rejected_;
        return;
    }
    cyphal::DsdlReader reader(payload, size);
    const uint64_t t = reader.get_uint(kPayloadBytes);
    if (any_queued_ && t <= last_queued_us_) {
        ++rejected_;  // time never runs backwards or stands still between steps
        return;
    }
    if (pending_.push(t)) {
        last_queued_us_ = t;
        any_queued_ = true;
    }
}

bool LockstepClock::take_step() {
    uint64_t t;
    if (!pending_.pop(t)) return false;
    now_us_ = t;
    ++steps_;
    return true;
}

}  // namespace boards
