#include "sim_host/hil/qemu_board.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

namespace simhil {
namespace {

int free_port(int type) {
    int s = socket(AF_INET, type, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    // 0 when the kernel gave none: QEMU then refuses the port, and start() says so.
    const bool ok = bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0;
    close(s);
    return ok ? ntohs(a.sin_port) : 0;
}

std::string tcp_serial(int port, bool nodelay) {
    return "tcp:127.0.0.1:" + std::to_string(port) + ",server=on,wait=off" + (nodelay ? ",nodelay=on" : "");
}

// Connects to QEMU's server socket on port, retrying while QEMU starts; -1 when it never opened.
int connect_when_open(int port, const QemuBoard& board) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        if (!board.running()) break;
        int s = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = htons(static_cast<uint16_t>(port));
        if (connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
            int one = 1;
            setsockopt(s, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
            fcntl(s, F_SETFL, fcntl(s, F_GETFL) | O_NONBLOCK);
            return s;
        }
        close(s);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
}

}  // namespace

QemuBoard::~QemuBoard() { stop(); }

bool QemuBoard::start(const std::string& qemu, const std::string& elf_path, bool with_mavlink, std::string& error,
                      const std::string& semihosting_dir, int ethernet_port) {
    if (access(elf_path.c_str(), R_OK) != 0) {
        error = "cannot read firmware '" + elf_path + "': " + std::strerror(errno);
        return false;
    }
    // Absolute, since QEMU may run in another directory.
    char* resolved = realpath(elf_path.c_str(), nullptr);
    const std::string elf = resolved != nullptr ? resolved : elf_path;
    std::free(resolved);
    int to_board[2], from_board[2];
    if (pipe(to_board) != 0 || pipe(from_board) != 0) {
        error = std::string("pipe: ") + std::strerror(errno);
        return false;
    }
    const int can_port = free_port(SOCK_STREAM);
    int mavlink_port = -1;
    for (int attempt = 0; with_mavlink && attempt < 10 && (mavlink_port <= 0 || mavlink_port == can_port); ++attempt) {
        mavlink_port = free_port(SOCK_STREAM);
    }
    ethernet_qemu_port_ = 0;
    for (int attempt = 0; ethernet_port > 0 && attempt < 10 && (ethernet_qemu_port_ <= 0 || ethernet_qemu_port_ == ethernet_port);
         ++attempt) {
        ethernet_qemu_port_ = free_port(SOCK_DGRAM);
    }
    // The LAN9118 is mps2's first NIC; the socket backend sends each frame to udp= and receives
    // on localaddr=.
    const std::string nic = "socket,model=lan9118,udp=127.0.0.1:" + std::to_string(ethernet_port) +
                            ",localaddr=127.0.0.1:" + std::to_string(ethernet_qemu_port_);
    const std::string serial1 = tcp_serial(can_port, true);
    const std::string serial2 = with_mavlink ? tcp_serial(mavlink_port, true) : std::string();
    pid_ = fork();
    if (pid_ == 0) {
        // QEMU goes with this process, however it ends (a test killing it, a crash).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        dup2(to_board[0], STDIN_FILENO);
        dup2(from_board[1], STDOUT_FILENO);
        dup2(from_board[1], STDERR_FILENO);
        close(to_board[1]);
        close(from_board[0]);
        // -serial in UART order: UART0, UART1, UART2.
        std::vector<const char*> argv = {qemu.c_str(), "-M", "mps2-an386", "-display", "none", "-monitor", "none",
                                         "-serial", "stdio", "-serial", serial1.c_str()};
        if (with_mavlink) {
            argv.push_back("-serial");
            argv.push_back(serial2.c_str());
        }
        if (ethernet_port > 0) {
            argv.push_back("-nic");
            argv.push_back(nic.c_str());
        }
        for (const char* a : {"-kernel", elf.c_str()}) argv.push_back(a);
        if (!semihosting_dir.empty()) {
            if (chdir(semihosting_dir.c_str()) != 0) {
                std::fprintf(stderr, "chdir %s: %s\n", semihosting_dir.c_str(), std::strerror(errno));
                _exit(127);
            }
            argv.push_back("-semihosting-config");
            argv.push_back("enable=on,target=native");
        }
        argv.push_back(nullptr);
        execvp(argv[0], const_cast<char* const*>(argv.data()));
        std::fprintf(stderr, "exec %s: %s\n", qemu.c_str(), std::strerror(errno));
        _exit(127);
    }
    close(to_board[0]);
    close(from_board[1]);
    console_in_ = to_board[1];
    console_out_ = from_board[0];
    fcntl(console_out_, F_SETFL, fcntl(console_out_, F_GETFL) | O_NONBLOCK);

    // QEMU opens its server sockets at start; the connections are retried for a few seconds.
    can_fd_ = connect_when_open(can_port, *this);
    if (can_fd_ >= 0 && !with_mavlink) return true;
    if (can_fd_ >= 0) {
        mavlink_fd_ = connect_when_open(mavlink_port, *this);
        if (mavlink_fd_ >= 0) return true;
    }
    read_console(0.2);
    error = std::string("QEMU did not open its ") + (can_fd_ < 0 ? "CAN" : "MAVLink") + " port (" + qemu +
            " -M mps2-an386): " + console_;
    stop();
    return false;
}

void QemuBoard::stop() {
    if (can_fd_ >= 0) close(can_fd_);
    if (mavlink_fd_ >= 0) close(mavlink_fd_);
    if (console_in_ >= 0) close(console_in_);
    if (console_out_ >= 0) close(console_out_);
    can_fd_ = mavlink_fd_ = console_in_ = console_out_ = -1;
    if (pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }
}

bool QemuBoard::running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

void QemuBoard::read_console(double timeout_s) {
    pollfd p{console_out_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return;
    char buf[4096];
    for (;;) {
        ssize_t n = read(console_out_, buf, sizeof buf);
        if (n <= 0) break;
        for (ssize_t k = 0; k < n; ++k) {
            if (buf[k] != '\r') console_ += buf[k];
        }
    }
}

bool QemuBoard::expect(const std::string& text, double timeout_s, size_t from) {
    if (from > expect_from_) expect_from_ = from;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
        size_t at = console_.find(text, expect_from_);
        if (at != std::string::npos) {
            expect_from_ = at + text.size();
            return true;
        }
        if (std::chrono::steady_clock::now() >= deadline || !running()) return false;
        read_console(0.05);
    }
}

void QemuBoard::type(const std::string& line) {
    std::string l = line + "\r";
    // Typed as a terminal would, so the board's receive ring never overflows.
    for (char c : l) {
        if (write(console_in_, &c, 1) != 1) return;
    }
    read_console(0.0);
}

}  // namespace simhil
