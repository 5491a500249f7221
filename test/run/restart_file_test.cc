// Tests of the restart file format (restart_file.h): bit-exact round trips, the exact refusal
// messages for truncated, corrupted and foreign files, and the file I/O.

#include "seadyn/run/restart_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace seadyn::run {
namespace {

namespace fs = std::filesystem;
using model::Constraint;
using model::State;

/// A state with awkward values: -0, a denormal, the extremes, pi; mixed fixity and activity.
State MakeState(int nodes, int elements, double t) {
  State s;
  s.time = t;
  s.positions.resize(3 * nodes);
  s.velocities.resize(3 * nodes);
  for (int i = 0; i < 3 * nodes; ++i) {
    s.positions[i] = 3.14159265358979 * (i + 1) + 1e-13 * i;
    s.velocities[i] = -0.1 * i;
  }
  s.positions[0] = -0.0;
  if (3 * nodes > 1) s.positions[1] = std::numeric_limits<double>::denorm_min();
  if (3 * nodes > 2) s.positions[2] = std::numeric_limits<double>::max();
  if (3 * nodes > 3) s.velocities[3] = std::numeric_limits<double>::lowest();
  s.unstretched_lengths.resize(elements);
  s.tensions.resize(elements);
  for (int e = 0; e < elements; ++e) {
    s.unstretched_lengths[e] = 336.0 + e / 7.0;
    s.tensions[e] = 605.125 * (e + 1) / 3.0;
  }
  s.active.assign(elements, true);
  if (elements > 1) s.active[1] = false;
  s.fixity.assign(3 * nodes, Constraint::kFree);
  if (3 * nodes > 5) {
    s.fixity[3] = Constraint::kFixed;
    s.fixity[4] = Constraint::kPayoutReserved;
    s.fixity[5] = Constraint::kFixedNoRelease;
  }
  if (3 * nodes > 6) s.fixity[6] = Constraint::kSlave;
  return s;
}

RestartFile MakeFile() {
  RestartFile f;
  f.code = 1;
  f.label = "BUOY RELAXATION DEMONSTRATION PROBLEM";
  f.AddDeck("deck.sdn", "TITLE;\nPROB;3,2\nNODE\n1\n3\nELEM\n1,1,2\n2,2,3\nDEAD\nEND\n");
  SavedState r;
  r.model_deck = 0;
  r.model_problem = 0;
  r.sao_deck = 0;
  r.sao_problem = 0;
  r.sao_index = 0;
  r.type = deck::SaoType::kDead;
  r.state = MakeState(3, 2, 1.0);
  f.records.push_back(r);
  r.sao_index = 1;
  r.type = deck::SaoType::kLive;
  r.state = MakeState(3, 2, 0.5);
  f.records.push_back(r);
  return f;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameState(const State& a, const State& b) {
  EXPECT_TRUE(SameBits(a.time, b.time));
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.velocities.size(), b.velocities.size());
  ASSERT_EQ(a.unstretched_lengths.size(), b.unstretched_lengths.size());
  ASSERT_EQ(a.tensions.size(), b.tensions.size());
  for (Eigen::Index i = 0; i < a.positions.size(); ++i) {
    EXPECT_TRUE(SameBits(a.positions[i], b.positions[i])) << "position " << i;
    EXPECT_TRUE(SameBits(a.velocities[i], b.velocities[i])) << "velocity " << i;
  }
  for (Eigen::Index i = 0; i < a.tensions.size(); ++i) {
    EXPECT_TRUE(SameBits(a.unstretched_lengths[i], b.unstretched_lengths[i]));
    EXPECT_TRUE(SameBits(a.tensions[i], b.tensions[i]));
  }
  EXPECT_EQ(a.active, b.active);
  EXPECT_EQ(a.fixity, b.fixity);
  ASSERT_EQ(a.accelerations.size(), b.accelerations.size());
  for (Eigen::Index i = 0; i < a.accelerations.size(); ++i) {
    EXPECT_TRUE(SameBits(a.accelerations[i], b.accelerations[i])) << "acceleration " << i;
  }
  ASSERT_EQ(a.viscous_tensions.size(), b.viscous_tensions.size());
  for (Eigen::Index i = 0; i < a.viscous_tensions.size(); ++i) {
    EXPECT_TRUE(SameBits(a.viscous_tensions[i], b.viscous_tensions[i]));
  }
  EXPECT_TRUE(SameBits(a.step_control.time_step, b.step_control.time_step));
  EXPECT_TRUE(SameBits(a.step_control.time_step_limit, b.step_control.time_step_limit));
  EXPECT_EQ(a.step_control.reductions, b.step_control.reductions);
  EXPECT_EQ(a.step_control.good_steps, b.step_control.good_steps);
  EXPECT_EQ(a.step_control.steps, b.step_control.steps);
  EXPECT_TRUE(SameBits(a.step_control.last_output, b.step_control.last_output));
  EXPECT_TRUE(SameBits(a.step_control.last_save, b.step_control.last_save));
}

TEST(RestartFileTest, DynamicAdditionsAndGrowthRoundTrip) {
  RestartFile f = MakeFile();
  f.code = 3;
  SavedState& r = f.records[1];
  r.type = deck::SaoType::kDyn;
  r.state.accelerations.resize(9);
  for (int i = 0; i < 9; ++i) r.state.accelerations[i] = -9.80665 * i + 1e-300;
  r.state.viscous_tensions.resize(2);
  r.state.viscous_tensions << 0.1, -0.0;
  r.state.step_control = {0.0125, 0.05, 2, 17, 4001, 12.5, 10.0};
  SavedState::Growth g;
  g.nodes.resize(3);
  for (int i = 0; i < 3; ++i) {
    g.nodes[static_cast<std::size_t>(i)].id = model::NodeId{i + 1};
    g.nodes[static_cast<std::size_t>(i)].position = Eigen::Vector3d(i, -2.5 * i, 1e-17);
  }
  g.nodes[2].constraints = {Constraint::kPayoutReserved, Constraint::kFixed,
                            Constraint::kFixedNoRelease};
  g.nodes[1].role = model::NodeRole::kBodyPosition;
  g.elements.resize(2);
  g.elements[0].id = model::ElementId{1};
  g.elements[0].nodes = {model::NodeId{1}, model::NodeId{2}};
  g.elements[1].id = model::ElementId{2};
  g.elements[1].nodes = {model::NodeId{3}, model::NodeId{2}};
  g.elements[1].kind = model::ElementKind::kCatenary;
  g.elements[1].unstretched_length = 5000.0;
  g.elements[1].material_index = 1;
  g.elements[1].source.generated = true;
  r.growth = g;
  std::string why;
  const auto back = DecodeRestartFile(EncodeRestartFile(f), &why);
  ASSERT_TRUE(back) << why;
  ASSERT_EQ(back->records.size(), 2U);
  EXPECT_FALSE(back->records[0].growth);
  ExpectSameState(back->records[1].state, r.state);
  ASSERT_TRUE(back->records[1].growth);
  const SavedState::Growth& h = *back->records[1].growth;
  ASSERT_EQ(h.nodes.size(), 3U);
  ASSERT_EQ(h.elements.size(), 2U);
  EXPECT_EQ(h.nodes[2].constraints, g.nodes[2].constraints);
  EXPECT_EQ(h.nodes[1].role, model::NodeRole::kBodyPosition);
  EXPECT_EQ(h.nodes[2].position, g.nodes[2].position);
  EXPECT_EQ(h.elements[1].nodes[0].number, 3);
  EXPECT_EQ(h.elements[1].kind, model::ElementKind::kCatenary);
  EXPECT_EQ(h.elements[1].unstretched_length, 5000.0);
  EXPECT_EQ(h.elements[1].material_index, 1);
  EXPECT_TRUE(h.elements[1].source.generated);
  // A growth element naming a node beyond the grown node list is refused.
  r.growth->elements[1].nodes[0] = model::NodeId{4};
  std::string bytes = EncodeRestartFile(f);
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is malformed: record 2: grown model element 2: a node number is out of range");
}

// A grown model must be a model's node and element lists: numbered in order, masters among its
// nodes, data set codes of data sets. (These are written as they are, so a faulty writer is
// what gives such a file; restart_file_fuzz found the first.)
TEST(RestartFileTest, GrownModelWithWrongNumbersOrCodesIsRefused) {
  RestartFile f = MakeFile();
  SavedState::Growth g;
  g.nodes.resize(3);
  for (int i = 0; i < 3; ++i) g.nodes[static_cast<std::size_t>(i)].id = model::NodeId{i + 1};
  g.nodes[2].master = model::NodeId{3};
  g.elements.resize(2);
  g.elements[0].id = model::ElementId{1};
  g.elements[0].nodes = {model::NodeId{1}, model::NodeId{2}};
  g.elements[1].id = model::ElementId{2};
  g.elements[1].nodes = {model::NodeId{2}, model::NodeId{3}};
  f.records[1].growth = g;
  std::string why;
  ASSERT_TRUE(DecodeRestartFile(EncodeRestartFile(f), &why)) << why;

  f.records[1].growth->nodes[1].id = model::NodeId{7};
  EXPECT_FALSE(DecodeRestartFile(EncodeRestartFile(f), &why));
  EXPECT_EQ(why, "is malformed: record 2: grown model node 2: numbered 7 (expected 2)");
  f.records[1].growth = g;
  f.records[1].growth->nodes[2].master = model::NodeId{4};
  EXPECT_FALSE(DecodeRestartFile(EncodeRestartFile(f), &why));
  EXPECT_EQ(why, "is malformed: record 2: grown model node 3: master node 4 is out of range");
  f.records[1].growth = g;
  f.records[1].growth->nodes[0].source.record.set = static_cast<common::DataSet>(15);
  EXPECT_FALSE(DecodeRestartFile(EncodeRestartFile(f), &why));
  EXPECT_EQ(why,
            "is malformed: record 2: grown model node 1: role, origin or data set out of range");
  f.records[1].growth = g;
  f.records[1].growth->elements[1].id = model::ElementId{1};
  EXPECT_FALSE(DecodeRestartFile(EncodeRestartFile(f), &why));
  EXPECT_EQ(why, "is malformed: record 2: grown model element 2: numbered 1 (expected 2)");
}

/// Rewrites the header's CRC so that a deliberately altered payload passes the checksum.
void FixCrc(std::string* bytes) {
  const std::uint32_t crc = Crc32(std::string_view(*bytes).substr(kRestartHeaderSize));
  for (int k = 0; k < 4; ++k) (*bytes)[20 + k] = static_cast<char>((crc >> (8 * k)) & 0xFF);
}

TEST(RestartFileTest, Crc32CheckValue) {
  EXPECT_EQ(Crc32("123456789"), 0xCBF43926U);
  EXPECT_EQ(Crc32(""), 0U);
}

TEST(RestartFileTest, FileCodesAndNames) {
  EXPECT_EQ(RestartFileCode(deck::SaoType::kDead), 1);
  EXPECT_EQ(RestartFileCode(deck::SaoType::kLive), 2);
  EXPECT_EQ(RestartFileCode(deck::SaoType::kTsss), 2);
  EXPECT_EQ(RestartFileCode(deck::SaoType::kDyn), 3);
  EXPECT_EQ(RestartFileCode(deck::SaoType::kMode), 0);
  EXPECT_EQ(RestartFileName(1), "restart01.sdr");
  EXPECT_EQ(RestartFileName(4), "restart04.sdr");
}

TEST(RestartFileTest, AddDeckKeepsOneCopyOfEachText) {
  RestartFile f;
  EXPECT_EQ(f.AddDeck("a.sdn", "X"), 0);
  EXPECT_EQ(f.AddDeck("b.sdn", "Y"), 1);
  EXPECT_EQ(f.AddDeck("c.sdn", "X"), 0);
  EXPECT_EQ(f.decks.size(), 2U);
}

TEST(RestartFileTest, HeaderLayout) {
  const std::string bytes = EncodeRestartFile(MakeFile());
  ASSERT_GT(bytes.size(), kRestartHeaderSize);
  EXPECT_EQ(bytes.substr(0, 8), "SEADYNRS");
  EXPECT_EQ(bytes[8], 2);  // version 2, little-endian
  EXPECT_EQ(bytes[9], 0);
  std::uint64_t size = 0;
  for (int k = 0; k < 8; ++k) {
    size |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[12 + k])) << (8 * k);
  }
  EXPECT_EQ(size, bytes.size() - kRestartHeaderSize);
}

TEST(RestartFileTest, RoundTripIsBitExact) {
  const RestartFile f = MakeFile();
  std::string why;
  const auto g = DecodeRestartFile(EncodeRestartFile(f), &why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->code, 1);
  EXPECT_EQ(g->label, f.label);
  ASSERT_EQ(g->decks.size(), 1U);
  EXPECT_EQ(g->decks[0].file, "deck.sdn");
  EXPECT_EQ(g->decks[0].text, f.decks[0].text);
  ASSERT_EQ(g->records.size(), 2U);
  EXPECT_EQ(g->records[1].sao_index, 1);
  EXPECT_EQ(g->records[1].type, deck::SaoType::kLive);
  for (int i = 0; i < 2; ++i) ExpectSameState(f.records[i].state, g->records[i].state);
  // -0 stays -0 and the denormal stays a denormal.
  EXPECT_TRUE(std::signbit(g->records[0].state.positions[0]));
  EXPECT_EQ(g->records[0].state.positions[1], std::numeric_limits<double>::denorm_min());
  // Encoding the decoded file gives the same bytes.
  EXPECT_EQ(EncodeRestartFile(*g), EncodeRestartFile(f));
}

TEST(RestartFileTest, EmptyFileRoundTrips) {
  RestartFile f;
  f.code = 4;
  std::string why;
  const auto g = DecodeRestartFile(EncodeRestartFile(f), &why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->code, 4);
  EXPECT_TRUE(g->records.empty());
}

TEST(RestartFileTest, ShortArraysAreWrittenAsZeros) {
  RestartFile f = MakeFile();
  f.records.resize(1);
  f.records[0].state.velocities.resize(0);
  f.records[0].state.fixity.clear();
  std::string why;
  const auto g = DecodeRestartFile(EncodeRestartFile(f), &why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->records[0].state.velocities.size(), 9);
  EXPECT_EQ(g->records[0].state.velocities.norm(), 0.0);
  EXPECT_EQ(g->records[0].state.fixity, std::vector<Constraint>(9, Constraint::kFree));
}

TEST(RestartFileTest, TruncatedHeaderIsRefused) {
  const std::string bytes = EncodeRestartFile(MakeFile());
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes.substr(0, 10), &why));
  EXPECT_EQ(why, "is truncated: 10 bytes, shorter than its 24-byte header");
  EXPECT_FALSE(DecodeRestartFile("", &why));
  EXPECT_EQ(why, "is truncated: 0 bytes, shorter than its 24-byte header");
}

TEST(RestartFileTest, TruncatedPayloadIsRefused) {
  const std::string bytes = EncodeRestartFile(MakeFile());
  const std::size_t payload = bytes.size() - kRestartHeaderSize;
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes.substr(0, bytes.size() - 5), &why));
  EXPECT_EQ(why, "is truncated: its header announces " + std::to_string(payload) +
                     " payload bytes, " + std::to_string(payload - 5) + " are present");
}

TEST(RestartFileTest, TrailingBytesAreRefused) {
  const std::string bytes = EncodeRestartFile(MakeFile()) + "x";
  const std::size_t payload = bytes.size() - kRestartHeaderSize;
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is corrupted: " + std::to_string(payload) + " bytes follow the header, " +
                     std::to_string(payload - 1) + " expected");
}

TEST(RestartFileTest, FlippedBitIsRefusedByTheChecksum) {
  std::string bytes = EncodeRestartFile(MakeFile());
  const std::uint32_t good = Crc32(std::string_view(bytes).substr(kRestartHeaderSize));
  bytes[bytes.size() - 10] ^= 0x10;  // inside the last record's tensions
  const std::uint32_t bad = Crc32(std::string_view(bytes).substr(kRestartHeaderSize));
  ASSERT_NE(good, bad);
  char expected[128];
  std::snprintf(expected, sizeof expected,
                "is corrupted: payload checksum 0x%08x does not match the stored 0x%08x", bad,
                good);
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, expected);
}

TEST(RestartFileTest, ForeignFileIsRefused) {
  std::string why;
  EXPECT_FALSE(DecodeRestartFile("BUOY RELAXATION DEMONSTRATION PROBLEM;\nPROB\n", &why));
  EXPECT_EQ(why, "is not a seadyn restart file (bad magic number)");
}

TEST(RestartFileTest, OtherVersionIsRefused) {
  std::string bytes = EncodeRestartFile(MakeFile());
  bytes[8] = 3;
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "has format version 3; this seadyn reads version 2");
  // Version 1 files (before the DYN additions) are refused with advice.
  bytes[8] = 1;
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why,
            "has format version 1 (an older seadyn's); this seadyn reads version 2: run the "
            "saving deck again");
}

TEST(RestartFileTest, InconsistentPayloadIsRefusedEvenWithAGoodChecksum) {
  RestartFile f = MakeFile();
  f.records.resize(1);
  std::string bytes = EncodeRestartFile(f);
  // The fixity codes of record 1 sit after the 9 positions and 9 velocities, 28 bytes before
  // the end of the element data (4 count + 2*8 lengths + 2*8 tensions + 2 active = 38 bytes).
  // Then 53 bytes of version 2: two empty array counts (8), the step control (44) and the
  // growth flag (1).
  const std::size_t fixity = bytes.size() - 38 - 53 - 9;
  ASSERT_EQ(bytes[fixity + 3], 1);  // component 4 is fixed (MakeState)
  bytes[fixity + 1] = 9;
  FixCrc(&bytes);
  std::string why;
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is malformed: record 1: fixity code 9 of component 2 is not 0-4");

  bytes = EncodeRestartFile(f);
  bytes[bytes.size() - 1 - 53] = 7;  // active flag of element 2 (53 bytes of version 2 follow)
  FixCrc(&bytes);
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is malformed: record 1: active flag 7 of element 2 is not 0 or 1");
  bytes = EncodeRestartFile(f);
  bytes[bytes.size() - 1] = 7;  // the grown-model flag
  FixCrc(&bytes);
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is malformed: record 1: grown-model flag 7 is not 0 or 1");

  bytes = EncodeRestartFile(f);
  bytes[kRestartHeaderSize] = 9;  // file code
  FixCrc(&bytes);
  EXPECT_FALSE(DecodeRestartFile(bytes, &why));
  EXPECT_EQ(why, "is malformed: file code 9 is not 1-4");
}

TEST(RestartFileTest, WriteAndReadFile) {
  const fs::path dir = fs::temp_directory_path() / "seadyn_restart_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / RestartFileName(1)).string();
  const RestartFile f = MakeFile();
  std::string why;
  ASSERT_TRUE(WriteRestartFile(path, f, &why)) << why;
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const auto g = ReadRestartFile(path, &why);
  ASSERT_TRUE(g) << why;
  ExpectSameState(f.records[1].state, g->records[1].state);

  // Truncate the file on disk: refused, naming the file.
  const auto size = fs::file_size(path);
  fs::resize_file(path, size - 1);
  EXPECT_FALSE(ReadRestartFile(path, &why));
  EXPECT_EQ(why, "restart file '" + path + "' is truncated: its header announces " +
                     std::to_string(size - kRestartHeaderSize) + " payload bytes, " +
                     std::to_string(size - kRestartHeaderSize - 1) + " are present");

  const std::string missing = (dir / "restart03.sdr").string();
  EXPECT_FALSE(ReadRestartFile(missing, &why));
  EXPECT_EQ(why, "restart file '" + missing + "' cannot be opened");

  EXPECT_FALSE(WriteRestartFile((dir / "no" / "such" / "dir.sdr").string(), f, &why));
  EXPECT_EQ(why, "cannot write '" + (dir / "no" / "such" / "dir.sdr").string() + ".tmp'");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seadyn::run
