#include "seadyn/common/demand.h"

#include <cstdio>
#include <cstdlib>

namespace seadyn::common {

void DemandFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "seadyn: internal error: `%s` failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace seadyn::common
