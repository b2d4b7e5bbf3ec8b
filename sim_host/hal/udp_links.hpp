#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/serial.hpp"

namespace simhal {

// The SITL's MAVLink links: one UDP socket per `--mavlink udp:HOST:PORT`, all behind one
// hal::Serial. Each write() is one datagram to every link's peer (the address given, or the last
// one a datagram came from: the ground station's port, wherever it sends from). Received
// datagrams are handed out in pieces as hal::Devices::mavlink says: a read() short of what was
// asked ends a datagram. Never blocks.
class UdpLinks : public hal::Serial {
public:
    UdpLinks() = default;
    UdpLinks(const UdpLinks&) = delete;
    UdpLinks& operator=(const UdpLinks&) = delete;
    ~UdpLinks() override;

    // "udp:HOST:PORT" (HOST a dotted IPv4 address or localhost); false with a one-line reason.
    bool add(const std::string& spec, std::string& error);
    size_t count() const { return links_.size(); }

    size_t read(uint8_t* dst, size_t max_len) override;
    size_t write(const uint8_t* src, size_t len) override;

    uint64_t datagrams_in() const { return datagrams_in_; }
    uint64_t datagrams_out() const { return datagrams_out_; }

private:
    struct Link {
        int fd = -1;
        uint32_t peer_addr = 0;  // network order
        uint16_t peer_port = 0;  // network order
    };
    bool receive_next();

    std::vector<Link> links_;
    uint8_t datagram_[2048] = {};
    size_t length_ = 0;
    size_t offset_ = 0;
    bool open_ = false;  // a datagram is being handed out
    size_t next_link_ = 0;
    uint64_t datagrams_in_ = 0;
    uint64_t datagrams_out_ = 0;
};

}  // namespace simhal
