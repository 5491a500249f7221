#pragma once
/// \file
/// Memory for large decks. On this project's machines a page fault costs several microseconds
/// (virtualised), and a 100,000-element deck keeps about 100 MB of records and model: touched
/// 4 KiB at a time, the faults cost more than the reading itself. Large, long-lived blocks are
/// therefore advised for transparent huge pages (Linux `madvise(MADV_HUGEPAGE)`; a no-op
/// elsewhere or when the kernel declines).

#include <cstddef>
#include <vector>

namespace seadyn::common {

/// The transparent huge page size assumed (2 MiB).
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// Advises the whole 2 MiB pages inside [data, data + bytes) for transparent huge pages.
/// Call it on memory that has not been touched yet (right after a reserve). Blocks smaller
/// than a huge page are left alone.
void AdviseHugePages(void* data, std::size_t bytes);

/// Reserves `n` elements in `v` and advises the new block for huge pages.
template <typename T, typename A>
void ReserveLarge(std::vector<T, A>* v, std::size_t n) {
  if (n <= v->capacity()) return;
  v->reserve(n);
  AdviseHugePages(v->data(), v->capacity() * sizeof(T));
}

}  // namespace seadyn::common
