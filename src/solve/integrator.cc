#include "seadyn/solve/integrator.h"

namespace seadyn::solve {

std::unique_ptr<Integrator> MakeIntegrator(DynamicMethod method) {
  switch (method) {
    case DynamicMethod::kDim:
      return MakeDimIntegrator();
    case DynamicMethod::kNewmarkRfb:
      return MakeNewmarkRfbIntegrator();
    case DynamicMethod::kNewmarkIterated:
      return MakeNewmarkIteratedIntegrator();
  }
  return MakeDimIntegrator();
}

}  // namespace seadyn::solve
