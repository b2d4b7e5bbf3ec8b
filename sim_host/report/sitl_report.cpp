#include "sim_host/report/sitl_report.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

#include "sim_host/report/flight_page.hpp"
#include "sim_host/report/page_template.hpp"

namespace report {

SitlReport::~SitlReport() {
    if (temporary_log_) std::remove(log_path_.c_str());
}

bool SitlReport::start(const std::string& html_path, const std::string& log_path, std::string& error) {
    html_path_ = html_path;
    log_path_ = log_path;
    if (html_path_.empty()) return true;
    if (!page_template_available()) {
        error =
            "--report: this build has no report page (node_modules missing at configure time: run "
            "scripts/install-deps.sh and configure again)";
        return false;
    }
    // A page that cannot be written is found out now, not after the flight.
    if (!write_text_file(html_path_, "", error)) {
        error = "--report: " + error;
        return false;
    }
    if (!log_path_.empty()) return true;
    const char* dir = std::getenv("TMPDIR");
    std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/dronecourse-report-XXXXXX";
    const int fd = mkstemp(pattern.data());
    if (fd < 0) {
        error = "--report: cannot make a temporary log '" + pattern + "': " + std::strerror(errno);
        return false;
    }
    close(fd);
    log_path_ = pattern;
    temporary_log_ = true;
    return true;
}

bool SitlReport::finish(const std::string& summary_json, std::string& error) {
    if (html_path_.empty()) return true;
    if (!write_flight_page(log_path_, summary_json, html_path_, error)) {
        error = "--report: " + error;
        return false;
    }
    return true;
}

}  // namespace report
