#pragma once
#include <cstddef>
#include <cstdint>

#include "boards/common/spsc_ring.hpp"
#include "drivers/cyphal/node.hpp"
#include "firmware/core/param_set.hpp"
#include "hal/clock.hpp"

namespace boards {

// Mission time from the simulator, for HIL lockstep: the simulator publishes its time as a
// uavcan.time.SynchronizedTimestamp.1.0 (uint56 microseconds, little-endian, 7 bytes: one frame)
// on subject HIL_TIME_SUBJ after the sensor messages of each step. The board runs exactly one
// scheduler tick per time message, at that time, then answers on HIL_DONE_SUBJ with the same
// type and time ("step done", after that tick's outputs such as motor setpoints); the simulator
// waits for it before the next step. So a run depends on the message sequence only, not on how
// fast QEMU or the host happen to be.
//
// profile_ns() still measures real execution time (SysTick / cycle counter): it never feeds
// back into behaviour.
class LockstepClock : public hal::Clock {
public:
    static constexpr uint32_t kPendingSteps = 16;
    static constexpr size_t kPayloadBytes = 7;

    explicit LockstepClock(const hal::Clock& profile_source) : profile_(profile_source) {}

    // Subscribes to the time subject and advertises the step-done subject. False when the node
    // refuses either.
    bool attach(cyphal::Node& node, uint16_t time_subject_id, uint16_t done_subject_id);

    uint64_t now_us() const override { return now_us_; }
    uint64_t profile_ns() const override { return profile_.profile_ns(); }

    // One received time message: decoded and queued as the next step. A time that does not move
    // forward from the last queued one, or a payload shorter than 7 bytes, is counted and dropped.
    void on_time_message(const uint8_t* payload, size_t size);

    // Advances now_us() to the next queued step; false when none is pending. The main loop calls
    // it and runs one tick per true.
    bool take_step();
    // After the tick of a step: publishes its time on the step-done subject.
    void step_done();

    uint32_t steps() const { return steps_; }
    uint32_t rejected() const { return rejected_; }
    uint32_t overruns() const { return pending_.overruns(); }

private:
    static void on_transfer(void* context, const cyphal::Transfer& transfer);

    const hal::Clock& profile_;
    cyphal::Node* node_ = nullptr;
    int done_publication_ = -1;
    SpscRing<uint64_t, kPendingSteps> pending_;
    uint64_t now_us_ = 0;
    uint64_t last_queued_us_ = 0;
    bool any_queued_ = false;
    uint32_t steps_ = 0;
    uint32_t rejected_ = 0;
};

// The clock a hal::Platform carries on a board that can run either way: SysTick (flight, and the
// default) or, when HIL_LOCKSTEP is set, the simulator's time. Chosen once at start.
class BoardClock : public hal::Clock {
public:
    explicit BoardClock(const hal::Clock& free_running) : free_running_(free_running) {}
    void follow(const hal::Clock& lockstep) { lockstep_ = &lockstep; }
    bool lockstep() const { return lockstep_ != nullptr; }
    uint64_t now_us() const override { return lockstep_ ? lockstep_->now_us() : free_running_.now_us(); }
    uint64_t profile_ns() const override { return free_running_.profile_ns(); }

private:
    const hal::Clock& free_running_;
    const hal::Clock* lockstep_ = nullptr;
};

// HIL_LOCKSTEP (0/1), HIL_TIME_SUBJ, HIL_DONE_SUBJ; read at start like the CAN port parameters.
struct HilParams {
    core::IntParam lockstep, time_subject, done_subject;
};
extern const core::ParamField<HilParams> kHilParams[3];

class HilSettings {
public:
    bool add(core::ParamRegistry& registry) { return binding_.add(registry, kHilParams, p_); }
    bool lockstep() const { return binding_.get(p_.lockstep) != 0; }
    uint16_t time_subject() const { return static_cast<uint16_t>(binding_.get(p_.time_subject)); }
    uint16_t done_subject() const { return static_cast<uint16_t>(binding_.get(p_.done_subject)); }

private:
    core::ParamBinding binding_;
    HilParams p_;
};

}  // namespace boards
