#include "sim_host/hal/udp_links.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace simhal {

UdpLinks::~UdpLinks() {
    for (Link& l : links_) {
        if (l.fd >= 0) ::close(l.fd);
    }
}

bool UdpLinks::add(const std::string& spec, std::string& error) {
    const std::string prefix = "udp:";
    const size_t colon = spec.rfind(':');
    if (spec.compare(0, prefix.size(), prefix) != 0 || colon == std::string::npos || colon < prefix.size()) {
        error = "--mavlink takes udp:HOST:PORT, not '" + spec + "'";
        return false;
    }
    std::string host = spec.substr(prefix.size(), colon - prefix.size());
    if (host == "localhost") host = "127.0.0.1";
    const std::string port_text = spec.substr(colon + 1);
    char* end = nullptr;
    const long port = std::strtol(port_text.c_str(), &end, 10);
    in_addr addr{};
    if (port_text.empty() || *end != '\0' || port < 1 || port > 65535 || ::inet_pton(AF_INET, host.c_str(), &addr) != 1) {
        error = "--mavlink takes udp:HOST:PORT (IPv4 address, port 1-65535), not '" + spec + "'";
        return false;
    }
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) {
        error = std::string("--mavlink: cannot open a UDP socket: ") + std::strerror(errno);
        return false;
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    // An ephemeral local port: the ground station answers to wherever the datagrams come from.
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_ANY);
    local.sin_port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof(local)) != 0) {
        error = std::string("--mavlink: cannot bind a UDP socket: ") + std::strerror(errno);
        ::close(fd);
        return false;
    }
    links_.push_back(Link{fd, addr.s_addr, htons(static_cast<uint16_t>(port))});
    return true;
}

bool UdpLinks::receive_next() {
    for (size_t k = 0; k < links_.size(); ++k) {
        Link& l = links_[(next_link_ + k) % links_.size()];
        sockaddr_in from{};
        socklen_t from_len = sizeof(from);
        const ssize_t n = ::recvfrom(l.fd, datagram_, sizeof(datagram_), 0, reinterpret_cast<sockaddr*>(&from), &from_len);
        if (n < 0) continue;
        // Answer where the ground station is.
        l.peer_addr = from.sin_addr.s_addr;
        l.peer_port = from.sin_port;
        next_link_ = (next_link_ + k + 1) % links_.size();
        length_ = static_cast<size_t>(n);
        offset_ = 0;
        open_ = true;
        ++datagrams_in_;
        return true;
    }
    return false;
}

size_t UdpLinks::read(uint8_t* dst, size_t max_len) {
    if (!open_ && !receive_next()) return 0;
    const size_t n = std::min(max_len, length_ - offset_);
    std::memcpy(dst, datagram_ + offset_, n);
    offset_ += n;
    // A short read ends the datagram; one that ended exactly at max_len ends with the next, empty.
    if (n < max_len) open_ = false;
    return n;
}

size_t UdpLinks::write(const uint8_t* src, size_t len) {
    for (const Link& l : links_) {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_addr.s_addr = l.peer_addr;
        to.sin_port = l.peer_port;
        // A full socket buffer or a ground station not listening loses the datagram, as on a radio.
        if (::sendto(l.fd, src, len, 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)) == static_cast<ssize_t>(len)) {
            ++datagrams_out_;
        }
    }
    return len;
}

}  // namespace simhal
