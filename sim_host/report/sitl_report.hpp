#pragma once
#include <string>

namespace report {

// dronecourse-sitl --report FILE.html: the page is made at the end of the run from the CSV log,
// the --log file when there is one, else a temporary file removed afterwards. Inactive (and
// log_path() the --log path unchanged) without --report.
class SitlReport {
public:
    ~SitlReport();
    // Checks the page can be written, before anything flies; false with the reason.
    bool start(const std::string& html_path, const std::string& log_path, std::string& error);
    // The CSV log the run must write.
    const std::string& log_path() const { return log_path_; }
    // Writes the page from the log and the run's JSON summary.
    bool finish(const std::string& summary_json, std::string& error);

private:
    std::string html_path_;
    std::string log_path_;
    bool temporary_log_ = false;
};

}  // namespace report
