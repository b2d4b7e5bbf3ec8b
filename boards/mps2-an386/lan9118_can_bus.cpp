#include "boards/mps2-an386/lan9118_can_bus.hpp"

#include <cstring>

#include "boards/common/cortex_m.hpp"

namespace mps2 {

namespace {
// Register offsets and bits (SMSC LAN9118 data sheet, 5.3; QEMU's hw/net/lan9118.c).
constexpr uint32_t kRxData = 0x00;
constexpr uint32_t kTxData = 0x20;
constexpr uint32_t kRxStatus = 0x40;
constexpr uint32_t kTxStatus = 0x48;
constexpr uint32_t kIrqCfg = 0x54;
constexpr uint32_t kIntSts = 0x58;
constexpr uint32_t kIntEn = 0x5C;
constexpr uint32_t kByteTest = 0x64;
constexpr uint32_t kFifoInt = 0x68;
constexpr uint32_t kRxCfg = 0x6C;
constexpr uint32_t kTxCfg = 0x70;
constexpr uint32_t kHwCfg = 0x74;
constexpr uint32_t kRxFifoInf = 0x7C;
constexpr uint32_t kTxFifoInf = 0x80;
constexpr uint32_t kMacCsrCmd = 0xA4;
constexpr uint32_t kMacCsrData = 0xA8;

constexpr uint32_t kByteTestValue = 0x87654321;
constexpr uint32_t kHwCfgSoftReset = 1u << 0;
// Active-high push-pull, enabled: the line QEMU's NVIC input expects.
constexpr uint32_t kIrqCfgEnable = (1u << 8) | (1u << 4) | (1u << 0);
constexpr uint32_t kIntRxStatusLevel = 1u << 3;   // RSFL: more receive statuses than FIFO_INT's level
constexpr uint32_t kFifoIntDefault = 0x48000000;  // transmit levels as at reset; receive level 0
constexpr uint32_t kRxCfgOffset2 = 2u << 8;       // RXDOFF: 2 bytes before each packet
constexpr uint32_t kTxCfgOn = 1u << 1;
constexpr uint32_t kTxCfgStatusOverrun = 1u << 2;  // TXSAO: unread transmit statuses never stop it
constexpr uint32_t kMacCsrBusy = 1u << 31;
constexpr uint32_t kMacCr = 1;
constexpr uint32_t kMacCrEnable = (1u << 3) | (1u << 2) | (1u << 18) | (1u << 20);  // TXEN RXEN PRMS FDPX
constexpr uint32_t kStatusError = 1u << 15;                                         // ES, in both receive and transmit statuses
constexpr uint32_t kTxCmdFirst = 1u << 13;
constexpr uint32_t kTxCmdLast = 1u << 12;

constexpr uint8_t kBoardMac[6] = {0x02, 0, 0, 0, 0, 0x01};
constexpr uint8_t kHostMac[6] = {0x02, 0, 0, 0, 0, 0x02};
constexpr uint32_t kBusyPolls = 1000;
}  // namespace

bool Lan9118CanBus::mac_write(uint32_t index, uint32_t value) {
    for (uint32_t i = 0; i < kBusyPolls && (reg(kMacCsrCmd) & kMacCsrBusy) != 0; ++i) {
    }
    reg(kMacCsrData) = value;
    reg(kMacCsrCmd) = kMacCsrBusy | index;
    for (uint32_t i = 0; i < kBusyPolls; ++i) {
        if ((reg(kMacCsrCmd) & kMacCsrBusy) == 0) return true;
    }
    return false;
}

bool Lan9118CanBus::start() {
    if (reg(kByteTest) != kByteTestValue) return false;
    reg(kHwCfg) = kHwCfgSoftReset;
    for (uint32_t i = 0; i < kBusyPolls && (reg(kHwCfg) & kHwCfgSoftReset) != 0; ++i) {
    }
    reg(kIrqCfg) = kIrqCfgEnable;
    reg(kIntSts) = 0xFFFFFFFFu;
    reg(kFifoInt) = kFifoIntDefault;
    reg(kRxCfg) = kRxCfgOffset2;
    reg(kTxCfg) = kTxCfgOn | kTxCfgStatusOverrun;
    if (!mac_write(kMacCr, kMacCrEnable)) return false;
    reg(kIntEn) = kIntRxStatusLevel;
    cortex_m::nvic_set_priority(irq_, 2);
    cortex_m::nvic_enable(irq_);
    return true;
}

void Lan9118CanBus::on_interrupt() { reg(kIntSts) = kIntRxStatusLevel; }

bool Lan9118CanBus::rx_pending() const { return rx_records_left_ > 0 || ((reg(kRxFifoInf) >> 16) & 0xFFu) != 0; }

void Lan9118CanBus::discard_rest() {
    for (; rx_words_left_ > 0; --rx_words_left_) {
        const uint32_t discarded = reg(kRxData);  // a read pops the FIFO
        static_cast<void>(discarded);
    }
    rx_records_left_ = 0;
}

bool Lan9118CanBus::start_packet() {
    if (((reg(kRxFifoInf) >> 16) & 0xFFu) == 0) return false;
    const uint32_t status = reg(kRxStatus);
    const uint32_t length = (status >> 16) & 0x3FFFu;  // the frame's bytes and its 4 CRC bytes
    rx_words_left_ = (kPad + length + 3) / 4;
    ++packets_rx_;
    uint32_t words[(kPad + ethcan::kHeaderBytes) / 4];
    if ((status & kStatusError) != 0 || length < ethcan::kHeaderBytes + 4) {
        ++bad_packets_;
        discard_rest();
        return true;
    }
    for (uint32_t& w : words) w = reg(kRxData);
    rx_words_left_ -= sizeof words / 4;
    uint8_t bytes[sizeof words];
    std::memcpy(bytes, words, sizeof bytes);
    ethcan::Header header;
    const ethcan::HeaderResult r = ethcan::parse_header(bytes + kPad, length - 4, header);
    if (r != ethcan::HeaderResult::Ok) {
        ++(r == ethcan::HeaderResult::NotOurs ? other_packets_ : bad_packets_);
        discard_rest();
        return true;
    }
    if (rx_any_ && header.sequence != rx_next_sequence_) {
        sequence_gaps_ += static_cast<uint16_t>(header.sequence - rx_next_sequence_);
    }
    rx_any_ = true;
    rx_next_sequence_ = static_cast<uint16_t>(header.sequence + 1);
    rx_records_left_ = header.count;
    if (rx_records_left_ == 0) discard_rest();
    return true;
}

bool Lan9118CanBus::receive(hal::CanFrame& frame) {
    for (;;) {
        if (rx_records_left_ == 0 && !start_packet()) return false;
        if (rx_records_left_ == 0) continue;
        uint32_t words[ethcan::kRecordBytes / 4];
        for (uint32_t& w : words) w = reg(kRxData);
        rx_words_left_ -= sizeof words / 4;
        --rx_records_left_;
        if (rx_records_left_ == 0) discard_rest();  // the CRC and any padding
        uint8_t record[ethcan::kRecordBytes];
        std::memcpy(record, words, sizeof record);
        hal::CanFrame f;
        if (!ethcan::decode_record(record, f)) {
            ++bad_records_;
            continue;
        }
        f.timestamp_us = clock_ != nullptr ? clock_->now_us() : 0;
        frame = f;
        ++counters_.rx_frames;
        return true;
    }
}

bool Lan9118CanBus::send(const hal::CanFrame& frame) {
    if (tx_count_ == kTxRecords) flush();
    uint8_t* bytes = reinterpret_cast<uint8_t*>(tx_);
    if (!ethcan::encode_record(frame, bytes + kPad + ethcan::kHeaderBytes + tx_count_ * ethcan::kRecordBytes)) {
        ++counters_.tx_dropped;
        return false;
    }
    ++tx_count_;
    ++counters_.tx_frames;
    return true;
}

void Lan9118CanBus::flush() {
    if (tx_count_ == 0) return;
    uint8_t* bytes = reinterpret_cast<uint8_t*>(tx_);
    ethcan::Header header;
    header.count = static_cast<uint8_t>(tx_count_);
    header.sequence = tx_sequence_;
    ethcan::write_header(bytes + kPad, kHostMac, kBoardMac, header);
    const uint32_t size = static_cast<uint32_t>(ethcan::kHeaderBytes + tx_count_ * ethcan::kRecordBytes);
    const uint32_t words = (kPad + size + 3) / 4;
    if (tx_count_ > tx_high_water_) tx_high_water_ = static_cast<uint32_t>(tx_count_);
    // Room for the packet and its two command words (TDFREE, in bytes); else it is lost, counted.
    if ((reg(kTxFifoInf) & 0xFFFFu) < 4 * (words + 2)) {
        counters_.tx_dropped += static_cast<uint32_t>(tx_count_);
        counters_.tx_frames -= static_cast<uint32_t>(tx_count_);
    } else {
        reg(kTxData) = kTxCmdFirst | kTxCmdLast | (kPad << 16) | size;      // command A
        reg(kTxData) = (static_cast<uint32_t>(tx_sequence_) << 16) | size;  // command B: tag, length
        for (uint32_t i = 0; i < words; ++i) reg(kTxData) = tx_[i];
        ++packets_tx_;
    }
    ++tx_sequence_;  // a lost packet leaves a gap the host counts
    tx_count_ = 0;
    // Statuses of sent packets: an error is counted as a bad packet.
    while (((reg(kTxFifoInf) >> 16) & 0xFFu) != 0) {
        if ((reg(kTxStatus) & kStatusError) != 0) ++bad_packets_;
    }
}

}  // namespace mps2
