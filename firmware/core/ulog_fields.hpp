#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "firmware/core/byte_sink.hpp"

// How a message struct describes its fields once, for every reader that needs them by type (the
// ULog logger's format definitions and data messages): a free function found by ADL,
//
//   template <class V> void visit_fields(const Msg& m, V& v) {
//       v("timestamp", m.timestamp_us);   // first, and named as PX4's tools expect it
//       v("position_m", m.position_m);    // float[3]
//       ...
//   }
//
// Scalars, fixed arrays of scalars, enums (logged as their underlying integer), bools and const
// char* names (logged as char[kStringField]) are understood. The same calls produce the format
// text and the bytes, so the two cannot disagree.
namespace core {
namespace ulog {

constexpr size_t kStringField = 16;

template <class T, class = void>
struct Wire {
    using type = T;
};
template <class T>
struct Wire<T, std::enable_if_t<std::is_enum<T>::value>> {
    using type = std::underlying_type_t<T>;
};
template <class T>
using WireT = typename Wire<T>::type;

template <class T>
struct TypeName;
template <>
struct TypeName<uint64_t> {
    static constexpr const char* value = "uint64_t";
};
template <>
struct TypeName<uint32_t> {
    static constexpr const char* value = "uint32_t";
};
template <>
struct TypeName<int32_t> {
    static constexpr const char* value = "int32_t";
};
template <>
struct TypeName<uint16_t> {
    static constexpr const char* value = "uint16_t";
};
template <>
struct TypeName<uint8_t> {
    static constexpr const char* value = "uint8_t";
};
template <>
struct TypeName<float> {
    static constexpr const char* value = "float";
};
template <>
struct TypeName<bool> {
    static constexpr const char* value = "bool";
};

// Bytes of one message on the wire (ULog packs fields, no padding).
struct SizeVisitor {
    size_t bytes = 0;
    template <class T>
    void operator()(const char*, const T&) {
        bytes += sizeof(WireT<T>);
    }
    template <class T, size_t N>
    void operator()(const char*, const T (&)[N]) {
        bytes += N * sizeof(WireT<T>);
    }
    void operator()(const char*, const char* const&) { bytes += kStringField; }
};

// Text of a format definition, "type name;" a field; with no sink it only counts.
class FormatVisitor {
public:
    explicit FormatVisitor(ByteSink* sink) : sink_(sink) {}
    template <class T>
    void operator()(const char* name, const T&) {
        field(TypeName<WireT<T>>::value, 0, name);
    }
    template <class T, size_t N>
    void operator()(const char* name, const T (&)[N]) {
        field(TypeName<WireT<T>>::value, N, name);
    }
    void operator()(const char* name, const char* const&) { field("char", kStringField, name); }
    void text(const char* s) { put(s, std::strlen(s)); }
    size_t length() const { return length_; }

private:
    void put(const char* s, size_t n) {
        if (sink_ != nullptr) sink_->put(s, n);
        length_ += n;
    }
    void field(const char* type, size_t count, const char* name) {
        text(type);
        if (count > 0) {
            char digits[12];
            size_t n = 0;
            for (size_t c = count; c > 0; c /= 10) digits[n++] = static_cast<char>('0' + c % 10);
            put("[", 1);
            while (n > 0) put(&digits[--n], 1);
            put("]", 1);
        }
        put(" ", 1);
        text(name);
        put(";", 1);
    }
    ByteSink* sink_;
    size_t length_ = 0;
};

// The fields' bytes, little-endian as both targets are.
class DataVisitor {
public:
    explicit DataVisitor(ByteSink& sink) : sink_(sink) {}
    template <class T>
    void operator()(const char*, const T& v) {
        const WireT<T> w = static_cast<WireT<T>>(v);
        sink_.put(&w, sizeof(w));
    }
    template <class T, size_t N>
    void operator()(const char* name, const T (&a)[N]) {
        for (size_t k = 0; k < N; ++k) (*this)(name, a[k]);
    }
    void operator()(const char*, const char* const& s) {
        char out[kStringField] = {};
        for (size_t k = 0; s != nullptr && k < kStringField && s[k] != '\0'; ++k) out[k] = s[k];
        sink_.put(out, sizeof(out));
    }

private:
    ByteSink& sink_;
};

template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, decltype(visit_fields(std::declval<const T&>(), std::declval<SizeVisitor&>()))> : std::true_type {};

// Wire size of T's message; 0 when T describes no fields (it is then not logged).
template <class T>
size_t message_size(std::true_type) {
    SizeVisitor v;
    visit_fields(T{}, v);
    return v.bytes;
}
template <class T>
size_t message_size(std::false_type) {
    return 0;
}
template <class T>
size_t message_size() {
    return message_size<T>(HasFields<T>{});
}

template <class T>
void write_format(FormatVisitor& out, std::true_type) {
    visit_fields(T{}, out);
}
template <class T>
void write_format(FormatVisitor&, std::false_type) {}
template <class T>
void write_format(FormatVisitor& out) {
    write_format<T>(out, HasFields<T>{});
}

template <class T>
void write_data(const T& m, ByteSink& sink, std::true_type) {
    DataVisitor v(sink);
    visit_fields(m, v);
}
template <class T>
void write_data(const T&, ByteSink&, std::false_type) {}
template <class T>
void write_data(const T& m, ByteSink& sink) {
    write_data(m, sink, HasFields<T>{});
}

}  // namespace ulog
}  // namespace core
