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
    size_t n = sizeof(tasks) / sizeof(tasks[0]);
    if (n > capacity) return 0;
    for (size_t k = 0; k < n; ++k) table[k] = tasks[k];
    return n;
}

}  // namespace app
