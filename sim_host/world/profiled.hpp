#pragma once

// A simulator part's entry point, kept out of line even in the link-time-optimised SITL
// (DC_SITL_LTO) so that callgrind_breakdown.py (bench-sitl) can still charge its instructions to
// it; one call a physics step costs nothing measurable.
#define SIM_PROFILED [[gnu::noinline]]
