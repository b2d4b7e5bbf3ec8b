#include "drivers/socketcan/socketcan_bus.hpp"

#include <errno.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

namespace socketcan {

SocketCanBus::~SocketCanBus() { close(); }

void SocketCanBus::close() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
}

bool SocketCanBus::open(const char* interface_name, char* error, size_t error_capacity, const hal::Clock* clock) {
    close();
    clock_ = clock;
    const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        const int e = errno;
        if (e == EAFNOSUPPORT || e == EPROTONOSUPPORT) {
            snprintf(error, error_capacity,
                     "socketcan: this kernel has no CAN support (socket(PF_CAN): %s); load it with "
                     "'modprobe can_raw vcan' or use the virtual bus (--can virtual)",
                     strerror(e));
        } else {
            snprintf(error, error_capacity, "socketcan: cannot create a CAN socket: %s", strerror(e));
        }
        return false;
    }
    const unsigned index = if_nametoindex(interface_name);
    if (index == 0) {
        snprintf(error, error_capacity,
                 "socketcan: no CAN interface '%s'; create a virtual one with 'modprobe vcan; ip link add dev %s "
                 "type vcan; ip link set up %s'",
                 interface_name, interface_name, interface_name);
        ::close(fd);
        return false;
    }
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    strncpy(ifr.ifr_name, interface_name, IFNAMSIZ - 1);
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) == 0 && (ifr.ifr_flags & IFF_UP) == 0) {
        snprintf(error, error_capacity, "socketcan: interface '%s' is down; bring it up with 'ip link set up %s'",
                 interface_name, interface_name);
        ::close(fd);
        return false;
    }
    const can_err_mask_t err_mask = CAN_ERR_MASK;
    setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
    const int on = 1;
    setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on);
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(index);
    if (bind(fd, reinterpret_cast<struct sockaddr*>(&addr), sizeof addr) != 0) {
        snprintf(error, error_capacity, "socketcan: cannot bind to '%s': %s", interface_name, strerror(errno));
        ::close(fd);
        return false;
    }
    const int flags = fcntl(fd, F_GETFL, 0);
    fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    fd_ = fd;
    counters_ = hal::CanBusCounters{};
    return true;
}

bool SocketCanBus::send(const hal::CanFrame& frame) {
    if (fd_ < 0 || frame.len > 8 || frame.error()) {
        ++counters_.tx_dropped;
        return false;
    }
    struct can_frame f;
    memset(&f, 0, sizeof f);
    f.can_id = frame.extended() ? ((frame.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (frame.id & CAN_SFF_MASK);
    if (frame.remote()) f.can_id |= CAN_RTR_FLAG;
    f.can_dlc = frame.len;
    memcpy(f.data, frame.data, frame.len);
    const ssize_t n = ::write(fd_, &f, sizeof f);
    if (n != static_cast<ssize_t>(sizeof f)) {
        // EAGAIN / ENOBUFS: the interface queue is full; ENETDOWN: link down. Refuse, count.
        ++counters_.tx_dropped;
        return false;
    }
    ++counters_.tx_frames;
    return true;
}

bool SocketCanBus::receive(hal::CanFrame& frame) {
    if (fd_ < 0) {
        return false;
    }
    for (;;) {
        struct can_frame f;
        struct iovec iov = {&f, sizeof f};
        char control[CMSG_SPACE(sizeof(struct timeval))];
        struct msghdr msg;
        memset(&msg, 0, sizeof msg);
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = control;
        msg.msg_controllen = sizeof control;
        const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
        if (n < 0) {
            return false;  // EAGAIN: nothing pending (other errors: treated the same, retried later)
        }
        if (n != static_cast<ssize_t>(sizeof f) || f.can_dlc > 8) {
            ++counters_.rx_overruns;  // truncated (e.g. a CAN FD frame on a classic socket): lost
            continue;
        }
        if ((msg.msg_flags & MSG_TRUNC) != 0) {
            ++counters_.rx_overruns;
            continue;
        }
        if ((f.can_id & CAN_ERR_FLAG) != 0) {
            ++counters_.error_frames;
            if ((f.can_id & CAN_ERR_BUSOFF) != 0) {
                if (!counters_.bus_off) ++counters_.bus_off_events;
                counters_.bus_off = true;
            }
            if ((f.can_id & CAN_ERR_RESTARTED) != 0) {
                counters_.bus_off = false;
            }
            if ((f.can_id & CAN_ERR_CRTL) != 0) {
                ++controller_problems_;
                if ((f.data[1] & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) {
                    ++counters_.rx_overruns;
                }
            }
            continue;
        }
        uint64_t stamp_us = 0;
        for (struct cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
                struct timeval tv;
                memcpy(&tv, CMSG_DATA(c), sizeof tv);
                stamp_us = static_cast<uint64_t>(tv.tv_sec) * 1000000u + static_cast<uint64_t>(tv.tv_usec);
            }
        }
        hal::CanFrame out;
        out.timestamp_us = clock_ != nullptr ? clock_->now_us() : stamp_us;
        const bool ext = (f.can_id & CAN_EFF_FLAG) != 0;
        out.id = ext ? (f.can_id & CAN_EFF_MASK) : (f.can_id & CAN_SFF_MASK);
        out.flags = (ext ? hal::CanFrame::kExtendedFlag : 0u) |
                    ((f.can_id & CAN_RTR_FLAG) != 0 ? hal::CanFrame::kRemoteFlag : 0u);
        out.len = f.can_dlc;
        memcpy(out.data, f.data, f.can_dlc);
        frame = out;
        ++counters_.rx_frames;
        return true;
    }
}

}  // namespace socketcan
