// The streaming of updates to one client, given its send buffer, without a socket.
#include <gtest/gtest.h>

#include <streaming.hpp>

namespace sot::web {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class Streaming : public ::testing::Test {
 protected:
  bool flush(std::size_t buffered, std::int64_t nowNs) {
    return streamer_.flush(peer_, buffered, nowNs,
                           [this](const std::string& text) { sent_.push_back(text); });
  }

  Streamer streamer_{StreamLimits{100, 0.5}};
  Peer peer_;
  std::vector<std::string> sent_;
};

TEST_F(Streaming, TheNewestUpdatePerSubscriptionInSubscriptionOrder) {
  EXPECT_FALSE(streamer_.collect(peer_, 1)) << "no subscriptions";
  streamer_.offer(peer_, 2, "b1");
  streamer_.offer(peer_, 1, "a1");
  streamer_.offer(peer_, 2, "b2");
  EXPECT_EQ(streamer_.dropped(), 1u);
  EXPECT_FALSE(flush(100, 1000 * kMs)) << "at the limit is not beyond it";
  EXPECT_EQ(sent_, (std::vector<std::string>{"a1", "b2"}));
  EXPECT_TRUE(peer_.pending.empty());
  EXPECT_FALSE(flush(0, 1001 * kMs));
  EXPECT_EQ(sent_.size(), 2u) << "nothing new, nothing sent";
}

TEST_F(Streaming, AFullBufferHoldsUpdatesThenDropsTheClient) {
  const std::int64_t t0 = 1000 * kMs;
  streamer_.offer(peer_, 1, "a1");
  EXPECT_FALSE(flush(101, t0));
  EXPECT_FALSE(flush(101, t0 + 400 * kMs));
  EXPECT_TRUE(sent_.empty());
  EXPECT_EQ(peer_.pending.size(), 1u) << "held, not lost";
  // Drained in time: sent, and the clock starts again at the next full buffer.
  EXPECT_FALSE(flush(50, t0 + 450 * kMs));
  EXPECT_EQ(sent_, std::vector<std::string>{"a1"});
  streamer_.offer(peer_, 1, "a2");
  EXPECT_FALSE(flush(101, t0 + 600 * kMs));
  EXPECT_FALSE(flush(101, t0 + 1090 * kMs)) << "full for less than the limit";
  EXPECT_EQ(streamer_.stuck(), 0u);
  EXPECT_TRUE(flush(101, t0 + 1101 * kMs));
  EXPECT_EQ(streamer_.stuck(), 1u);
  EXPECT_TRUE(peer_.dropping);
  EXPECT_TRUE(peer_.pending.empty());
  EXPECT_EQ(sent_.size(), 1u);
}

}  // namespace
}  // namespace sot::web
