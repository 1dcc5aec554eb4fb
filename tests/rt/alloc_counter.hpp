#pragma once

#include <cstdint>

namespace sot::test {

/// Heap calls made so far by every thread of the process.
struct AllocCount {
  std::uint64_t news = 0;     ///< global operator new / new[], every variant
  std::uint64_t deletes = 0;  ///< global operator delete / delete[], every variant, non-null
  std::uint64_t mallocs = 0;  ///< malloc, calloc, realloc and the aligned variants
  std::uint64_t frees = 0;    ///< free of a non-null pointer

  std::uint64_t total() const { return news + deletes + mallocs + frees; }
};

AllocCount allocCount();

/// False in sanitizer builds, where the sanitizer owns malloc: only operator new is counted then.
bool mallocCounted();

/// The calls made between construction and delta().
class AllocWindow {
 public:
  AllocWindow() : start_(allocCount()) {}
  AllocCount delta() const {
    const AllocCount now = allocCount();
    return {now.news - start_.news, now.deletes - start_.deletes, now.mallocs - start_.mallocs,
            now.frees - start_.frees};
  }

 private:
  AllocCount start_;
};

}  // namespace sot::test
