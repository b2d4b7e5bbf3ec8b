#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "firmware/core/printer.hpp"
#include "hal/clock.hpp"

namespace core {

// A row of the static task table, ArduPilot style: the whole schedule readable in one screen.
struct TaskDef {
    const char* name;
    void (*run)(void* context);
    void* context;
    uint16_t rate_hz;
    uint32_t budget_us;
};

// Binds a member function to the plain function pointer a TaskDef holds:
//   DC_TASK("control", control, &ControlModule::update, 250, 400)
template <class T, void (T::*Method)()>
void call_member(void* context) {
    (static_cast<T*>(context)->*Method)();
}
#define DC_TASK(name, object, method, rate_hz, budget_us)                                         \
    ::core::TaskDef {                                                                             \
        name, &::core::call_member<std::remove_reference_t<decltype(object)>, method>, &(object), \
            rate_hz, budget_us                                                                    \
    }

struct TaskStats {
    uint32_t runs = 0;
    uint32_t overruns = 0;  // runs longer than the task's budget
    uint32_t slips = 0;     // runs started a whole base period or more after they were due
    uint64_t total_ns = 0;
    uint32_t min_ns = 0;
    uint32_t max_ns = 0;
    uint32_t last_ns = 0;
    uint32_t mean_ns() const { return runs ? static_cast<uint32_t>(total_ns / runs) : 0; }
};

// Cooperative fixed-rate scheduler. tick() is called once per base period (by SysTick on a board,
// by the simulator in lockstep); it runs, in table order, every task whose due time has come.
// Due times advance by whole task periods of mission time, so rates are exact on average even
// when a period is not a whole number of ticks; a task that fell a base period behind counts a
// slip and is re-aligned instead of being run several times to catch up.
class Scheduler {
public:
    static constexpr size_t kMaxTasks = 24;

    Scheduler(const hal::Clock& clock, uint32_t base_rate_hz);

    // False when the table is too long, a rate is 0 or above the base rate, or a name is missing.
    bool set_tasks(const TaskDef* tasks, size_t count);

    void tick();

    size_t task_count() const { return count_; }
    const TaskDef& task(size_t i) const { return tasks_[i]; }
    const TaskStats& stats(size_t i) const { return stats_[i]; }
    uint32_t base_rate_hz() const { return base_rate_hz_; }
    uint64_t ticks() const { return ticks_; }
    void reset_stats();

    // The console's `top`: per-task rate, mean/max time, budget, overruns, slips.
    void print_top(Printer& out) const;

private:
    const hal::Clock& clock_;
    uint32_t base_rate_hz_;
    uint32_t base_period_us_;
    const TaskDef* tasks_ = nullptr;
    size_t count_ = 0;
    uint64_t next_due_us_[kMaxTasks] = {};
    uint32_t period_us_[kMaxTasks] = {};
    TaskStats stats_[kMaxTasks] = {};
    uint64_t ticks_ = 0;
    uint64_t stats_start_us_ = 0;
    bool started_ = false;
};

}  // namespace core
