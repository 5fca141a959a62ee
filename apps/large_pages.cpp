// Large blocks on transparent huge pages (issue 16). The hexloom CLI replaces the global operator new: a block of
// 4 MiB or more (the arrays of a mesh of a million hexes: hexes, positions, the weave's front, adjacencies, face
// matchings, the Exodus arrays) is asked for 2 MiB pages with madvise(MADV_HUGEPAGE) before it is first touched.
// On this machine (THP in "madvise" mode, a VM with nested paging) 4 KiB pages made every pass over such an array
// cost a TLB miss per page: at 1e6 hexes the memory-bound phases (doublet search, store, export assembly, the
// placement's system) cost 2-6 times per hex what they cost at 1e4. The memory itself comes from malloc as before
// (operator delete is libstdc++'s, which frees it); only the page size changes, so results are the same.
// HEXLOOM_HUGE_PAGES=0 in the environment switches it off (to measure the difference).
#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;  // x86-64 transparent huge page
constexpr std::size_t kLarge = std::size_t{4} << 20;

bool huge_pages_wanted() {
  static const bool on = [] {
    const char* e = std::getenv("HEXLOOM_HUGE_PAGES");
    const bool want = !(e && e[0] == '0');
    // A fixed threshold: every large block is a fresh mapping, advised before its first touch (glibc would
    // otherwise raise the threshold after the first free and serve large blocks from heap pages already touched).
    if (want) mallopt(M_MMAP_THRESHOLD, static_cast<int>(kLarge));
    return want;
  }();
  return on;
}

void advise_huge(void* p, std::size_t n) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t lo = (a + kHuge - 1) & ~(kHuge - 1), hi = (a + n) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // advice only: failure is harmless
}

void* allocate(std::size_t n) {
  if (n == 0) n = 1;
  for (;;) {
    if (void* p = std::malloc(n)) {
      if (n >= kLarge && huge_pages_wanted()) advise_huge(p, n);
      return p;
    }
    std::new_handler h = std::get_new_handler();
    if (!h) throw std::bad_alloc();
    h();
  }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
