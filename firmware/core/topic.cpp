#include "firmware/core/topic.hpp"

#include <cstring>

namespace core {

void TopicBase::note_publish(uint64_t timestamp_us) {
    ++generation_;
    last_publish_us_ = timestamp_us;
    if (window_count_ == 0 && generation_ == 1) window_start_us_ = timestamp_us;
    ++window_count_;
    uint64_t span = timestamp_us - window_start_us_;
    if (timestamp_us >= window_start_us_ && span >= 1000000) {
        // Publications after the window's first, over the time they took.
        rate_hz_ = static_cast<float>(static_cast<double>(window_count_ - 1) * 1e6 / static_cast<double>(span));
        window_start_us_ = timestamp_us;
        window_count_ = 1;
    } else if (timestamp_us < window_start_us_) {
        window_start_us_ = timestamp_us;  // time went backwards (a restarted simulation): start over
        window_count_ = 1;
    }
}

void TopicList::add(TopicBase& topic) {
    if (topic.next_ != nullptr || &topic == tail_) return;  // already listed
    if (tail_ == nullptr) {
        head_ = tail_ = &topic;
    } else {
        tail_->next_ = &topic;
        tail_ = &topic;
    }
    ++size_;
}

TopicBase* TopicList::find(const char* name) const {
    for (TopicBase* t = head_; t != nullptr; t = t->next()) {
        if (std::strcmp(t->name(), name) == 0) return t;
    }
    return nullptr;
}

}  // namespace core
