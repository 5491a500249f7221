// libFuzzer target: the restart-file reader (run::DecodeRestartFile).
//
// The bytes are a restart file. They are decoded twice: as they are (the header checks: size,
// magic number, version, payload size, checksum) and with the header's payload size and CRC-32
// made to agree with the payload, so that every mutation of the payload reaches the payload
// decoder (a checksummed but inconsistent file is what a faulty writer would give). Besides
// the sanitizers' checks it stops on a refusal without a reason, on a decoded file that does
// not encode back to the same bytes (restart is bit-exact) and on a grown model that is not a
// model's node and element lists.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "seadyn/run/restart_file.h"

namespace {

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "restart_file_fuzz: %s\n", what);
  std::abort();
}

/// A grown model must be a model's node and element lists: numbered 1, 2, ... in order, every
/// node number it holds naming one of its nodes (or none, for a master), every code one of its
/// enumerators.
void CheckGrowth(const seadyn::run::SavedState::Growth& g) {
  const auto nn = static_cast<int>(g.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const seadyn::model::Node& n = g.nodes[i];
    if (n.id.number != static_cast<int>(i) + 1) Fail("a grown node is not numbered in order");
    if (n.master.number < 0 || n.master.number > nn) Fail("a grown node's master is no node");
    if (n.source.record.set > seadyn::common::DataSet::kTfun ||
        n.source.record.set < seadyn::common::DataSet::kBloc) {
      Fail("a grown node's data set code is no data set");
    }
  }
  for (std::size_t i = 0; i < g.elements.size(); ++i) {
    const seadyn::model::Element& e = g.elements[i];
    if (e.id.number != static_cast<int>(i) + 1) Fail("a grown element is not numbered in order");
    for (const seadyn::model::NodeId n : e.nodes) {
      if (n.number < 1 || n.number > nn) Fail("a grown element's node is no node");
    }
  }
}

/// Decodes `bytes`; a decoded file must encode back to `bytes` and hold consistent grown
/// models, a refusal must say why.
void Decode(std::string_view bytes) {
  std::string why;
  const auto file = seadyn::run::DecodeRestartFile(bytes, &why);
  if (!file) {
    if (why.empty()) Fail("a refused file has no reason");
    return;
  }
  if (seadyn::run::EncodeRestartFile(*file) != bytes) {
    Fail("a decoded file does not encode back to its bytes");
  }
  for (const seadyn::run::SavedState& r : file->records) {
    if (r.growth) CheckGrowth(*r.growth);
  }
}

/// Little-endian `v` over `n` bytes of `out` at `at`.
void Put(std::uint64_t v, std::size_t at, int n, std::string* out) {
  for (int k = 0; k < n; ++k) (*out)[at + k] = static_cast<char>((v >> (8 * k)) & 0xFFU);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Decode(bytes);
  if (size < seadyn::run::kRestartHeaderSize) return 0;
  // The header: "SEADYNRS" | u32 version | u64 payload size | u32 CRC-32 of the payload.
  std::string fixed(bytes);
  const std::string_view payload = bytes.substr(seadyn::run::kRestartHeaderSize);
  Put(payload.size(), 12, 8, &fixed);
  Put(seadyn::run::Crc32(payload), 20, 4, &fixed);
  if (fixed != bytes) Decode(fixed);
  return 0;
}
