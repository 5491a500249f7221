#pragma once
/// \file
/// The deck reader's record memory: an arena for a whole deck's records, and an allocator
/// that travels with its container. Large blocks are advised for huge pages
/// (common/large_memory.h).

#include <cstddef>
#include <memory_resource>
#include <type_traits>
#include <vector>

#include "seadyn/common/large_memory.h"

namespace seadyn::deck {

using common::AdviseHugePages;
using common::ReserveLarge;

/// An allocator over a memory resource that travels with its container on move assignment
/// and swap (unlike std::pmr::polymorphic_allocator), so that a record moved into a typed
/// record keeps its arena block instead of being copied to the heap. A copy of a container
/// allocates on the ordinary heap (a null resource), so copies never depend on an arena.
template <typename T>
class RecordAllocator {
 public:
  using value_type = T;
  using propagate_on_container_move_assignment = std::true_type;
  using propagate_on_container_swap = std::true_type;
  using propagate_on_container_copy_assignment = std::false_type;
  using is_always_equal = std::false_type;

  RecordAllocator() noexcept = default;
  explicit RecordAllocator(std::pmr::memory_resource* resource) noexcept : resource_(resource) {}
  template <typename U>
  RecordAllocator(const RecordAllocator<U>& other) noexcept : resource_(other.resource()) {}

  T* allocate(std::size_t n) {
    return static_cast<T*>(Resource()->allocate(n * sizeof(T), alignof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    Resource()->deallocate(p, n * sizeof(T), alignof(T));
  }
  RecordAllocator select_on_container_copy_construction() const { return RecordAllocator(); }

  std::pmr::memory_resource* resource() const noexcept { return resource_; }
  friend bool operator==(const RecordAllocator& a, const RecordAllocator& b) noexcept {
    return a.Resource() == b.Resource();
  }
  friend bool operator!=(const RecordAllocator& a, const RecordAllocator& b) noexcept {
    return !(a == b);
  }

 private:
  std::pmr::memory_resource* Resource() const noexcept {
    return resource_ != nullptr ? resource_ : std::pmr::new_delete_resource();
  }
  std::pmr::memory_resource* resource_ = nullptr;
};

/// A monotonic memory resource in 4 MiB chunks advised for huge pages, for the word arrays of
/// a deck's records (RawRecord::words). Never frees before it is destroyed; not thread-safe.
class RecordArena : public std::pmr::memory_resource {
 public:
  RecordArena();
  ~RecordArena() override;
  RecordArena(const RecordArena&) = delete;
  RecordArena& operator=(const RecordArena&) = delete;

 private:
  void* do_allocate(std::size_t bytes, std::size_t alignment) override;
  void do_deallocate(void*, std::size_t, std::size_t) override {}
  bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override {
    return this == &other;
  }

  std::vector<void*> chunks_;
  char* cursor_ = nullptr;
  char* end_ = nullptr;
};

}  // namespace seadyn::deck
