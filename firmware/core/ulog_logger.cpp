#include "firmware/core/ulog_logger.hpp"

#include "firmware/core/ulog_writer.hpp"

namespace core {

bool UlogLogger::start(ByteSink& sink, const char* board_name) {
    stop();
    if (!ulog::write_header(sink, clock_.now_us())) return false;
    sink_ = &sink;
    defined_ = false;
    dropped_ = missed_ = written_ = 0;
    return info("sys_name", "dronecourse") && info("ver_hw", board_name);
}

bool UlogLogger::info(const char* key, const char* text) {
    // Information belongs to the definitions section: refused once data was written.
    if (sink_ == nullptr || defined_) return false;
    const bool ok = ulog::write_info(*sink_, key, text);
    count(ok);
    return ok;
}

bool UlogLogger::info(const char* key, uint32_t value) {
    if (sink_ == nullptr || defined_) return false;
    const bool ok = ulog::write_info(*sink_, key, value);
    count(ok);
    return ok;
}

void UlogLogger::stop() {
    Log::remove_tap(this);
    sink_ = nullptr;
}

void UlogLogger::write_param(ParamHandle h) {
    const ParamDef& d = params_.def(h);
    count(d.type == ParamType::Float ? ulog::write_param_float(*sink_, d.name, params_.get_float(h))
                                     : ulog::write_param_int(*sink_, d.name, params_.get_int(h)));
}

void UlogLogger::write_params(uint32_t generation) {
    // One change since the last look: that parameter alone; more (a `param load`): all of them,
    // as a reader keeps the last value of each name.
    if (generation == param_generation_ + 1 && params_.last_changed().valid()) {
        write_param(params_.last_changed());
    } else {
        for (size_t k = 0; k < params_.size(); ++k) write_param(params_.at(k));
    }
    param_generation_ = generation;
}

void UlogLogger::write_definitions() {
    if (topics_.size() > kMaxTopics) {
        DC_LOG_WARN("logger", "%u topics: only the first %u are logged", static_cast<unsigned>(topics_.size()),
                    static_cast<unsigned>(kMaxTopics));
    }
    size_t k = 0;
    for (const TopicBase* t = topics_.first(); t != nullptr && k < kMaxTopics; t = t->next(), ++k) {
        if (t->log_size() > 0) count(ulog::write_format(*sink_, *t));
    }
    write_params(params_.generation());
    k = 0;
    for (const TopicBase* t = topics_.first(); t != nullptr && k < kMaxTopics; t = t->next(), ++k) {
        if (t->log_size() > 0) count(ulog::write_add_logged(*sink_, static_cast<uint16_t>(k), *t));
        // What the topic still keeps from before the start is logged too.
        const uint32_t kept = t->generation() < t->depth() ? t->generation() : static_cast<uint32_t>(t->depth());
        seen_[k] = t->generation() - kept;
    }
    defined_ = true;
    if (!Log::add_tap(this)) count(false);  // every tap taken: the log lines go unrecorded
}

void UlogLogger::update() {
    if (sink_ == nullptr) return;
    if (!defined_) write_definitions();
    if (params_.generation() != param_generation_) write_params(params_.generation());
    size_t k = 0;
    for (const TopicBase* t = topics_.first(); t != nullptr && k < kMaxTopics; t = t->next(), ++k) {
        const uint32_t now = t->generation();
        if (now == seen_[k] || t->log_size() == 0) continue;
        uint32_t first = seen_[k] + 1;
        if (now - seen_[k] > t->depth()) {
            missed_ += now - seen_[k] - static_cast<uint32_t>(t->depth());
            first = now - static_cast<uint32_t>(t->depth()) + 1;
        }
        for (uint32_t n = first; n <= now; ++n) {
            const bool ok = ulog::write_data(*sink_, static_cast<uint16_t>(k), *t, n);
            count(ok);
            if (ok) ++written_;
        }
        seen_[k] = now;
    }
}

void UlogLogger::line(LogLevel level, const char* line) {
    // The lines the console shows (those that pass its level), as the console shows them.
    if (sink_ == nullptr || !defined_ || level < Log::level()) return;
    ulog::LogLevel l = ulog::LogLevel::Info;
    switch (level) {
        case LogLevel::Debug: l = ulog::LogLevel::Debug; break;
        case LogLevel::Warn: l = ulog::LogLevel::Warning; break;
        case LogLevel::Error: l = ulog::LogLevel::Error; break;
        default: break;
    }
    count(ulog::write_log(*sink_, l, clock_.now_us(), line));
}

}  // namespace core
