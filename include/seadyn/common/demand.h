#pragma once
/// \file
/// SEADYN_DEMAND(condition): an invariant of the code itself. When it does not hold, the
/// program prints the condition, file and line to stderr and aborts, in every build type.
/// For programmer errors only: bad input and numerical failure are reported (diagnostics, a
/// failed Summary), never demanded.

namespace seadyn::common {

/// Prints "seadyn: internal error: `condition` failed at file:line" and aborts.
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line);

}  // namespace seadyn::common

#define SEADYN_DEMAND(condition)                                      \
  do {                                                                \
    if (!(condition)) {                                               \
      ::seadyn::common::DemandFailed(#condition, __FILE__, __LINE__); \
    }                                                                 \
  } while (false)
