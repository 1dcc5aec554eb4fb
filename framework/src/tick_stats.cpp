#include "sot/rt/tick_stats.hpp"

#include <algorithm>
#include <cmath>

namespace sot::rt {

namespace {

unsigned highestBit(std::uint64_t v) noexcept {
  return 63u - static_cast<unsigned>(__builtin_clzll(v));
}

double toMicroseconds(std::uint64_t ns) noexcept { return static_cast<double>(ns) * 1e-3; }

DurationSummary summarise(const DurationHistogram& h) noexcept {
  DurationSummary s;
  s.count = h.count();
  s.p50_us = toMicroseconds(h.percentile(0.50));
  s.p99_us = toMicroseconds(h.percentile(0.99));
  s.max_us = toMicroseconds(h.max());
  return s;
}

}  // namespace

std::size_t DurationHistogram::bucketOf(std::uint64_t ns) noexcept {
  if (ns < kSub) return static_cast<std::size_t>(ns);
  const unsigned e = highestBit(ns);
  if (e >= kTopBits) return kBuckets - 1;
  // Group g >= 1 holds [2^(g+5), 2^(g+6)) in 64 steps of 2^(g-1).
  const unsigned shift = e - kSubBits;
  const std::size_t sub = static_cast<std::size_t>(ns >> shift) - kSub;
  return (shift + 1) * kSub + sub;
}

std::uint64_t DurationHistogram::bucketLow(std::size_t bucket) noexcept {
  const std::size_t group = bucket / kSub;
  if (group == 0) return bucket;
  return static_cast<std::uint64_t>(kSub + bucket % kSub) << (group - 1);
}

std::uint64_t DurationHistogram::bucketHigh(std::size_t bucket) noexcept {
  const std::size_t group = bucket / kSub;
  return bucketLow(bucket) + (group == 0 ? 1 : std::uint64_t{1} << (group - 1));
}

void DurationHistogram::record(std::uint64_t ns) noexcept {
  auto& b = buckets_[bucketOf(ns)];
  b.store(b.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  if (ns > max_.load(std::memory_order_relaxed)) max_.store(ns, std::memory_order_relaxed);
}

std::uint64_t DurationHistogram::percentile(double q) const noexcept {
  std::uint64_t total = 0;
  for (const auto& b : buckets_) total += b.load(std::memory_order_relaxed);
  if (total == 0) return 0;
  const double clamped = std::clamp(q, 0.0, 1.0);
  auto rank = static_cast<std::uint64_t>(std::ceil(clamped * static_cast<double>(total)));
  rank = std::clamp<std::uint64_t>(rank, 1, total);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBuckets; ++i) {
    seen += buckets_[i].load(std::memory_order_relaxed);
    if (seen >= rank) {
      // The last bucket also holds every longer duration: max() is the better estimate there.
      if (i == kBuckets - 1) return max();
      const std::uint64_t low = bucketLow(i);
      const std::uint64_t middle = low + (bucketHigh(i) - low) / 2;
      return std::min(middle, std::max(max(), low));
    }
  }
  return max();
}

TickStatsSummary TickStats::summary() const noexcept {
  TickStatsSummary s;
  s.ticks = ticks_.load(std::memory_order_relaxed);
  s.overruns = overruns_.load(std::memory_order_relaxed);
  s.skipped = skipped_.load(std::memory_order_relaxed);
  s.requests = requests_.load(std::memory_order_relaxed);
  s.rejected = rejected_.load(std::memory_order_relaxed);
  s.cpu = summarise(cpu_);
  s.wall = summarise(wall_);
  s.publish = summarise(publish_);
  return s;
}

}  // namespace sot::rt
