#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/ethcan/ethcan_codec.hpp"
#include "hal/can_bus.hpp"

namespace simhil {

struct EthCanLinkCounters {
    uint64_t packets_sent = 0;
    uint64_t bytes_sent = 0;
    uint64_t packets_received = 0;
    uint64_t bytes_received = 0;
    uint64_t bad_packets = 0;    // malformed (header, count), dropped whole
    uint64_t other_packets = 0;  // another EtherType
    uint64_t bad_records = 0;    // one frame's record malformed, the rest of the packet kept
    uint64_t sequence_gaps = 0;  // packets the board sent that never arrived
};

// The host's end of the board's Ethernet CAN link (drivers/ethcan): a UDP socket on the loopback
// interface that QEMU's socket network backend exchanges the board's Ethernet frames with, one
// frame a datagram. send() gathers frames; flush() sends them as one packet (several when more
// than ethcan::kMaxRecords wait); receive() hands out a packet's frames one at a time, in order.
class EthCanLink : public hal::CanBus {
public:
    EthCanLink() = default;
    ~EthCanLink() override;
    EthCanLink(const EthCanLink&) = delete;
    EthCanLink& operator=(const EthCanLink&) = delete;

    // Binds a loopback port of its own (port() says which): QEMU is then told to send there.
    bool open(std::string& error);
    // Where QEMU receives (its localaddr) and sends from: datagrams go there, and only its are
    // read. False with the reason when the socket refuses.
    bool connect_to(int qemu_port, std::string& error);
    int port() const { return port_; }
    int fd() const { return fd_; }

    bool send(const hal::CanFrame& frame) override;
    bool receive(hal::CanFrame& frame) override;
    hal::CanBusCounters counters() const override { return counters_; }
    void flush();
    bool wait_readable(int timeout_ms) const;
    // Reads and drops whatever waits (what the board sent before the lockstep began).
    size_t drain();

    const EthCanLinkCounters& link_counters() const { return link_; }

private:
    bool next_packet();

    int fd_ = -1;
    int port_ = 0;
    bool connected_ = false;  // nothing is sent before connect_to()
    uint8_t tx_[ethcan::kMaxFrameBytes] = {};
    size_t tx_count_ = 0;
    uint16_t tx_sequence_ = 0;
    uint8_t rx_[2048] = {};
    size_t rx_records_ = 0;
    size_t rx_next_ = 0;
    uint16_t rx_next_sequence_ = 0;
    bool rx_any_ = false;
    hal::CanBusCounters counters_;
    EthCanLinkCounters link_;
};

}  // namespace simhil
