#include "seadyn/run/restart_file.h"

#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace seadyn::run {

namespace {

constexpr char kMagic[8] = {'S', 'E', 'A', 'D', 'Y', 'N', 'R', 'S'};

constexpr std::array<std::uint32_t, 256> MakeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  return table;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = MakeCrcTable();

std::string Hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

/// Little-endian encoder.
class Encoder {
 public:
  void U8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void U32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) U8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void U64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) U8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void F64(double v) {
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof v, "double must be 64 bits");
    std::memcpy(&bits, &v, sizeof bits);
    U64(bits);
  }
  void Str(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  void Size(std::size_t n) { U32(static_cast<std::uint32_t>(n)); }
  void I32(int v) { U32(static_cast<std::uint32_t>(v)); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

/// Bounds-checked little-endian decoder. After the first failure every read fails.
class Decoder {
 public:
  explicit Decoder(std::string_view in) : in_(in) {}

  bool U8(std::uint8_t* v) {
    if (!Have(1)) return false;
    *v = static_cast<std::uint8_t>(in_[pos_++]);
    return true;
  }
  bool U32(std::uint32_t* v) {
    if (!Have(4)) return false;
    std::uint32_t r = 0;
    for (int k = 0; k < 4; ++k) {
      r |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(in_[pos_++])) << (8 * k);
    }
    *v = r;
    return true;
  }
  bool U64(std::uint64_t* v) {
    if (!Have(8)) return false;
    std::uint64_t r = 0;
    for (int k = 0; k < 8; ++k) {
      r |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(in_[pos_++])) << (8 * k);
    }
    *v = r;
    return true;
  }
  bool F64(double* v) {
    std::uint64_t bits = 0;
    if (!U64(&bits)) return false;
    std::memcpy(v, &bits, sizeof bits);
    return true;
  }
  bool Str(std::string* s) {
    std::uint32_t n = 0;
    if (!U32(&n) || !Have(n)) return false;
    s->assign(in_.substr(pos_, n));
    pos_ += n;
    return true;
  }
  /// A count of items of `item_size` bytes each that must still fit in the input.
  bool Count(std::size_t item_size, std::size_t* n) {
    std::uint32_t v = 0;
    if (!U32(&v)) return false;
    if (item_size > 0 && v > (in_.size() - pos_) / item_size) return Fail();
    *n = v;
    return true;
  }
  bool I32(int* v) {
    std::uint32_t u = 0;
    if (!U32(&u)) return false;
    *v = static_cast<int>(static_cast<std::int32_t>(u));
    return true;
  }
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == in_.size(); }

 private:
  bool Have(std::size_t n) {
    if (!ok_ || in_.size() - pos_ < n) return Fail();
    return true;
  }
  bool Fail() {
    ok_ = false;
    return false;
  }

  std::string_view in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

/// Writes exactly 3NN node entries and NE element entries for every array (NN and NE from
/// positions and unstretched lengths), so that a State with a short array still gives a file
/// that decodes; the missing entries are written as zero / free / inactive.
void EncodeState(const model::State& s, Encoder* e) {
  const Eigen::Index n3 = s.positions.size();
  const Eigen::Index ne = s.unstretched_lengths.size();
  e->F64(s.time);
  e->Size(static_cast<std::size_t>(n3));
  for (Eigen::Index i = 0; i < n3; ++i) e->F64(s.positions[i]);
  for (Eigen::Index i = 0; i < n3; ++i) e->F64(i < s.velocities.size() ? s.velocities[i] : 0.0);
  for (Eigen::Index i = 0; i < n3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e->U8(static_cast<std::uint8_t>(k < s.fixity.size() ? s.fixity[k] : model::Constraint::kFree));
  }
  e->Size(static_cast<std::size_t>(ne));
  for (Eigen::Index i = 0; i < ne; ++i) e->F64(s.unstretched_lengths[i]);
  for (Eigen::Index i = 0; i < ne; ++i) e->F64(i < s.tensions.size() ? s.tensions[i] : 0.0);
  for (Eigen::Index i = 0; i < ne; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e->U8(k < s.active.size() && s.active[k] ? 1 : 0);
  }
  // Version 2: the DYN additions (an array of another size than 3NN / NE is written empty).
  const bool acc = s.accelerations.size() == n3 && n3 > 0;
  e->Size(acc ? static_cast<std::size_t>(n3) : 0);
  if (acc) {
    for (Eigen::Index i = 0; i < n3; ++i) e->F64(s.accelerations[i]);
  }
  const bool visc = s.viscous_tensions.size() == ne && ne > 0;
  e->Size(visc ? static_cast<std::size_t>(ne) : 0);
  if (visc) {
    for (Eigen::Index i = 0; i < ne; ++i) e->F64(s.viscous_tensions[i]);
  }
  const model::State::StepControl& c = s.step_control;
  e->F64(c.time_step);
  e->F64(c.time_step_limit);
  e->I32(c.reductions);
  e->I32(c.good_steps);
  e->I32(c.steps);
  e->F64(c.last_output);
  e->F64(c.last_save);
}

void EncodeGrowth(const SavedState::Growth& g, Encoder* e) {
  e->Size(g.nodes.size());
  for (const model::Node& n : g.nodes) {
    for (int k = 0; k < 3; ++k) e->F64(n.position[k]);
    e->I32(n.id.number);
    e->I32(n.master.number);
    for (model::Constraint c : n.constraints) e->U8(static_cast<std::uint8_t>(c));
    e->U8(static_cast<std::uint8_t>(n.role));
    e->U8(static_cast<std::uint8_t>(n.source.origin));
    e->U8(static_cast<std::uint8_t>(n.source.record.set));
    e->I32(n.source.record.index);
  }
  e->Size(g.elements.size());
  for (const model::Element& el : g.elements) {
    e->F64(el.initial_tension);
    e->F64(el.dummy_tension);
    e->F64(el.unstretched_length);
    e->F64(el.initial_length);
    e->I32(el.id.number);
    e->I32(el.nodes[0].number);
    e->I32(el.nodes[1].number);
    e->I32(el.material_index);
    e->I32(static_cast<int>(el.kind));
    e->I32(el.fluid_index);
    e->I32(el.catenary_line);
    e->I32(el.source.record_index);
    e->U8(el.source.generated ? 1 : 0);
  }
}

/// False (with `*why` when the bytes are wrong rather than short) on a malformed growth.
bool DecodeGrowth(Decoder* d, SavedState::Growth* g, std::string* why) {
  std::size_t nn = 0;
  if (!d->Count(42, &nn)) return false;  // bytes per node
  g->nodes.resize(nn);
  for (std::size_t i = 0; i < nn; ++i) {
    model::Node& n = g->nodes[i];
    for (int k = 0; k < 3; ++k) d->F64(&n.position[k]);
    d->I32(&n.id.number);
    d->I32(&n.master.number);
    for (model::Constraint& c : n.constraints) {
      std::uint8_t v = 0;
      d->U8(&v);
      if (v > static_cast<std::uint8_t>(model::Constraint::kSlave)) {
        *why = "grown model node " + std::to_string(i + 1) + ": constraint code " +
               std::to_string(v) + " is not 0-4";
        return false;
      }
      c = static_cast<model::Constraint>(v);
    }
    std::uint8_t role = 0, origin = 0, set = 0;
    d->U8(&role);
    d->U8(&origin);
    d->U8(&set);
    if (!d->I32(&n.source.record.index)) return false;
    if (role > static_cast<std::uint8_t>(model::NodeRole::kSlave) ||
        origin > static_cast<std::uint8_t>(model::NodeOrigin::kLineGeneration) ||
        set > static_cast<std::uint8_t>(common::DataSet::kTfun)) {
      *why =
          "grown model node " + std::to_string(i + 1) + ": role, origin or data set out of range";
      return false;
    }
    // A model's nodes are numbered 1, 2, ... in order; a master is one of them (or none).
    if (n.id.number != static_cast<int>(i) + 1) {
      *why = "grown model node " + std::to_string(i + 1) + ": numbered " +
             std::to_string(n.id.number) + " (expected " + std::to_string(i + 1) + ")";
      return false;
    }
    if (n.master.number < 0 || static_cast<std::size_t>(n.master.number) > nn) {
      *why = "grown model node " + std::to_string(i + 1) + ": master node " +
             std::to_string(n.master.number) + " is out of range";
      return false;
    }
    n.role = static_cast<model::NodeRole>(role);
    n.source.origin = static_cast<model::NodeOrigin>(origin);
    n.source.record.set = static_cast<common::DataSet>(set);
  }
  std::size_t ne = 0;
  if (!d->Count(65, &ne)) return false;  // bytes per element
  g->elements.resize(ne);
  for (std::size_t i = 0; i < ne; ++i) {
    model::Element& el = g->elements[i];
    d->F64(&el.initial_tension);
    d->F64(&el.dummy_tension);
    d->F64(&el.unstretched_length);
    d->F64(&el.initial_length);
    d->I32(&el.id.number);
    d->I32(&el.nodes[0].number);
    d->I32(&el.nodes[1].number);
    d->I32(&el.material_index);
    int kind = 0;
    d->I32(&kind);
    d->I32(&el.fluid_index);
    d->I32(&el.catenary_line);
    d->I32(&el.source.record_index);
    std::uint8_t generated = 0;
    if (!d->U8(&generated)) return false;
    if (kind < -1 || kind > 1 || generated > 1) {
      *why = "grown model element " + std::to_string(i + 1) + ": kind or flag out of range";
      return false;
    }
    if (el.id.number != static_cast<int>(i) + 1) {
      *why = "grown model element " + std::to_string(i + 1) + ": numbered " +
             std::to_string(el.id.number) + " (expected " + std::to_string(i + 1) + ")";
      return false;
    }
    const auto node_ok = [&](int number) {
      return number >= 1 && static_cast<std::size_t>(number) <= nn;
    };
    if (!node_ok(el.nodes[0].number) || !node_ok(el.nodes[1].number)) {
      *why = "grown model element " + std::to_string(i + 1) + ": a node number is out of range";
      return false;
    }
    el.kind = static_cast<model::ElementKind>(kind);
    el.source.generated = generated == 1;
  }
  return d->ok();
}

/// False (with `*why`) on a malformed state.
bool DecodeState(Decoder* d, model::State* s, std::string* why) {
  std::size_t n3 = 0;
  if (!d->F64(&s->time) || !d->Count(17, &n3)) return false;
  if (n3 % 3 != 0) {
    *why = "a state has " + std::to_string(n3) + " node components, not a multiple of 3";
    return false;
  }
  const auto n3i = static_cast<Eigen::Index>(n3);
  s->positions.resize(n3i);
  s->velocities.resize(n3i);
  for (Eigen::Index i = 0; i < n3i; ++i) d->F64(&s->positions[i]);
  for (Eigen::Index i = 0; i < n3i; ++i) d->F64(&s->velocities[i]);
  s->fixity.resize(n3);
  for (std::size_t i = 0; i < n3; ++i) {
    std::uint8_t c = 0;
    if (!d->U8(&c)) return false;
    if (c > static_cast<std::uint8_t>(model::Constraint::kSlave)) {
      *why = "fixity code " + std::to_string(c) + " of component " + std::to_string(i + 1) +
             " is not 0-4";
      return false;
    }
    s->fixity[i] = static_cast<model::Constraint>(c);
  }
  std::size_t ne = 0;
  if (!d->Count(17, &ne)) return false;
  const auto nei = static_cast<Eigen::Index>(ne);
  s->unstretched_lengths.resize(nei);
  s->tensions.resize(nei);
  for (Eigen::Index i = 0; i < nei; ++i) d->F64(&s->unstretched_lengths[i]);
  for (Eigen::Index i = 0; i < nei; ++i) d->F64(&s->tensions[i]);
  s->active.assign(ne, false);
  for (std::size_t i = 0; i < ne; ++i) {
    std::uint8_t a = 0;
    if (!d->U8(&a)) return false;
    if (a > 1) {
      *why = "active flag " + std::to_string(a) + " of element " + std::to_string(i + 1) +
             " is not 0 or 1";
      return false;
    }
    s->active[i] = a == 1;
  }
  std::size_t na = 0;
  if (!d->Count(8, &na)) return false;
  if (na != 0 && na != n3) {
    *why = "a state has " + std::to_string(na) + " accelerations for " + std::to_string(n3) +
           " node components";
    return false;
  }
  s->accelerations.resize(static_cast<Eigen::Index>(na));
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(na); ++i) d->F64(&s->accelerations[i]);
  std::size_t nv = 0;
  if (!d->Count(8, &nv)) return false;
  if (nv != 0 && nv != ne) {
    *why = "a state has " + std::to_string(nv) + " viscous tensions for " + std::to_string(ne) +
           " elements";
    return false;
  }
  s->viscous_tensions.resize(static_cast<Eigen::Index>(nv));
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(nv); ++i) {
    d->F64(&s->viscous_tensions[i]);
  }
  model::State::StepControl& c = s->step_control;
  d->F64(&c.time_step);
  d->F64(&c.time_step_limit);
  d->I32(&c.reductions);
  d->I32(&c.good_steps);
  d->I32(&c.steps);
  d->F64(&c.last_output);
  d->F64(&c.last_save);
  return d->ok();
}

}  // namespace

int RestartFileCode(deck::SaoType type) {
  switch (type) {
    case deck::SaoType::kDead:
      return 1;
    case deck::SaoType::kLive:
    case deck::SaoType::kTsss:
      return 2;
    case deck::SaoType::kDyn:
      return 3;
    default:
      return 0;
  }
}

std::string RestartFileName(int code) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "restart%02d.sdr", code);
  return buf;
}

int RestartFile::AddDeck(const std::string& file, const std::string& text) {
  for (std::size_t i = 0; i < decks.size(); ++i) {
    if (decks[i].text == text) return static_cast<int>(i);
  }
  decks.push_back({file, text});
  return static_cast<int>(decks.size()) - 1;
}

std::uint32_t Crc32(std::string_view bytes) {
  std::uint32_t c = 0xFFFFFFFFU;
  for (char ch : bytes) c = kCrcTable[(c ^ static_cast<std::uint8_t>(ch)) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

std::string EncodeRestartFile(const RestartFile& file) {
  Encoder p;
  p.U32(static_cast<std::uint32_t>(file.code));
  p.Str(file.label);
  p.Size(file.decks.size());
  for (const StoredDeck& d : file.decks) {
    p.Str(d.file);
    p.Str(d.text);
  }
  p.Size(file.records.size());
  for (const SavedState& r : file.records) {
    p.U32(static_cast<std::uint32_t>(r.model_deck));
    p.U32(static_cast<std::uint32_t>(r.model_problem));
    p.U32(static_cast<std::uint32_t>(r.sao_deck));
    p.U32(static_cast<std::uint32_t>(r.sao_problem));
    p.U32(static_cast<std::uint32_t>(r.sao_index));
    p.U8(static_cast<std::uint8_t>(r.type));
    EncodeState(r.state, &p);
    p.U8(r.growth ? 1 : 0);
    if (r.growth) EncodeGrowth(*r.growth, &p);
  }
  const std::string& payload = p.bytes();
  Encoder h;
  h.bytes().append(kMagic, sizeof kMagic);
  h.U32(kRestartFormatVersion);
  h.U64(payload.size());
  h.U32(Crc32(payload));
  h.bytes() += payload;
  return std::move(h.bytes());
}

std::optional<RestartFile> DecodeRestartFile(std::string_view bytes, std::string* why) {
  if (bytes.size() < kRestartHeaderSize) {
    *why = "is truncated: " + std::to_string(bytes.size()) + " bytes, shorter than its " +
           std::to_string(kRestartHeaderSize) + "-byte header";
    return std::nullopt;
  }
  if (bytes.substr(0, sizeof kMagic) != std::string_view(kMagic, sizeof kMagic)) {
    *why = "is not a seadyn restart file (bad magic number)";
    return std::nullopt;
  }
  Decoder h(bytes.substr(sizeof kMagic, kRestartHeaderSize - sizeof kMagic));
  std::uint32_t version = 0, crc = 0;
  std::uint64_t size = 0;
  h.U32(&version);
  h.U64(&size);
  h.U32(&crc);
  if (version != kRestartFormatVersion) {
    *why = "has format version " + std::to_string(version) +
           (version == 1 ? " (an older seadyn's)" : "") + "; this seadyn reads version " +
           std::to_string(kRestartFormatVersion) +
           (version == 1 ? ": run the saving deck again" : "");
    return std::nullopt;
  }
  const std::string_view payload = bytes.substr(kRestartHeaderSize);
  if (payload.size() < size) {
    *why = "is truncated: its header announces " + std::to_string(size) + " payload bytes, " +
           std::to_string(payload.size()) + " are present";
    return std::nullopt;
  }
  if (payload.size() > size) {
    *why = "is corrupted: " + std::to_string(payload.size()) + " bytes follow the header, " +
           std::to_string(size) + " expected";
    return std::nullopt;
  }
  const std::uint32_t actual = Crc32(payload);
  if (actual != crc) {
    *why =
        "is corrupted: payload checksum " + Hex(actual) + " does not match the stored " + Hex(crc);
    return std::nullopt;
  }

  // The checksum matched: what follows can only fail for a file written by a faulty writer.
  RestartFile file;
  Decoder d(payload);
  std::string what;
  auto malformed = [&](const std::string& w) {
    *why = "is malformed: " + (w.empty() ? std::string("the payload ends early") : w);
    return std::nullopt;
  };
  std::uint32_t code = 0;
  if (!d.U32(&code) || !d.Str(&file.label)) return malformed("");
  if (code < 1 || code > 4) return malformed("file code " + std::to_string(code) + " is not 1-4");
  file.code = static_cast<int>(code);
  std::size_t ndecks = 0;
  if (!d.Count(8, &ndecks)) return malformed("");
  file.decks.resize(ndecks);
  for (StoredDeck& sd : file.decks) {
    if (!d.Str(&sd.file) || !d.Str(&sd.text)) return malformed("");
  }
  std::size_t nrec = 0;
  if (!d.Count(30, &nrec)) return malformed("");
  file.records.resize(nrec);
  for (std::size_t i = 0; i < nrec; ++i) {
    SavedState& r = file.records[i];
    std::uint32_t v[5] = {0, 0, 0, 0, 0};
    std::uint8_t type = 0;
    for (std::uint32_t& x : v) d.U32(&x);
    if (!d.U8(&type)) return malformed("");
    const std::string rec = "record " + std::to_string(i + 1) + ": ";
    if (v[0] >= ndecks || v[2] >= ndecks) return malformed(rec + "deck index out of range");
    if (type > static_cast<std::uint8_t>(deck::SaoType::kChek)) {
      return malformed(rec + "subanalysis type " + std::to_string(type) + " is not 0-6");
    }
    r.model_deck = static_cast<int>(v[0]);
    r.model_problem = static_cast<int>(v[1]);
    r.sao_deck = static_cast<int>(v[2]);
    r.sao_problem = static_cast<int>(v[3]);
    r.sao_index = static_cast<int>(v[4]);
    r.type = static_cast<deck::SaoType>(type);
    if (!DecodeState(&d, &r.state, &what)) return malformed(what.empty() ? "" : rec + what);
    std::uint8_t grown = 0;
    if (!d.U8(&grown)) return malformed("");
    if (grown > 1)
      return malformed(rec + "grown-model flag " + std::to_string(grown) + " is not 0 or 1");
    if (grown == 1) {
      r.growth.emplace();
      if (!DecodeGrowth(&d, &*r.growth, &what)) return malformed(what.empty() ? "" : rec + what);
    }
  }
  if (!d.at_end()) return malformed("bytes left over after the last record");
  return file;
}

bool WriteRestartFile(const std::string& path, const RestartFile& file, std::string* why) {
  const std::string bytes = EncodeRestartFile(file);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      *why = "cannot write '" + tmp + "'";
      return false;
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      *why = "cannot write '" + tmp + "'";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    *why = "cannot write '" + path + "': " + ec.message();
    return false;
  }
  return true;
}

std::optional<RestartFile> ReadRestartFile(const std::string& path, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "restart file '" + path + "' cannot be opened";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    *why = "restart file '" + path + "' cannot be read";
    return std::nullopt;
  }
  std::string reason;
  auto file = DecodeRestartFile(ss.str(), &reason);
  if (!file) *why = "restart file '" + path + "' " + reason;
  return file;
}

}  // namespace seadyn::run
