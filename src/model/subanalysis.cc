#include "seadyn/model/subanalysis.h"

#include <string>

namespace seadyn::model {

const char* SaoKeyword(SaoType type) {
  switch (type) {
    case SaoType::kDead:
      return "DEAD";
    case SaoType::kLive:
      return "LIVE";
    case SaoType::kTsss:
      return "TSSS";
    case SaoType::kDyn:
      return "DYN";
    case SaoType::kFreq:
      return "FREQ";
    case SaoType::kMode:
      return "MODE";
    case SaoType::kChek:
      return "CHEK";
  }
  return "DEAD";
}

const char* MethodKeyword(SolutionMethod method) {
  switch (method) {
    case SolutionMethod::kMnr:
      return "MNR";
    case SolutionMethod::kSli:
      return "SLI";
    case SolutionMethod::kRfb:
      return "RFB";
    case SolutionMethod::kVrs:
      return "VRS";
    case SolutionMethod::kVrr:
      return "VRR";
    case SolutionMethod::kDim:
      return "DIM";
  }
  return "MNR";
}

Subanalysis EmptySubanalysis(SaoType type) {
  Subanalysis s;
  s.type = type;
  s.method = type == SaoType::kDyn ? SolutionMethod::kDim : SolutionMethod::kMnr;
  s.label = std::string(SaoKeyword(type)) + " subanalysis";
  if (type == SaoType::kDead) {
    s.variation.gravity = Ramp::kUp;
  } else {
    s.variation.gravity = Ramp::kHold;
  }
  return s;
}

}  // namespace seadyn::model
