#pragma once
#include <cstdint>

#include "boards/common/spsc_ring.hpp"
#include "boards/fmuv3/bxcan_images.hpp"
#include "boards/fmuv3/bxcan_timing.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace fmuv3 {

// CAN1 of the STM32F427 (bxCAN, RM0090 chapter 32) as a hal::CanBus, classic CAN 2.0B.
//  - Bit timing from the APB1 clock (compute_bxcan_timing), automatic retransmission, and
//    automatic bus-off recovery (ABOM: the controller rejoins after 128 x 11 recessive bits).
//  - Transmit: a software queue in front of the three mailboxes; the mailbox-empty interrupt
//    refills them. The controller sends the pending mailbox with the lowest identifier first,
//    as arbitration would.
//  - Receive: filter bank 0 -> FIFO 0; the FIFO interrupt moves each frame, time-stamped with
//    the mission clock, into a lock-free ring that receive() drains in the main loop.
//  - Errors: the status-change interrupt counts error frames (last error code), bus-off entries,
//    and keeps the transmit/receive error counters.
class Bxcan : public hal::CanBus {
public:
    static constexpr uint32_t kRxRingFrames = 64;
    static constexpr uint32_t kTxQueueFrames = 32;

    explicit Bxcan(const hal::Clock& clock) : clock_(clock) {}

    // Clocks, pins (PD0 RX, PD1 TX, alternate function 9), timing, filter, interrupts. False
    // (and the bus stays down, refusing every send) when the timing is impossible or the
    // controller does not acknowledge a mode change, e.g. with no transceiver on the pins.
    bool start(uint32_t apb1_hz, uint32_t bitrate, const bxcan::FilterBank& filter);

    bool send(const hal::CanFrame& frame) override;
    bool receive(hal::CanFrame& frame) override;
    hal::CanBusCounters counters() const override;

    bool running() const { return running_; }
    const BxcanTiming& timing() const { return timing_; }
    uint8_t transmit_error_count() const;
    uint8_t receive_error_count() const;

    // From the CAN1 interrupt handlers.
    void on_tx_interrupt();
    void on_rx0_interrupt();
    void on_status_interrupt();

private:
    void fill_mailboxes();  // with interrupts off

    const hal::Clock& clock_;
    BxcanTiming timing_;
    bool running_ = false;
    boards::SpscRing<hal::CanFrame, kRxRingFrames> rx_ring_;
    boards::SpscRing<hal::CanFrame, kTxQueueFrames> tx_queue_;
    volatile uint32_t tx_frames_ = 0;
    volatile uint32_t tx_dropped_ = 0;
    volatile uint32_t rx_frames_ = 0;
    volatile uint32_t hw_rx_overruns_ = 0;
    volatile uint32_t error_frames_ = 0;
    volatile uint32_t bus_off_events_ = 0;
    volatile bool was_bus_off_ = false;
};

}  // namespace fmuv3
