#pragma once
#include <string>
#include <sys/types.h>

namespace simhil {

// The flight binary on QEMU's mps2-an386: UART0 (the console) on pipes, UART1 (the SLCAN CAN
// link) and, when asked for, UART2 (the MAVLink link) on TCP ports of the loopback interface
// that QEMU listens on; with an Ethernet port, the board's LAN9118 on QEMU's UDP socket network
// backend, exchanging its Ethernet frames as datagrams with that host port. Killed on destruction. With a semihosting directory, QEMU runs there
// with semihosting on (the board's `ulog start` writes its file through it, by a name relative
// to that directory); without, semihosting is off, as on a board with no debugger.
class QemuBoard {
public:
    QemuBoard() = default;
    ~QemuBoard();
    QemuBoard(const QemuBoard&) = delete;
    QemuBoard& operator=(const QemuBoard&) = delete;

    // False with a one-line reason when QEMU cannot be started or its ports not reached.
    // with_mavlink: UART2 gets a port too (else QEMU leaves it unconnected: what the board
    // sends there is lost, as on a board without a radio).
    // ethernet_port: the host's UDP port for the LAN9118's frames (0: no network; the board's
    // Ethernet then reaches nothing).
    bool start(const std::string& qemu, const std::string& elf, bool with_mavlink, std::string& error,
               const std::string& semihosting_dir = std::string(), int ethernet_port = 0);
    void stop();

    // Console: reads what the board printed until text appears (or timeout_s of wall time);
    // true when it appeared. Everything read is kept in console_log(). The search starts past
    // the last text expected, and past `from` (a position in console_log()) when that is later.
    bool expect(const std::string& text, double timeout_s, size_t from = 0);
    void type(const std::string& line);  // CR appended
    const std::string& console_log() const { return console_; }
    bool running() const;

    int can_fd() const { return can_fd_; }
    int mavlink_fd() const { return mavlink_fd_; }             // -1 without with_mavlink
    int ethernet_port() const { return ethernet_qemu_port_; }  // QEMU's end; 0 without a network
    // Reads whatever the console printed, waiting at most timeout_s: called often, so QEMU never
    // blocks on a full pipe.
    void read_console(double timeout_s);

private:
    pid_t pid_ = -1;
    int console_in_ = -1;   // we write: the board's UART0 receive
    int console_out_ = -1;  // we read: the board's UART0 transmit
    int can_fd_ = -1;
    int mavlink_fd_ = -1;
    int ethernet_qemu_port_ = 0;
    std::string console_;
    size_t expect_from_ = 0;
};

}  // namespace simhil
