#pragma once
#include <cstddef>
#include <cstdint>

#include "drivers/ethcan/ethcan_codec.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace mps2 {

// hal::CanBus over the board's SMSC LAN9118 Ethernet controller (QEMU models it at 0x40200000,
// IRQ 13 on the AN386), the frames batched as drivers/ethcan says: the HIL's fast CAN link. The
// UART link costs QEMU ~45 us a byte; a packet costs about one system call a side whatever it
// holds, so a lockstep tick's frames cross in one packet each way.
//
// Received packets stay in the controller's receive FIFO (10 KiB) and are read a record (four
// FIFO words) per receive(); sent frames are gathered here and go out as one packet at flush()
// (the main loop's, after each tick), or earlier when kTxRecords are waiting. Packets of
// another protocol, malformed ones and bad records are counted and dropped.
class Lan9118CanBus : public hal::CanBus {
public:
    // Records a packet carries from the board (276 bytes of RAM): a tick's outputs took at most
    // 9 frames in the full HIL mission (`board` shows the most); more go out in a second packet.
    static constexpr size_t kTxRecords = 16;

    Lan9118CanBus(uint32_t base, uint32_t irq, const hal::Clock* clock) : base_(base), irq_(irq), clock_(clock) {}

    // Finds and configures the controller and enables its receive interrupt; false when no
    // LAN9118 answers at base (its byte-order test register).
    bool start();

    bool send(const hal::CanFrame& frame) override;
    bool receive(hal::CanFrame& frame) override;
    hal::CanBusCounters counters() const override { return counters_; }
    // Sends the gathered frames as one packet (nothing when none wait).
    void flush();
    // A received packet is waiting (the main loop sleeps only when none is, interrupts off).
    bool rx_pending() const;
    // The receive interrupt: acknowledges it; the packet itself is read by receive(). Its only
    // job is to end the main loop's wait-for-interrupt.
    void on_interrupt();

    uint32_t packets_received() const { return packets_rx_; }
    uint32_t packets_sent() const { return packets_tx_; }
    uint32_t bad_packets() const { return bad_packets_; }      // malformed, or the controller's errors
    uint32_t other_packets() const { return other_packets_; }  // another EtherType
    uint32_t bad_records() const { return bad_records_; }
    uint32_t sequence_gaps() const { return sequence_gaps_; }  // packets lost between two received
    uint32_t tx_high_water() const { return tx_high_water_; }  // most records in one sent packet

private:
    volatile uint32_t& reg(uint32_t offset) const { return *reinterpret_cast<volatile uint32_t*>(base_ + offset); }
    bool mac_write(uint32_t index, uint32_t value);
    bool start_packet();
    void discard_rest();

    uint32_t base_;
    uint32_t irq_;
    const hal::Clock* clock_;
    // Two bytes of padding, then the Ethernet frame: the header ends on a word boundary, as
    // each record then does (the controller skips the padding by its data start offset).
    static constexpr size_t kPad = 2;
    static constexpr size_t kTxWords = (kPad + ethcan::kHeaderBytes + kTxRecords * ethcan::kRecordBytes + 3) / 4;
    uint32_t tx_[kTxWords] = {};
    size_t tx_count_ = 0;
    uint16_t tx_sequence_ = 0;
    uint32_t rx_words_left_ = 0;  // of the packet being read, CRC included
    uint32_t rx_records_left_ = 0;
    uint16_t rx_next_sequence_ = 0;
    bool rx_any_ = false;
    hal::CanBusCounters counters_;
    uint32_t packets_rx_ = 0;
    uint32_t packets_tx_ = 0;
    uint32_t bad_packets_ = 0;
    uint32_t other_packets_ = 0;
    uint32_t bad_records_ = 0;
    uint32_t sequence_gaps_ = 0;
    uint32_t tx_high_water_ = 0;
};

}  // namespace mps2
