#pragma once
#include <cstring>
#include <vector>

#include "hal/param_store.hpp"

namespace simhal {

// The SITL's parameter store: RAM, so every run starts from the same defaults (plus --set) and
// two runs of one seed cannot differ through a file left behind.
class RamParamStore : public hal::ParamStore {
public:
    explicit RamParamStore(size_t capacity = 16384) : capacity_(capacity) {}
    size_t capacity() const override { return capacity_; }
    size_t read(uint8_t* dst, size_t max_len) override {
        size_t n = bytes_.size() < max_len ? bytes_.size() : max_len;
        if (n > 0) std::memcpy(dst, bytes_.data(), n);
        return n;
    }
    bool write(const uint8_t* src, size_t len) override {
        if (len > capacity_) return false;
        bytes_.assign(src, src + len);
        return true;
    }

private:
    size_t capacity_;
    std::vector<uint8_t> bytes_;
};

}  // namespace simhal
