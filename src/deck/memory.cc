#include "seadyn/deck/memory.h"

#include <cstdint>
#include <cstdlib>
#include <new>

namespace seadyn::deck {

using common::kHugePage;

namespace {
constexpr std::size_t kChunk = std::size_t{4} << 20;
}  // namespace

RecordArena::RecordArena() = default;

RecordArena::~RecordArena() {
  for (void* c : chunks_) std::free(c);
}

void* RecordArena::do_allocate(std::size_t bytes, std::size_t alignment) {
  auto aligned = [alignment](char* p) {
    const auto v = reinterpret_cast<std::uintptr_t>(p);
    return reinterpret_cast<char*>((v + alignment - 1) & ~(std::uintptr_t{alignment} - 1));
  };
  char* p = cursor_ != nullptr ? aligned(cursor_) : nullptr;
  if (p == nullptr || p + bytes > end_) {
    const std::size_t size = bytes + alignment > kChunk ? bytes + alignment : kChunk;
    void* chunk = std::aligned_alloc(kHugePage, (size + kHugePage - 1) & ~(kHugePage - 1));
    if (chunk == nullptr) throw std::bad_alloc();
    AdviseHugePages(chunk, size);
    chunks_.push_back(chunk);
    cursor_ = static_cast<char*>(chunk);
    end_ = cursor_ + size;
    p = aligned(cursor_);
  }
  cursor_ = p + bytes;
  return p;
}

}  // namespace seadyn::deck
