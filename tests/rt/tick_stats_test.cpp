// The tick statistics: bucket layout of the log-linear histogram, and its percentiles against an
// exact computation over the sorted samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <sot/rt/tick_stats.hpp>

namespace {

using sot::rt::DurationHistogram;

/// The nearest-rank percentile of the samples, computed without the histogram.
std::uint64_t exactPercentile(std::vector<std::uint64_t> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto n = static_cast<double>(samples.size());
  auto rank = static_cast<std::size_t>(std::ceil(q * n));
  rank = std::clamp<std::size_t>(rank, 1, samples.size());
  return samples[rank - 1];
}

/// Checks every percentile of interest against the sorted samples: within half the width of
/// the bucket that holds the exact value, and below 2 % relative.
void expectPercentilesMatch(const std::vector<std::uint64_t>& samples, const char* what) {
  auto h = std::make_unique<DurationHistogram>();
  for (std::uint64_t v : samples) h->record(v);
  ASSERT_EQ(h->count(), samples.size()) << what;
  EXPECT_EQ(h->max(), *std::max_element(samples.begin(), samples.end())) << what;
  for (double q : {0.0, 0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999, 1.0}) {
    const std::uint64_t exact = exactPercentile(samples, q);
    const std::uint64_t got = h->percentile(q);
    const std::size_t b = DurationHistogram::bucketOf(exact);
    const double halfWidth =
        static_cast<double>(DurationHistogram::bucketHigh(b) - DurationHistogram::bucketLow(b)) /
        2.0;
    const double error = std::abs(static_cast<double>(got) - static_cast<double>(exact));
    EXPECT_LE(error, halfWidth) << what << ": q = " << q << ", exact " << exact << ", got " << got;
    EXPECT_LT(error, 0.02 * static_cast<double>(exact) + 0.5)
        << what << ": q = " << q << ", exact " << exact << ", got " << got;
  }
}

TEST(rt_tick_stats, BucketsTileTheRangeWithSmallRelativeWidth) {
  // Every value below the top lands in a bucket that holds it; consecutive buckets touch.
  for (std::size_t b = 0; b + 1 < DurationHistogram::kBuckets; ++b) {
    const std::uint64_t low = DurationHistogram::bucketLow(b);
    const std::uint64_t high = DurationHistogram::bucketHigh(b);
    ASSERT_LT(low, high) << "bucket " << b;
    ASSERT_EQ(high, DurationHistogram::bucketLow(b + 1)) << "bucket " << b;
    ASSERT_EQ(DurationHistogram::bucketOf(low), b);
    ASSERT_EQ(DurationHistogram::bucketOf(high - 1), b);
    if (low >= DurationHistogram::kSub) {
      ASSERT_LE(static_cast<double>(high - low) / static_cast<double>(low), 1.0 / 64.0)
          << "bucket " << b;
    } else {
      ASSERT_EQ(high - low, 1u) << "values below 64 ns are exact";
    }
  }
  const std::uint64_t top = std::uint64_t{1} << DurationHistogram::kTopBits;
  EXPECT_EQ(DurationHistogram::bucketOf(top - 1), DurationHistogram::kBuckets - 1);
  EXPECT_EQ(DurationHistogram::bucketOf(top), DurationHistogram::kBuckets - 1);
  EXPECT_EQ(DurationHistogram::bucketOf(std::numeric_limits<std::uint64_t>::max()),
            DurationHistogram::kBuckets - 1);
}

TEST(rt_tick_stats, EmptyHistogramReadsZero) {
  auto h = std::make_unique<DurationHistogram>();
  EXPECT_EQ(h->count(), 0u);
  EXPECT_EQ(h->max(), 0u);
  EXPECT_EQ(h->percentile(0.5), 0u);
  EXPECT_EQ(h->percentile(1.0), 0u);
}

TEST(rt_tick_stats, SmallValuesAreExact) {
  std::vector<std::uint64_t> samples;
  for (std::uint64_t v = 0; v < 64; ++v) samples.push_back(v);
  auto h = std::make_unique<DurationHistogram>();
  for (std::uint64_t v : samples) h->record(v);
  for (double q : {0.01, 0.5, 0.99, 1.0}) {
    EXPECT_EQ(h->percentile(q), exactPercentile(samples, q)) << "q = " << q;
  }
}

TEST(rt_tick_stats, PercentilesOfLogUniformSamplesMatchSortedArray) {
  std::mt19937 rng(20240611);
  // 100 ns to 20 ms, spread over many powers of two.
  std::uniform_real_distribution<double> exponent(std::log(100.0), std::log(2e7));
  std::vector<std::uint64_t> samples;
  for (int i = 0; i < 100000; ++i) {
    samples.push_back(static_cast<std::uint64_t>(std::exp(exponent(rng))));
  }
  expectPercentilesMatch(samples, "log-uniform");
}

TEST(rt_tick_stats, PercentilesOfATickLikeDistributionMatchSortedArray) {
  // What a loop sees: a narrow bulk around 40 us, a tail of rare slow ticks.
  std::mt19937 rng(7);
  std::normal_distribution<double> bulk(40e3, 3e3);
  std::exponential_distribution<double> tail(1.0 / 300e3);
  std::bernoulli_distribution slow(0.015);
  std::vector<std::uint64_t> samples;
  for (int i = 0; i < 50000; ++i) {
    const double v = slow(rng) ? 40e3 + tail(rng) : std::max(1.0, bulk(rng));
    samples.push_back(static_cast<std::uint64_t>(v));
  }
  expectPercentilesMatch(samples, "bulk and tail");
}

TEST(rt_tick_stats, FewSamplesAndTies) {
  expectPercentilesMatch({1234567}, "one sample");
  expectPercentilesMatch({500, 500, 500, 90000, 90000}, "ties");
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint64_t> any(0, 5000000);
  std::vector<std::uint64_t> samples;
  for (int i = 0; i < 37; ++i) samples.push_back(any(rng));
  expectPercentilesMatch(samples, "37 samples");
}

TEST(rt_tick_stats, BeyondTheTopBucketMaxStaysExact) {
  auto h = std::make_unique<DurationHistogram>();
  const std::uint64_t huge = (std::uint64_t{1} << 45) + 12345;
  h->record(1000);
  h->record(huge);
  EXPECT_EQ(h->max(), huge);
  EXPECT_EQ(h->percentile(1.0), huge) << "the overflow bucket reads as the exact max";
  EXPECT_NEAR(static_cast<double>(h->percentile(0.5)), 1000.0, 1000.0 / 128);
}

TEST(rt_tick_stats, SummaryConvertsToMicrosecondsAndCounts) {
  auto stats = std::make_unique<sot::rt::TickStats>();
  for (int i = 0; i < 100; ++i) {
    stats->recordWall(10000);  // 10 us
    stats->recordCpu(8000);
    stats->tickComputed();
  }
  stats->recordWall(2500000);
  stats->recordCpu(2400000);
  stats->tickComputed();
  stats->overrun(2);
  stats->overrun(3);
  stats->requestApplied();
  stats->requestRejected();
  stats->requestRejected();
  const sot::rt::TickStatsSummary s = stats->summary();
  EXPECT_EQ(s.ticks, 101u);
  EXPECT_EQ(s.overruns, 2u);
  EXPECT_EQ(s.skipped, 5u);
  EXPECT_EQ(s.requests, 1u);
  EXPECT_EQ(s.rejected, 2u);
  EXPECT_EQ(s.wall.count, 101u);
  EXPECT_NEAR(s.wall.p50_us, 10.0, 10.0 / 128);
  EXPECT_NEAR(s.wall.p99_us, 10.0, 10.0 / 128);
  EXPECT_DOUBLE_EQ(s.wall.max_us, 2500.0);
  EXPECT_NEAR(s.cpu.p50_us, 8.0, 8.0 / 128);
  EXPECT_DOUBLE_EQ(s.cpu.max_us, 2400.0);
}

}  // namespace
