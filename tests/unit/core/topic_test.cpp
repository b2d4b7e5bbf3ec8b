#include "firmware/core/topic.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

struct Sample {
    uint64_t timestamp_us = 0;
    float value = 0.f;
};

void print_fields(const Sample& s, core::Printer& out) { out.printf("  value: %.2f\n", static_cast<double>(s.value)); }

}  // namespace

TEST(Topic, SubscriptionSeesEachPublicationOnce) {
    core::Topic<Sample> topic("sample");
    core::Subscription<Sample> sub(topic);
    Sample s;
    EXPECT_FALSE(sub.updated());
    EXPECT_FALSE(sub.copy(s));
    topic.publish({10, 1.5f});
    EXPECT_TRUE(sub.updated());
    EXPECT_TRUE(sub.update(s));
    EXPECT_FLOAT_EQ(s.value, 1.5f);
    EXPECT_FALSE(sub.updated());
    EXPECT_FALSE(sub.update(s));
    topic.publish({20, 2.5f});
    topic.publish({30, 3.5f});
    EXPECT_TRUE(sub.copy(s));
    EXPECT_FLOAT_EQ(s.value, 3.5f);  // a slow reader gets the newest, not a backlog
    EXPECT_EQ(topic.generation(), 3u);
    EXPECT_EQ(topic.last_publish_us(), 30u);
}

TEST(Topic, IndependentSubscribers) {
    core::Topic<Sample> topic("sample");
    core::Subscription<Sample> a(topic), b(topic);
    topic.publish({1, 1.f});
    Sample s;
    EXPECT_TRUE(a.update(s));
    EXPECT_TRUE(b.updated());
}

TEST(Topic, RateMeasuredOverASecond) {
    core::Topic<Sample> topic("sample");
    for (int k = 0; k <= 100; ++k) topic.publish({static_cast<uint64_t>(k) * 20000u, 0.f});  // 50 Hz for 2 s
    EXPECT_NEAR(topic.rate_hz(), 50.f, 0.01f);
}

TEST(Topic, ListenerPrintsLatestMessagesOldestFirst) {
    core::Topic<Sample, 3> topic("sample");
    for (int k = 1; k <= 5; ++k) topic.publish({static_cast<uint64_t>(k) * 1000000u, static_cast<float>(k)});
    char buf[512];
    core::BufferPrinter out(buf, sizeof(buf));
    topic.print_latest(out, 10);  // asks for more than are kept
    std::string text = out.text();
    EXPECT_EQ(text.find("value: 2.00"), std::string::npos);
    size_t three = text.find("value: 3.00"), five = text.find("value: 5.00");
    ASSERT_NE(three, std::string::npos);
    ASSERT_NE(five, std::string::npos);
    EXPECT_LT(three, five);
    EXPECT_NE(text.find("sample #5"), std::string::npos);
}

TEST(TopicList, FindsByNameInOrder) {
    core::Topic<Sample> a("alpha"), b("beta");
    core::TopicList list;
    list.add(a);
    list.add(b);
    list.add(a);  // twice is once
    EXPECT_EQ(list.size(), 2u);
    EXPECT_EQ(list.find("beta"), &b);
    EXPECT_EQ(list.find("gamma"), nullptr);
    EXPECT_EQ(list.first(), &a);
    EXPECT_EQ(list.first()->next(), &b);
}
