#pragma once
#include <cstddef>

#include "hal/board.hpp"

namespace cyphal {

// Bundles several hal::IoService objects into the one hal::Devices carries. Order matters and is
// the order of add(): put the Node first so received transfers reach the drivers before they
// judge staleness, then the drivers (their publications go out at once through the node).
template <size_t N>
class IoServiceGroup : public hal::IoService {
public:
    bool add(hal::IoService& service) {
        if (count_ >= N) {
            return false;
        }
        services_[count_++] = &service;
        return true;
    }
    void service(uint64_t now_us) override {
        for (size_t i = 0; i < count_; ++i) {
            services_[i]->service(now_us);
        }
    }
    size_t size() const { return count_; }

private:
    hal::IoService* services_[N] = {};
    size_t count_ = 0;
};

}  // namespace cyphal
