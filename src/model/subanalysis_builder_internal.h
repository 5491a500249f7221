#pragma once
// The subanalysis builder's reader, shared by subanalysis_builder.cc and
// subanalysis_builder_payout.cc (not installed).

#include <string>
#include <vector>

#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/model/subanalysis_builder.h"

namespace seadyn::model::subanalysis_internal {

inline std::string Num(int n) { return std::to_string(n); }
inline std::size_t U(int i) { return static_cast<std::size_t>(i); }

/// Reads one SAO's records into a Subanalysis (BuildSubanalysis), reporting every error at its
/// record and word.
class SubanalysisReader {
 public:
  SubanalysisReader(const Model& model, const deck::Sao& sao, const State& start,
                    const SubanalysisContext& context, Subanalysis* out,
                    std::vector<std::string>* messages);

  /// The steps in the order the solvers checked them; false at the first step with errors.
  bool Build();

 private:
  // Options (no errors: the reader checked their words).
  void ReadOptions();
  void ReadSolution();
  void ReadTime();
  void ReadChecks();
  // DYN: IMPA, INIT, SBUO.
  void ReadImpacts();
  void ReadInitialVelocities();
  void ReadSurfaceMotions();
  // The force model's records.
  void CheckStrumming();
  void ReadFixity();
  void ReadMotions();
  void ReadLoads();
  void ReadLoadVariation();
  void ReadFlow();
  // PAYO (subanalysis_builder_payout.cc).
  void ReadPayoutEnds();
  /// The index of TFUN `number` named at `word` of `raw`, or −1 with an error when it is not
  /// defined or cannot be evaluated.
  int TimeFunction(int number, const deck::RawRecord& raw, const std::string& label, int word,
                   const char* name);
  /// "node N is not defined (PROB declares NN nodes)".
  std::string UndefinedNode(int node) const;

  const Model& model_;
  const deck::Sao& sao_;
  const State& start_;
  const SubanalysisContext& context_;
  const physics::UserModels* user_models_;
  Subanalysis& sub_;
  deck::SetupErrors errors_;
  const int nn_, ne_;
};

}  // namespace seadyn::model::subanalysis_internal
