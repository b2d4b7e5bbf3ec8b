#include "firmware/app/task_table.hpp"

namespace app {

// The whole schedule of the vehicle. Order is execution order within a tick: inputs first, then
// estimation, control and outputs, then the slow mission logic and the console.
size_t build_task_table(FlightApp& a, core::TaskDef* table, size_t capacity) {
    const core::TaskDef tasks[] = {
        //       name        object  method                 rate_hz  budget_us
        DC_TASK("io",        a,      &FlightApp::run_io,      250,     200),
        DC_TASK("console",   a,      &FlightApp::run_console,  50,     500),
    };
    // io first, then the flight stack's own rows (sensors, estimator, control, outputs, the
    // mission modules: see FlightStack::add_tasks), then the console.
    if (capacity < 2) return 0;
    size_t n = 0;
    table[n++] = tasks[0];
    const size_t stack_rows = a.stack().add_tasks(table + n, capacity - 2);
    if (stack_rows == 0) return 0;
    n += stack_rows;
    table[n++] = tasks[1];
    return n;
}

}  // namespace app
