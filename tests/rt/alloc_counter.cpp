// Replaces the global allocation functions of the test executable with counting ones. operator
// new alone misses Eigen, which allocates with std::malloc: malloc and friends are interposed
// too (glibc supports replacing them in the executable) and forwarded to glibc's allocator.
#include "alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SOT_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define SOT_TEST_COUNT_MALLOC 0
#endif
#endif
#if !defined(SOT_TEST_COUNT_MALLOC)
#if defined(__GLIBC__)
#define SOT_TEST_COUNT_MALLOC 1
#else
#define SOT_TEST_COUNT_MALLOC 0
#endif
#endif

namespace {

std::atomic<std::uint64_t> g_news{0};
std::atomic<std::uint64_t> g_deletes{0};
std::atomic<std::uint64_t> g_mallocs{0};
std::atomic<std::uint64_t> g_frees{0};

void count(std::atomic<std::uint64_t>& counter) { counter.fetch_add(1, std::memory_order_relaxed); }

void* countedNew(std::size_t size) {
  count(g_news);
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* countedAlignedNew(std::size_t size, std::align_val_t alignment) {
  count(g_news);
  std::size_t align = static_cast<std::size_t>(alignment);
  if (align < sizeof(void*)) align = sizeof(void*);
  // aligned_alloc wants a size that is a multiple of the alignment.
  const std::size_t rounded = (size + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded == 0 ? align : rounded);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* nothrowNew(std::size_t size) noexcept {
  try {
    return countedNew(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

void* nothrowAlignedNew(std::size_t size, std::align_val_t alignment) noexcept {
  try {
    return countedAlignedNew(size, alignment);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

void countedDelete(void* p) noexcept {
  if (p == nullptr) return;
  count(g_deletes);
  std::free(p);
}

}  // namespace

namespace sot::test {

AllocCount allocCount() {
  return {g_news.load(std::memory_order_relaxed), g_deletes.load(std::memory_order_relaxed),
          g_mallocs.load(std::memory_order_relaxed), g_frees.load(std::memory_order_relaxed)};
}

bool mallocCounted() { return SOT_TEST_COUNT_MALLOC != 0; }

}  // namespace sot::test

void* operator new(std::size_t size) { return countedNew(size); }
void* operator new[](std::size_t size) { return countedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return nothrowNew(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return nothrowNew(size); }
void* operator new(std::size_t size, std::align_val_t al) { return countedAlignedNew(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return countedAlignedNew(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrowAlignedNew(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return nothrowAlignedNew(size, al);
}

void operator delete(void* p) noexcept { countedDelete(p); }
void operator delete[](void* p) noexcept { countedDelete(p); }
void operator delete(void* p, std::size_t) noexcept { countedDelete(p); }
void operator delete[](void* p, std::size_t) noexcept { countedDelete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { countedDelete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { countedDelete(p); }
void operator delete(void* p, std::align_val_t) noexcept { countedDelete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { countedDelete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { countedDelete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { countedDelete(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  countedDelete(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  countedDelete(p);
}

#if SOT_TEST_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  count(g_mallocs);
  return __libc_malloc(size);
}

void* calloc(std::size_t n, std::size_t size) noexcept {
  count(g_mallocs);
  return __libc_calloc(n, size);
}

void* realloc(void* p, std::size_t size) noexcept {
  count(g_mallocs);
  return __libc_realloc(p, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count(g_mallocs);
  return __libc_memalign(alignment, size);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count(g_mallocs);
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count(g_mallocs);
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void free(void* p) noexcept {
  if (p == nullptr) return;
  count(g_frees);
  __libc_free(p);
}
}
#endif
