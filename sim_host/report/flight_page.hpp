#pragma once
#include <string>

#include "sim_host/report/csv_table.hpp"

namespace report {

// At most this many samples of each column go into the page: the plots stay quick and the
// page a few megabytes; the phases are found on every row all the same.
constexpr size_t kMaxFlightSamples = 4000;

// The flight page's data: every `stride`-th row of the columns the page draws (stride chosen
// so at most kMaxFlightSamples remain), the mission phases from every row of the log, the
// waypoints and the platform (constant columns, from the first row), and the run's JSON
// summary (one SITL --json line) as a string the page parses.
std::string flight_page_data(const CsvTable& log, const std::string& summary_json, const std::string& source);

// The CSV log of a run and its JSON summary to one self-contained HTML page.
bool write_flight_page(const std::string& csv_path, const std::string& summary_json, const std::string& html_path,
                       std::string& error);

}  // namespace report
