#include "seadyn/model/subanalysis.h"

#include <string>

namespace seadyn::model {

Subanalysis EmptySubanalysis(SaoType type) {
  Subanalysis s;
  s.type = type;
  s.method = common::DefaultMethod(type);
  s.label = std::string(common::Keyword(type)) + " subanalysis";
  if (type == SaoType::kDead) {
    s.variation.gravity = Ramp::kUp;
  } else {
    s.variation.gravity = Ramp::kHold;
  }
  return s;
}

}  // namespace seadyn::model
