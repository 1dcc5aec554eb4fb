#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace sot::rt {

/// Durations in nanoseconds, counted in a fixed log-linear histogram: values below 64 ns each
/// have their own bucket; above, every power of two is split into 64 buckets of equal width, so
/// a bucket is at most 1/64 of its lower bound wide and a percentile read as the bucket's middle
/// is within 1/128 (0.8 %) of the sample. Durations of 2^40 ns (18 minutes) or more share the
/// last bucket, whose percentiles read as max(); max() stays exact.
///
/// One writer at a time (the loop): record() is a few relaxed loads and stores, no allocation,
/// no read-modify-write. Any thread may read; a reader racing the writer may see a count one
/// tick ahead of the buckets, which percentile() tolerates by summing the buckets itself.
class DurationHistogram {
 public:
  static constexpr unsigned kSubBits = 6;
  static constexpr std::size_t kSub = std::size_t{1} << kSubBits;
  static constexpr unsigned kTopBits = 40;
  static constexpr std::size_t kBuckets = (kTopBits - kSubBits + 1) * kSub;

  void record(std::uint64_t ns) noexcept;

  std::uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  std::uint64_t max() const noexcept { return max_.load(std::memory_order_relaxed); }
  /// Nearest-rank percentile, q in [0, 1] (0.5: median): the middle of the bucket holding the
  /// ceil(q * count)-th smallest sample, never above max(). 0 when empty.
  std::uint64_t percentile(double q) const noexcept;

  static std::size_t bucketOf(std::uint64_t ns) noexcept;
  /// The smallest value of a bucket and one past its largest.
  static std::uint64_t bucketLow(std::size_t bucket) noexcept;
  static std::uint64_t bucketHigh(std::size_t bucket) noexcept;

 private:
  std::array<std::atomic<std::uint64_t>, kBuckets> buckets_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> max_{0};
};

/// Compute time of the ticks, in microseconds.
struct DurationSummary {
  std::uint64_t count = 0;  ///< ticks measured (batch mode may measure fewer than it computes)
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

/// What a reader gets from TickStats, taken without stopping the loop.
struct TickStatsSummary {
  std::uint64_t ticks = 0;     ///< ticks computed (faulted attempts excluded)
  std::uint64_t overruns = 0;  ///< periods whose work ended after the next period boundary
  std::uint64_t skipped = 0;   ///< period boundaries skipped after overruns
  std::uint64_t requests = 0;  ///< requests applied
  std::uint64_t rejected = 0;  ///< requests refused because the queue was full
  DurationSummary cpu;         ///< thread CPU time per tick (CLOCK_THREAD_CPUTIME_ID)
  DurationSummary wall;        ///< wall time per tick (CLOCK_MONOTONIC)
  /// Wall time the loop spends after a tick publishing watches (streams), when there are any.
  DurationSummary publish;
};

/// Counters of a Runtime. Written by the thread that runs the graph (one at a time), except
/// requestRejected(), which posting threads call; read by anyone through summary().
class TickStats {
 public:
  void tickComputed() noexcept { bump(ticks_, 1); }
  void recordCpu(std::uint64_t ns) noexcept { cpu_.record(ns); }
  void recordWall(std::uint64_t ns) noexcept { wall_.record(ns); }
  void recordPublish(std::uint64_t ns) noexcept { publish_.record(ns); }
  void overrun(std::uint64_t skippedPeriods) noexcept {
    bump(overruns_, 1);
    bump(skipped_, skippedPeriods);
  }
  void requestApplied() noexcept { bump(requests_, 1); }
  void requestRejected() noexcept { rejected_.fetch_add(1, std::memory_order_relaxed); }

  TickStatsSummary summary() const noexcept;
  std::uint64_t overruns() const noexcept { return overruns_.load(std::memory_order_relaxed); }
  const DurationHistogram& cpu() const noexcept { return cpu_; }
  const DurationHistogram& wall() const noexcept { return wall_; }

 private:
  /// Single writer: a load and a store are enough, and cheaper than fetch_add.
  static void bump(std::atomic<std::uint64_t>& counter, std::uint64_t n) noexcept {
    counter.store(counter.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
  }

  DurationHistogram cpu_;
  DurationHistogram wall_;
  DurationHistogram publish_;
  std::atomic<std::uint64_t> ticks_{0};
  std::atomic<std::uint64_t> overruns_{0};
  std::atomic<std::uint64_t> skipped_{0};
  std::atomic<std::uint64_t> requests_{0};
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace sot::rt
