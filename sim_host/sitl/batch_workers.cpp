#include "sim_host/sitl/batch_workers.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace sitl {

namespace {

// The row's text: fields separated by spaces; a string is its length, ':' and its bytes.
void put_string(std::string& out, const std::string& s) {
    out += std::to_string(s.size()) + ':' + s + ' ';
}
void put_double(std::string& out, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%a ", v);  // exact; NaN prints as nan and reads back as NaN
    out += buf;
}
void put_int(std::string& out, long long v) { out += std::to_string(v) + ' '; }

class RowReader {
public:
    explicit RowReader(const std::string& text) : text_(text) {}
    bool string(std::string& s) {
        char* end = nullptr;
        const unsigned long long n = std::strtoull(text_.c_str() + at_, &end, 10);
        const size_t colon = static_cast<size_t>(end - text_.c_str());
        if (end == text_.c_str() + at_ || colon >= text_.size() || text_[colon] != ':' || n > text_.size() - colon - 1)
            return false;
        s = text_.substr(colon + 1, n);
        at_ = colon + 1 + n;
        return space();
    }
    bool real(double& v) {
        char* end = nullptr;
        v = std::strtod(text_.c_str() + at_, &end);
        return advance(end);
    }
    bool integer(long long& v) {
        char* end = nullptr;
        errno = 0;
        v = std::strtoll(text_.c_str() + at_, &end, 10);
        return errno == 0 && advance(end);
    }
    bool at_end() const { return at_ == text_.size(); }

private:
    bool advance(const char* end) {
        if (end == text_.c_str() + at_) return false;
        at_ = static_cast<size_t>(end - text_.c_str());
        return space();
    }
    bool space() {
        if (at_ >= text_.size() || text_[at_] != ' ') return false;
        ++at_;
        return true;
    }
    const std::string& text_;
    size_t at_ = 0;
};

// A worker's message: a line "R <printed bytes> <row bytes>" and those bytes, or "E <bytes>" and
// the error's text.
bool write_all(int fd, const std::string& data) {
    size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<size_t>(n);
    }
    return true;
}

bool read_exact(std::FILE* in, std::string& out, size_t n) {
    out.assign(n, '\0');
    return n == 0 || std::fread(&out[0], 1, n, in) == n;
}

[[noreturn]] void worker(uint32_t index, uint32_t count, uint32_t workers, int fd, const FlyOne& fly_one) {
    for (uint32_t run = index; run < count; run += workers) {
        BatchReport report;
        std::string error;
        std::string message;
        if (fly_one(run, report, error)) {
            const std::string row = encode_table_row(report.row);
            message = "R " + std::to_string(report.printed.size()) + ' ' + std::to_string(row.size()) + '\n' +
                      report.printed + row;
        } else {
            message = "E " + std::to_string(error.size()) + '\n' + error;
        }
        if (!write_all(fd, message) || !error.empty()) std::_Exit(error.empty() ? 3 : 2);
    }
    std::_Exit(0);
}

}  // namespace

std::string encode_table_row(const RunResult& r) {
    std::string out;
    put_int(out, static_cast<long long>(r.seed));
    put_int(out, r.success ? 1 : 0);
    put_string(out, r.failure_reason);
    put_string(out, r.outcome);
    put_int(out, static_cast<long long>(r.phases.size()));
    for (const PhaseResult& p : r.phases) {
        put_string(out, p.name);
        put_int(out, p.success ? 1 : 0);
    }
    for (double v : {r.platform_touchdown_error_m, r.truck_touchdown_offset_m, r.tracking_rms_m, r.tracking_rms_near_m,
                     r.first_detection_to_touchdown_s, r.final_descent_in_view_fraction, r.sim_time_s})
        put_double(out, v);
    put_int(out, r.aborted_descents);
    return out;
}

bool decode_table_row(const std::string& text, RunResult& out) {
    RowReader in(text);
    long long seed = 0, success = 0, phases = 0, aborts = 0;
    if (!in.integer(seed) || seed < 0 || !in.integer(success) || !in.string(out.failure_reason) ||
        !in.string(out.outcome) || !in.integer(phases) || phases < 0 || phases > 64)
        return false;
    out.seed = static_cast<uint64_t>(seed);
    out.success = success != 0;
    out.phases.assign(static_cast<size_t>(phases), PhaseResult{});
    for (PhaseResult& p : out.phases) {
        long long ok = 0;
        if (!in.string(p.name) || !in.integer(ok)) return false;
        p.success = ok != 0;
        p.reached = true;
    }
    for (double* v : {&out.platform_touchdown_error_m, &out.truck_touchdown_offset_m, &out.tracking_rms_m,
                      &out.tracking_rms_near_m, &out.first_detection_to_touchdown_s,
                      &out.final_descent_in_view_fraction, &out.sim_time_s})
        if (!in.real(*v)) return false;
    if (!in.integer(aborts)) return false;
    out.aborted_descents = aborts;
    return in.at_end();
}

uint32_t online_cores() {
    const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
    return n > 0 ? static_cast<uint32_t>(n) : 1u;
}

BatchError run_batch_workers(uint32_t count, uint32_t workers, const FlyOne& fly_one, const OnReport& on_report) {
    if (workers > count) workers = count;
    if (workers == 0) return {};
    // What this process has buffered would be written again by each child at its exit.
    std::fflush(stdout);
    std::fflush(stderr);
    std::vector<pid_t> pids;
    std::vector<std::FILE*> pipes;
    auto stop = [&](const std::string& why, bool setup = false) {
        for (pid_t pid : pids) ::kill(pid, SIGTERM);
        for (std::FILE* f : pipes) std::fclose(f);
        for (pid_t pid : pids) ::waitpid(pid, nullptr, 0);
        return BatchError{why, setup};
    };
    for (uint32_t w = 0; w < workers; ++w) {
        int fds[2];
        if (::pipe(fds) != 0) return stop(std::string("--jobs: no pipe for a worker: ") + std::strerror(errno));
        const pid_t pid = ::fork();
        if (pid < 0) {
            ::close(fds[0]);
            ::close(fds[1]);
            return stop(std::string("--jobs: no worker process: ") + std::strerror(errno));
        }
        if (pid == 0) {
            ::close(fds[0]);
            for (std::FILE* f : pipes) ::close(fileno(f));  // the earlier workers' pipes
            worker(w, count, workers, fds[1], fly_one);
        }
        ::close(fds[1]);
        pids.push_back(pid);
        pipes.push_back(::fdopen(fds[0], "r"));
    }
    for (uint32_t run = 0; run < count; ++run) {
        std::FILE* in = pipes[run % workers];
        char kind = 0;
        unsigned long long a = 0, b = 0;
        std::string first, second;
        const int fields = std::fscanf(in, "%c %llu", &kind, &a);
        bool ok = fields == 2 && (kind == 'R' || kind == 'E');
        if (ok && kind == 'R') ok = std::fscanf(in, " %llu", &b) == 1;
        ok = ok && std::fgetc(in) == '\n' && read_exact(in, first, a) && (kind == 'E' || read_exact(in, second, b));
        if (!ok) return stop("worker " + std::to_string(run % workers + 1) + " of " + std::to_string(workers) +
                             " ended before reporting run " + std::to_string(run + 1) + " of the batch");
        if (kind == 'E') return stop(first, true);
        BatchReport report;
        report.printed = first;
        if (!decode_table_row(second, report.row))
            return stop("worker " + std::to_string(run % workers + 1) + " sent an unreadable report for run " +
                        std::to_string(run + 1));
        on_report(run, report);
    }
    for (std::FILE* f : pipes) std::fclose(f);
    pipes.clear();
    BatchError trouble;
    for (pid_t pid : pids) {
        int status = 0;
        if (::waitpid(pid, &status, 0) == pid && !(WIFEXITED(status) && WEXITSTATUS(status) == 0) &&
            trouble.error.empty())
            trouble.error = "a worker ended abnormally after its runs";
    }
    return trouble;
}

}  // namespace sitl
