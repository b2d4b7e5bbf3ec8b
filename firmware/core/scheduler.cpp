#include "firmware/core/scheduler.hpp"

namespace core {

Scheduler::Scheduler(const hal::Clock& clock, uint32_t base_rate_hz)
    : clock_(clock),
      base_rate_hz_(base_rate_hz == 0 ? 1 : base_rate_hz),
      base_period_us_(1000000u / (base_rate_hz == 0 ? 1 : base_rate_hz)) {}

bool Scheduler::set_tasks(const TaskDef* tasks, size_t count) {
    if (count > kMaxTasks) return false;
    for (size_t k = 0; k < count; ++k) {
        if (tasks[k].name == nullptr || tasks[k].run == nullptr) return false;
        if (tasks[k].rate_hz == 0 || tasks[k].rate_hz > base_rate_hz_) return false;
    }
    tasks_ = tasks;
    count_ = count;
    for (size_t k = 0; k < count; ++k) period_us_[k] = 1000000u / tasks[k].rate_hz;
    started_ = false;
    reset_stats();
    return true;
}

void Scheduler::reset_stats() {
    for (size_t k = 0; k < kMaxTasks; ++k) stats_[k] = TaskStats{};
    stats_start_us_ = clock_.now_us();
}

void Scheduler::tick() {
    uint64_t now = clock_.now_us();
    if (!started_) {
        // Every task is due at the first tick; from then on each keeps its own phase.
        for (size_t k = 0; k < count_; ++k) next_due_us_[k] = now;
        stats_start_us_ = now;
        started_ = true;
    }
    ++ticks_;
    // One reading of the profiling clock ends a run and starts the next: on the host a reading
    // costs about as much as a small task (40 ns), and two a run were 7 % of a SITL tick. A run's
    // time so also holds the previous run's bookkeeping and the due tests in between (a few
    // instructions).
    uint64_t mark = 0;
    bool marked = false;
    for (size_t k = 0; k < count_; ++k) {
        if (now < next_due_us_[k]) continue;
        TaskStats& s = stats_[k];
        if (now - next_due_us_[k] >= base_period_us_) {
            ++s.slips;
            next_due_us_[k] = now;  // re-align rather than burst to catch up
        }
        next_due_us_[k] += period_us_[k];

        if (!marked) {
            mark = clock_.profile_ns();
            marked = true;
        }
        tasks_[k].run(tasks_[k].context);
        const uint64_t end = clock_.profile_ns();
        uint64_t elapsed = end - mark;
        mark = end;
        uint32_t ns = elapsed > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(elapsed);

        if (s.runs == 0 || ns < s.min_ns) s.min_ns = ns;
        if (ns > s.max_ns) s.max_ns = ns;
        s.last_ns = ns;
        s.total_ns += ns;
        ++s.runs;
        if (ns > static_cast<uint64_t>(tasks_[k].budget_us) * 1000u) ++s.overruns;
    }
}

void Scheduler::print_top(Printer& out) const {
    uint64_t span_us = clock_.now_us() - stats_start_us_;
    double span_s = static_cast<double>(span_us) * 1e-6;
    out.printf("%-14s %7s %7s %9s %9s %9s %8s %6s\n", "task", "rate", "target", "mean_us", "max_us", "budget_us",
               "overruns", "slips");
    uint64_t busy_ns = 0;
    for (size_t k = 0; k < count_; ++k) {
        const TaskStats& s = stats_[k];
        double rate = span_s > 0 ? static_cast<double>(s.runs) / span_s : 0.0;
        out.printf("%-14s %7.1f %7u %9.1f %9.1f %9lu %8lu %6lu\n", tasks_[k].name, rate,
                   static_cast<unsigned>(tasks_[k].rate_hz), static_cast<double>(s.mean_ns()) * 1e-3,
                   static_cast<double>(s.max_ns) * 1e-3, static_cast<unsigned long>(tasks_[k].budget_us),
                   static_cast<unsigned long>(s.overruns), static_cast<unsigned long>(s.slips));
        busy_ns += s.total_ns;
    }
    double load = span_us > 0 ? static_cast<double>(busy_ns) / (static_cast<double>(span_us) * 10.0) : 0.0;
    out.printf("%lu ticks at %lu Hz over %.1f s; CPU time in tasks %.1f %% of mission time\n",
               static_cast<unsigned long>(ticks_), static_cast<unsigned long>(base_rate_hz_), span_s, load);
}

}  // namespace core
