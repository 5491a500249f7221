#pragma once
/// \file
/// The outcome of one solver run (every static and dynamic method): a status, the messages
/// in the manual's section 10.3 words, the iteration count and the last residual norm.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace seadyn::solve {

/// converged: an iterative method met its error bounds (MNR, VRR, VRS); completed: a method
/// without a convergence test ran every step (SLI, RFB); failed: the run was aborted (the
/// messages say why; the state returned is the last good one).
enum class SolveStatus { kConverged, kCompleted, kFailed };

/// "converged", "completed", "failed" (the results.json words).
std::string_view ToString(SolveStatus status);

struct Summary {
  SolveStatus status = SolveStatus::kFailed;
  /// Diagnostics in the manual's section 10.3 words with the numbers they name, in the order
  /// they occurred, e.g. "STEP SIZE REDUCED TO 0.05 ON INCREMENT 3", "DIVERGENCE ON STEP 3 AT
  /// 0.25". Also the "not supported yet" and input-consistency errors of the setup.
  std::vector<std::string> messages;
  int iterations = 0;     ///< total iterations (linear solves for SLI and RFB)
  double residual = 0.0;  ///< last residual norm RNORM (SOLU RERR's form), 0 when not computed

  bool failed() const { return status == SolveStatus::kFailed; }
};

/// Receives a solver's setup errors that no record names (a start state that does not fit the
/// model, an elastic seabed node without a contact area, a user model that is missing), e.g.
/// to report them with the deck's diagnostics. May be empty.
using SetupErrorSink = std::function<void(const std::string&)>;

/// Collects setup errors into a Summary's messages and, when it is set, a SetupErrorSink.
class SetupErrors {
 public:
  SetupErrors(const SetupErrorSink* sink, std::vector<std::string>* messages)
      : sink_(sink), messages_(messages) {}
  void Add(const std::string& text) {
    if (sink_ != nullptr && *sink_) (*sink_)(text);
    if (messages_ != nullptr) messages_->push_back(text);
    ++count_;
  }
  bool any() const { return count_ > 0; }

 private:
  const SetupErrorSink* sink_;
  std::vector<std::string>* messages_;
  int count_ = 0;
};

}  // namespace seadyn::solve
