// SHA-256 on the FIPS 180 test vectors, and MAVLink 2 signing on frames node-mavlink signed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "firmware/mavlink/sha256.hpp"
#include "firmware/mavlink/signing.hpp"
#include "tests/unit/mavlink/golden.hpp"

using namespace mavlink;
using namespace mavlink_test;

namespace {

std::string hex_of(const uint8_t* p, size_t n) {
    static const char* d = "0123456789abcdef";
    std::string s;
    for (size_t k = 0; k < n; ++k) {
        s += d[p[k] >> 4];
        s += d[p[k] & 15];
    }
    return s;
}

std::string sha256_hex(const std::string& text) {
    Sha256 h;
    h.update(reinterpret_cast<const uint8_t*>(text.data()), text.size());
    uint8_t digest[32];
    h.finish(digest);
    return hex_of(digest, 32);
}

// SHA-256("dronecourse"), the key node-mavlink signed the golden frames with.
std::vector<uint8_t> golden_key() {
    return from_hex("b16e7d75689a9ee4de2d8c7aac7519ae33b23f9097b9fc8f1c98738e4681e0fc");
}

Frame parse_one(const std::vector<uint8_t>& bytes) {
    Parser parser;
    EXPECT_EQ(feed(parser, bytes), 1);
    return parser.frame();
}

}  // namespace

TEST(Sha256, Fips180Vectors) {
    EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
              "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, MillionAsInUnevenPieces) {
    Sha256 h;
    const std::string chunk(997, 'a');
    size_t left = 1000000;
    while (left > 0) {
        const size_t n = std::min(left, chunk.size());
        h.update(reinterpret_cast<const uint8_t*>(chunk.data()), n);
        left -= n;
    }
    uint8_t digest[32];
    h.finish(digest);
    EXPECT_EQ(hex_of(digest, 32), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    EXPECT_EQ(sha256_hex("dronecourse"), hex_of(golden_key().data(), 32));  // node's key derivation
}

TEST(MavlinkSigning, NodeMavlinkSignatureVerifies) {
    const Frame f = parse_one(golden_bytes("signed_command_long_0"));
    EXPECT_TRUE(f.is_signed());
    uint8_t sig[6];
    frame_signature(golden_key().data(), f, sig);
    EXPECT_EQ(0, std::memcmp(sig, f.signature + 7, 6));
}

TEST(MavlinkSigning, CheckAcceptsRefusesAndCounts) {
    SignatureCheck check;
    check.set_key(golden_key().data());
    EXPECT_EQ(check.check(parse_one(golden_bytes("command_long"))), SignatureCheck::Verdict::Unsigned);
    EXPECT_EQ(check.check(parse_one(golden_bytes("command_long_v1"))), SignatureCheck::Verdict::Unsigned);
    EXPECT_EQ(check.check(parse_one(golden_bytes("signed_command_long_0"))), SignatureCheck::Verdict::Accepted);
    // The same frame again (a replay), then a newer one.
    EXPECT_EQ(check.check(parse_one(golden_bytes("signed_command_long_0"))), SignatureCheck::Verdict::Replayed);
    EXPECT_EQ(check.check(parse_one(golden_bytes("signed_command_long_1"))), SignatureCheck::Verdict::Accepted);
    EXPECT_EQ(check.check(parse_one(golden_bytes("signed_command_long_0"))), SignatureCheck::Verdict::Replayed);
    // A flipped signature byte (the CRC does not cover it, so the frame still parses).
    std::vector<uint8_t> forged = golden_bytes("signed_command_long_1");
    forged.back() ^= 1;
    EXPECT_EQ(check.check(parse_one(forged)), SignatureCheck::Verdict::BadSignature);
    // Another key.
    std::vector<uint8_t> other = golden_key();
    other[0] ^= 1;
    SignatureCheck wrong;
    wrong.set_key(other.data());
    EXPECT_EQ(wrong.check(parse_one(golden_bytes("signed_command_long_0"))), SignatureCheck::Verdict::BadSignature);
    const SigningCounters& c = check.counters();
    EXPECT_EQ(c.accepted, 2u);
    EXPECT_EQ(c.unsigned_refused, 2u);
    EXPECT_EQ(c.replayed, 2u);
    EXPECT_EQ(c.bad_signature, 1u);
}
