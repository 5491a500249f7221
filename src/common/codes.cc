#include "seadyn/common/codes.h"

namespace seadyn::common {

std::string_view Keyword(SaoType type) {
  static constexpr std::string_view kKeys[] = {"DEAD", "LIVE", "TSSS", "DYN",
                                               "FREQ", "MODE", "CHEK"};
  return kKeys[static_cast<int>(type)];
}

std::string_view Keyword(SolutionMethod method) {
  static constexpr std::string_view kKeys[] = {"MNR", "SLI", "RFB", "VRS", "VRR", "DIM"};
  return kKeys[static_cast<int>(method)];
}

SolutionMethod DefaultMethod(SaoType type) {
  return type == SaoType::kDyn ? SolutionMethod::kDim : SolutionMethod::kMnr;
}

bool IsTimeDomain(SaoType type) { return type == SaoType::kDyn || type == SaoType::kTsss; }

}  // namespace seadyn::common
