#include "sim_host/hil/eth_can_link.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace simhil {
namespace {
constexpr uint8_t kBoardMac[6] = {0x02, 0, 0, 0, 0, 0x01};
constexpr uint8_t kHostMac[6] = {0x02, 0, 0, 0, 0, 0x02};

sockaddr_in loopback(int port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<uint16_t>(port));
    return a;
}
}  // namespace

EthCanLink::~EthCanLink() {
    if (fd_ >= 0) close(fd_);
}

bool EthCanLink::open(std::string& error) {
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_in a = loopback(0);
    socklen_t len = sizeof a;
    if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
        error = std::string("the Ethernet link's UDP socket: ") + std::strerror(errno);
        return false;
    }
    port_ = ntohs(a.sin_port);
    return true;
}

bool EthCanLink::connect_to(int qemu_port, std::string& error) {
    // Connected: datagrams go to QEMU's port, and only QEMU's (sent from that port) are received,
    // so a stray sender on the loopback cannot slip frames into the lockstep.
    const sockaddr_in to = loopback(qemu_port);
    if (connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
        error = std::string("the Ethernet link's UDP socket: ") + std::strerror(errno);
        return false;
    }
    connected_ = true;
    return true;
}

bool EthCanLink::send(const hal::CanFrame& frame) {
    if (tx_count_ == ethcan::kMaxRecords) flush();
    if (!ethcan::encode_record(frame, tx_ + ethcan::kHeaderBytes + tx_count_ * ethcan::kRecordBytes)) {
        ++counters_.tx_dropped;
        return false;
    }
    ++tx_count_;
    ++counters_.tx_frames;
    return true;
}

void EthCanLink::flush() {
    if (tx_count_ == 0) return;
    ethcan::Header header;
    header.count = static_cast<uint8_t>(tx_count_);
    header.sequence = tx_sequence_++;
    ethcan::write_header(tx_, kBoardMac, kHostMac, header);
    const size_t size = ethcan::kHeaderBytes + tx_count_ * ethcan::kRecordBytes;
    // Loopback UDP does not drop for lack of room while the receiver reads; a refusal is counted.
    const ssize_t n = connected_ ? ::send(fd_, tx_, size, 0) : -1;
    if (n == static_cast<ssize_t>(size)) {
        ++link_.packets_sent;
        link_.bytes_sent += size;
    } else {
        counters_.tx_dropped += static_cast<uint32_t>(tx_count_);
    }
    tx_count_ = 0;
}

bool EthCanLink::next_packet() {
    for (;;) {
        const ssize_t n = recv(fd_, rx_, sizeof rx_, 0);
        if (n < 0) return false;
        ++link_.packets_received;
        link_.bytes_received += static_cast<uint64_t>(n);
        ethcan::Header header;
        const ethcan::HeaderResult r = ethcan::parse_header(rx_, static_cast<size_t>(n), header);
        if (r == ethcan::HeaderResult::NotOurs) {
            ++link_.other_packets;
            continue;
        }
        if (r != ethcan::HeaderResult::Ok) {
            ++link_.bad_packets;
            continue;
        }
        if (rx_any_ && header.sequence != rx_next_sequence_) {
            link_.sequence_gaps += static_cast<uint16_t>(header.sequence - rx_next_sequence_);
        }
        rx_any_ = true;
        rx_next_sequence_ = static_cast<uint16_t>(header.sequence + 1);
        rx_records_ = header.count;
        rx_next_ = 0;
        if (rx_records_ > 0) return true;
    }
}

bool EthCanLink::receive(hal::CanFrame& frame) {
    for (;;) {
        if (rx_next_ == rx_records_ && !next_packet()) return false;
        const uint8_t* record = rx_ + ethcan::kHeaderBytes + rx_next_ * ethcan::kRecordBytes;
        ++rx_next_;
        hal::CanFrame f;
        if (ethcan::decode_record(record, f)) {
            frame = f;
            ++counters_.rx_frames;
            return true;
        }
        ++link_.bad_records;
    }
}

bool EthCanLink::wait_readable(int timeout_ms) const {
    if (rx_next_ < rx_records_) return true;
    pollfd p{fd_, POLLIN, 0};
    return poll(&p, 1, timeout_ms) > 0;
}

size_t EthCanLink::drain() {
    size_t dropped = 0;
    while (recv(fd_, rx_, sizeof rx_, 0) >= 0) ++dropped;
    rx_records_ = rx_next_ = 0;
    rx_any_ = false;
    return dropped;
}

}  // namespace simhil
