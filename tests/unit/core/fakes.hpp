#pragma once
#include <cstring>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hal/param_store.hpp"
#include "hal/serial.hpp"

// Test doubles for the core's HAL dependencies.
struct FakeClock : hal::Clock {
    uint64_t now = 0;
    uint64_t profile = 0;
    uint64_t now_us() const override { return now; }
    uint64_t profile_ns() const override { return profile; }
};

struct FakeSerial : hal::Serial {
    std::string input;
    size_t read_pos = 0;
    std::string output;
    size_t read(uint8_t* dst, size_t max_len) override {
        size_t n = std::min(max_len, input.size() - read_pos);
        if (n > 0) std::memcpy(dst, input.data() + read_pos, n);
        read_pos += n;
        return n;
    }
    size_t write(const uint8_t* src, size_t len) override {
        output.append(reinterpret_cast<const char*>(src), len);
        return len;
    }
};

struct RamParamStore : hal::ParamStore {
    std::vector<uint8_t> bytes;
    size_t cap = 8192;
    bool fail_writes = false;
    size_t capacity() const override { return cap; }
    size_t read(uint8_t* dst, size_t max_len) override {
        size_t n = std::min(max_len, bytes.size());
        if (n > 0) std::memcpy(dst, bytes.data(), n);
        return n;
    }
    bool write(const uint8_t* src, size_t len) override {
        if (fail_writes || len > cap) return false;
        bytes.assign(src, src + len);
        return true;
    }
};
