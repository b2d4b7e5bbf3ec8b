#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/core/field_printer.hpp"
#include "firmware/core/printer.hpp"
#include "firmware/core/ulog_fields.hpp"

namespace core {

// Non-template part of a topic: name, counters, and the link in the list that `listener` walks.
class TopicBase {
public:
    TopicBase(const TopicBase&) = delete;
    TopicBase& operator=(const TopicBase&) = delete;

    const char* name() const { return name_; }
    uint32_t generation() const { return generation_; }  // publications so far
    uint64_t last_publish_us() const { return last_publish_us_; }
    float rate_hz() const { return rate_hz_; }  // measured over the last full second
    size_t depth() const { return depth_; }

    // Prints the newest min(count, stored) messages, oldest first, field by field.
    virtual void print_latest(Printer& out, size_t count) const = 0;

    // For the ULog logger, from the message's visit_fields (core/ulog_fields.hpp): the wire size
    // of one message (0: the type describes no fields and is not logged), its fields as format
    // text, and the bytes of the message of one generation while the topic still keeps it.
    virtual size_t log_size() const = 0;
    virtual void log_format(ulog::FormatVisitor& out) const = 0;
    virtual bool log_message(uint32_t number, ByteSink& sink) const = 0;

    TopicBase* next() const { return next_; }

protected:
    TopicBase(const char* name, size_t depth) : name_(name), depth_(depth) {}
    virtual ~TopicBase() = default;
    void note_publish(uint64_t timestamp_us);

private:
    friend class TopicList;
    const char* name_;
    size_t depth_;
    uint32_t generation_ = 0;
    uint64_t last_publish_us_ = 0;
    uint64_t window_start_us_ = 0;
    uint32_t window_count_ = 0;
    float rate_hz_ = 0.f;
    TopicBase* next_ = nullptr;
};

// The topics of one object graph, for `listener`. Topics join when added; none is ever removed.
class TopicList {
public:
    void add(TopicBase& topic);
    TopicBase* first() const { return head_; }
    TopicBase* find(const char* name) const;
    size_t size() const { return size_; }

private:
    TopicBase* head_ = nullptr;
    TopicBase* tail_ = nullptr;
    size_t size_ = 0;
};

// A typed topic keeping the last Depth messages. T needs a uint64_t timestamp_us member and a
// free function `void print_fields(const T&, core::Printer&)` found by ADL, or only its
// visit_fields (core/field_printer.hpp prints those).
template <class T, size_t Depth = 4>
class Topic : public TopicBase {
    static_assert(Depth >= 1, "a topic keeps at least its latest message");

public:
    explicit Topic(const char* name) : TopicBase(name, Depth) {}
    // Built straight into a list (as a member of a struct of topics).
    Topic(TopicList& list, const char* name) : TopicBase(name, Depth) { list.add(*this); }

    void publish(const T& message) {
        head_ = (head_ + 1) % Depth;
        ring_[head_] = message;
        note_publish(message.timestamp_us);
    }

    // The newest message; a default-constructed T before the first publication.
    const T& latest() const { return ring_[head_]; }

    void print_latest(Printer& out, size_t count) const override {
        size_t stored = generation() < Depth ? generation() : Depth;
        if (count > stored) count = stored;
        for (size_t k = count; k > 0; --k) {
            const T& m = ring_[(head_ + Depth - (k - 1)) % Depth];
            out.printf("%s #%lu  timestamp %.6f s\n", name(),
                       static_cast<unsigned long>(generation() - (k - 1)),
                       static_cast<double>(m.timestamp_us) * 1e-6);
            print_fields(m, out);
        }
    }

    size_t log_size() const override { return ulog::message_size<T>(); }
    void log_format(ulog::FormatVisitor& out) const override { ulog::write_format<T>(out); }
    bool log_message(uint32_t number, ByteSink& sink) const override {
        const uint32_t back = generation() - number;  // 0: the newest; huge when number is ahead
        if (number == 0 || back >= Depth) return false;
        ulog::write_data(ring_[(head_ + Depth - back) % Depth], sink);
        return true;
    }

private:
    T ring_[Depth] = {};
    size_t head_ = 0;
};

// A reader's view of a topic: remembers which publication it saw last.
template <class T>
class Subscription {
public:
    template <size_t Depth>
    explicit Subscription(const Topic<T, Depth>& topic)
        : base_(&topic), latest_(&Subscription::latest_of<Depth>) {}

    bool updated() const { return base_->generation() != seen_; }
    bool published() const { return base_->generation() != 0; }

    // Copies the newest message and marks it seen; false (and out untouched) before the first
    // publication.
    bool copy(T& out) {
        if (!published()) return false;
        out = latest_(base_);
        seen_ = base_->generation();
        return true;
    }

    // copy() only when updated(): the common "new data?" idiom in one call.
    bool update(T& out) { return updated() && copy(out); }

    const T& peek() const { return latest_(base_); }

private:
    template <size_t Depth>
    static const T& latest_of(const TopicBase* base) {
        return static_cast<const Topic<T, Depth>*>(base)->latest();
    }

    const TopicBase* base_;
    const T& (*latest_)(const TopicBase*);
    uint32_t seen_ = 0;
};

}  // namespace core
