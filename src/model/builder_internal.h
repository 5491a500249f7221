#pragma once
/// \file
/// The model builder's internals (builder.cc, builder_nodes.cc, builder_bodies.cc,
/// builder_elements.cc): the Builder class and the helpers its phases share. Not installed.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/problem_records.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/ship_loads.h"
#include "seadyn/model/builder.h"
#include "seadyn/model/model.h"

namespace seadyn::model::builder_internal {

using deck::DataSet;
using deck::RawRecord;
using deck::RecordRef;

std::string Num(long long v);
/// "n singular" or "n plural"
std::string Plural(long long n, const char* singular, const char* plural);
/// For two nodes whose distance is not a finite number (a coordinate difference above the
/// square root of the largest double, about 1.3E154): "nodes a and b are too far apart ...".
std::string TooFarApart(int a, int b);

/// Resolved constraint codes of a NODE record (section 6.14 note 2).
struct Codes {
  std::array<Constraint, 3> constraints{Constraint::kFree, Constraint::kFree, Constraint::kFree};
  NodeId master;
};

// Fortran DO-loop style range LBEG, LBEG+LINC, ... up to LEND. Returns false (nothing
// visited) when the increment runs away from LEND.
template <typename F>
bool ForRange(int first, int last, int increment, F&& visit) {
  if (increment == 0 || (static_cast<long long>(last) - first) * increment < 0) return false;
  if (increment > 0) {
    for (long long n = first; n <= last; n += increment) visit(static_cast<int>(n));
  } else {
    for (long long n = first; n >= last; n += increment) visit(static_cast<int>(n));
  }
  return true;
}

class Builder {
 public:
  Builder(const deck::ProblemDefinition& def, deck::Diagnostics* diags,
          const std::vector<deck::ShipLoadData>* ship_loads)
      : def_(def), diags_(diags), ship_loads_(ship_loads) {}

  std::optional<BuildResult> Build();

 private:
  // --- diagnostics ----------------------------------------------------------------------
  template <typename R>
  void Err(const R& rec, std::string_view keyword, int word, std::string_view name,
           const std::string& what) {
    deck::WordError(diags_, rec.raw, deck::RecordLabel(keyword, rec.ordinal), word, name, what);
    failed_ = true;
  }
  template <typename R>
  void RecordErr(const R& rec, std::string_view keyword, const std::string& what) {
    diags_->Error(rec.raw.pos, deck::RecordLabel(keyword, rec.ordinal) + ": " + what);
    failed_ = true;
  }
  template <typename R>
  void Warn(const R& rec, std::string_view keyword, int word, std::string_view name,
            const std::string& what) {
    diags_->Warning(deck::WordPos(rec.raw, word), deck::RecordLabel(keyword, rec.ordinal) +
                                                      ", word " + Num(word) + " (" +
                                                      std::string(name) + "): " + what);
  }
  void ProbErr(int word, std::string_view name, const std::string& what) {
    deck::WordError(diags_, def_.prob.raw, "PROB record", word, name, what);
    failed_ = true;
  }
  // An error about a node, at the record that (last) defined it: for constraint problems the
  // word that gave the codes (NODE NODFIX, NODE KSKP for generated nodes, LINE NBC).
  void NodeErr(int index, const std::string& what);

  std::string NodeOutOfRange(int n) const {
    return deck::NotDeclared("node " + Num(n), nn_, "node");
  }
  std::string ElementOutOfRange(int e) const {
    return deck::NotDeclared("element " + Num(e), ne_, "element");
  }

  // --- phases ---------------------------------------------------------------------------
  bool Flags();
  void CheckOrder();
  void Fluids();
  bool FluidIndex(int medium, int* index, std::string* why) const;
  void Materials();
  void Bodies();
  void Limits();
  void Libraries();
  void Nodes();
  void NodeRecord(int index, int previous);
  void NodeLine(int index, int previous);
  void LineRecord(int index, int order_pos);
  /// The nodes a LINE record generates: nfirst, nfirst + KSKP, ..., with `codes`, between
  /// p0 (node NOLD) and p1 (node I).
  struct LineGeneration {
    long long nfirst = 0;
    Codes codes;
    Eigen::Vector3d p0, p1;
    RecordRef ref;
  };
  /// NOLD and I of a LINE record are defined (reports them otherwise).
  bool LineEndsDefined(const deck::LineRecord& rec);
  void StraightLine(const deck::LineRecord& rec, const LineGeneration& gen);
  /// The catenary of a LINE record `number` (NCAT != 0). False, with an error, when it cannot
  /// be generated.
  bool CatenaryLine(const deck::LineRecord& rec, int index, int order_pos, int number,
                    const LineGeneration& gen);
  /// GCATW, GCATH and LIMCAT of a catenary LINE record; sets `limit_index` (-1 for none).
  bool CatenaryParameters(const deck::LineRecord& rec, int* limit_index);
  bool ResolveCodes(const deck::NodeRecord& rec, bool report, Codes* out);
  void Define(int number, const Eigen::Vector3d& p, const Codes& codes, NodeOrigin origin,
              RecordRef record);
  void Cover(long long first, long long increment, int count);
  void CheckNodesDefined();
  void Ships();
  /// The SHIP record's position node can carry a ship (reports it otherwise).
  bool ShipNode(const deck::ShipRecord& rec);
  void CheckShipLoadSource(const deck::ShipRecord& rec, int ship_number);
  void CheckShipDimensions(const deck::ShipRecord& rec);
  /// The water depth of ship `s` (WDEPTH, or ten drafts) and the depth correction's check.
  void ShipLoadTable(const deck::ShipRecord& r, Ship* s);
  void ShipWaterDepth(const deck::ShipRecord& rec, Ship* s);
  void Slaves();
  void BodyLocations();
  void RigidBodies();
  void AngleNodes();
  void LimitLocations();
  void Elements();
  bool ElementFromRecord(const deck::ElemRecord& rec, int record_index, Element* out);
  bool CheckAttachment(const deck::ElemRecord& rec, int word, const char* name, int node);
  void Tensions();
  void InitialState();
  void StrumStrings();

  const deck::ProblemDefinition& def_;
  deck::Diagnostics* diags_;
  const std::vector<deck::ShipLoadData>* ship_loads_;
  bool failed_ = false;

  Model model_;
  int nn_ = 0;
  int ne_ = 0;
  // Per node: kUndefined, kDefined (by a NODE or LINE record) or kCovered (a generation
  // that would have defined it failed, with an error).
  enum : char { kUndefined = 0, kDefined = 1, kCovered = 2 };
  std::vector<char> defined_;
  bool generation_failed_ = false;
  std::vector<char> degrees_;  // per node: its last defining NODE record said DEGREE
  bool nodes_complete_ = false;
  // Per LINE catenary (number - 1): the built catenary (empty when it failed) and its
  // position in def_.order.
  std::vector<std::optional<LineCatenary>> catenaries_;
  std::vector<int> catenary_order_;
  std::vector<int> tens_order_;   // per TENS record: its position in def_.order
  std::vector<int> slave_count_;  // per node: number of slaves naming it as master
  std::vector<int> first_slave_;  // per node: index of its lowest-numbered slave, or -1
  std::vector<int> ship_at_;      // per node: index into model_.ships, or -1
  std::vector<int> buoy_at_;      // per node: index into model_.body_locations of its buoy
  std::vector<int> tens_record_;  // per element: TENS record that set its tension, or -1
};

}  // namespace seadyn::model::builder_internal
