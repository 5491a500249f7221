#pragma once
/// \file
/// The session: runs the problems of a checked deck and their subanalysis (SAO) sequences in
/// order (User's Manual sections 4, 6.2, 7.0, 7.5 and figure 4-1), with SAVE and REST.
///
/// Per problem:
///  - PROB: the model and its initial State from the builder (check.h).
///  - REST: the model and the State of a restart record (restart_file.h): from a file written
///    earlier in this run (table 8-6: a DEAD of problem 1 saves file 01, problem 2 restarts from
///    it) or, when no earlier problem of this run saves that file, from `restart_dir`
///    (default: the output directory). NTAPE picks the file (1 DEAD, 2 LIVE/TSSS, 3 DYN,
///    4 alternate), NFILE the record (default the last one written). IDCHK = 1 compares the
///    first 10 characters of the file's label (the page heading of the problem that rewound
///    it) with CHKWRD, blank-padded and ignoring case (the reader upper-cases unquoted words):
///    "TAPE LABEL 'X' DOES NOT AGREE WITH 'Y'". TYPE DEAD or LIVE continues the saved SAO
///    (the saving SAO's records, with NIPR and IBG replaced when given and IRST replacing its
///    SAVE when nonzero) from the saved state, then runs the problem's own SAOs; TYPE NEW only
///    takes the state. TYPE and the saved SAO's kind must agree (DEAD with DEAD, LIVE with
///    LIVE or TSSS, DYN with DYN): "INCONSISTENT ANALYSIS REQUEST ON RESTART".
///  - Then each SAO in order. The State flows from one SAO to the next (positions, tensions,
///    fixity: FIX/FREE persist in State::fixity; MOVE codes are restored at the end of their
///    SAO by the solver). KEEP is the reader's (it copies the preceding SAO's records).
///    Each SAO runs through its analysis (analysis/analysis.h: MakeAnalysis of its type):
///    DEAD and LIVE the static solver, DYN solve::SolveDynamic (frames with state.time = t),
///    TSSS solve::SolveTsss (likewise), MODE analysis::SolveModes (the State's fixity changes
///    of its FIX/FREE persist; a mode-shape file for MSOL MODEI2 < 0 is written as
///    `modes.txt`, the second such MODE of the run as `modes_2.txt`, ..., in the output
///    directory) and CHEK analysis::RunChecks (the State is unchanged). A DYN or TSSS whose
///    payout grew the model (TimeDomainDetail::grown_model) leaves that model to the later SAOs
///    of the problem (AnalysisResult::model). FREQ, which has no analysis, fails with "not
///    supported yet". So do, naming the record (the analyses' checks), SURF,
///    WIND, SHIP records in a DEAD, LIVE, TSSS or DYN, heading sweeps (STEP words 4-5) and
///    strumming (a STRU data set with a LIVE whose CEPS, SOLU word 10, is not 0).
///  - REST TYPE LIVE of a record saved by a TSSS continues that TSSS at the record's time
///    (solve::StaticContext::continuation), with the REST words as for DYN.
///  - REST TYPE DYN continues the saved DYN from its restart record as a continuation
///    (solve::DynamicContext::continuation: the saved time, accelerations and step control),
///    with the REST record's NIPR, IBG, DTT, TMAX, GAMNEW, BETNEW, ALPNEW, DTOUT and DTRSRT
///    replacing the saved SAO's (TIME words 2, 3, 8, 7, 6; OUTP words 2, 3, 4; SAVE word 3)
///    when nonzero. A continued DEAD or LIVE resumes at the record's load factor
///    (solve::StaticContext::start_load_factor = state.time when 0 < state.time < 1).
///  - SAVE (7.1.12): IRST −n rewinds the SAO's file (01 DEAD, 02 LIVE, 03 DYN) and saves every
///    n-th output record, n ≥ 1 extends it. A DYN saves its restart points
///    (solve::DynamicResult::restart_points: DTRSRT, or every n-th output record; always the
///    end) and a model grown by payout with each of them. The output records of an SAO are its
///    frames after the start (the start frame is the previous SAO's end); record k (1-based) is
///    saved when k is a multiple of n, and the SAO's final state is always saved (so that a REST
///    with NFILE absent continues from the end of the SAO). A failed SAO saves nothing. Extending a
///    file not written in this run first reads it from `restart_dir` (or the output directory) when
///    it is there. Files are written to `output_dir` after each save.
///
/// Failures (section 10.0 codes): a failed SAO is an (N) error: "abort the analysis case and
/// seek a new problem definition": the problem's remaining SAOs are not run (each listed,
/// skipped, with a message) and the next problem (after NEW) runs. A restart that cannot be
/// made (no file, a bad file, no such record, the label check, an inconsistent TYPE) is (F),
/// fatal: the run stops; the later problems are listed as not run. A non-finite value in a
/// result fails its SAO (it is never written).
///
/// Progress: one line per SAO on `progress` (stderr in the CLI) unless it is null, and for a
/// DYN the progress of the time stepping in `progress_style` (progress.h).

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "seadyn/analysis/analysis.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/run/check.h"
#include "seadyn/run/progress.h"
#include "seadyn/solve/dynamics.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"
#include "seadyn/solve/summary.h"

namespace seadyn::run {

using AnalysisStatus = solve::SolveStatus;

/// One output record (analysis.h).
using Frame = analysis::Frame;

/// One subanalysis as run (or not run): the analysis's summary (type, method, status,
/// messages, iterations, residual), the session's bookkeeping, and what is particular to the
/// analysis type (`detail`, read through the typed accessors).
struct AnalysisResult : analysis::AnalysisSummary {
  /// 0-based index of the SAO in its problem; −1 for the SAO continued by a REST record.
  int sao_index = 0;
  deck::SourcePos pos;     ///< the SAO flag record (the REST record for a continued SAO)
  bool restarted = false;  ///< continued from a restart record (REST TYPE DEAD or LIVE)
  bool skipped = false;    ///< not run (an earlier SAO of the problem failed); status failed
  /// The State the SAO started from (displacements in the report are from these positions).
  model::State start;
  /// Output records: start, each output interval, end (the last is the final state); empty
  /// for MODE and CHEK.
  std::vector<Frame> frames;
  /// Restart records written by this SAO's SAVE: file code and record numbers.
  int saved_file = 0;
  std::vector<int> saved_records;
  /// The model the frames belong to when it is not the problem's (a DYN whose payout grew
  /// it, and the SAOs after it); null: ProblemResult::model.
  std::shared_ptr<const model::Model> model;
  /// DYN, TSSS: TimeDomainDetail (its restart_points and grown_model taken by the session);
  /// MODE, CHEK: their detail when they did not fail; none otherwise.
  analysis::AnalysisDetail detail;

  /// The detail of the type, or null.
  const analysis::TimeDomainDetail* time_domain() const {
    return std::get_if<analysis::TimeDomainDetail>(&detail);
  }
  const analysis::ModeDetail* mode() const { return std::get_if<analysis::ModeDetail>(&detail); }
  const analysis::CheckDetail* check() const { return std::get_if<analysis::CheckDetail>(&detail); }
};

/// One problem of the run.
struct ProblemResult {
  int index = 0;         ///< into deck.problems
  std::string title;     ///< the page heading
  bool restart = false;  ///< a REST problem
  /// The model (null when it could not be built or restored).
  std::shared_ptr<const model::Model> model;
  /// Problem-level messages: where a restart came from, why a problem was not run.
  std::vector<std::string> messages;
  /// For a REST problem: "restart file 01 record 1 (out/restart01.sdr)".
  std::string restart_from;
  std::vector<AnalysisResult> analyses;
  bool run = true;      ///< false when the run stopped (fatal error) before this problem
  bool failed = false;  ///< a fatal restart error, an unrun problem or a failed analysis
};

struct RunResult {
  std::string title;  ///< the page heading of the first problem
  std::vector<ProblemResult> problems;
  bool fatal = false;  ///< an (F) error stopped the run

  /// True when any analysis failed or any problem could not be run.
  bool failed() const;
};

/// The static solver the session calls (solve::SolveStatic; tests pass a stub).
using StaticSolver = analysis::StaticSolver;

struct SessionOptions {
  std::string deck_file;    ///< the deck's file name (messages; stored in restart files)
  std::string deck_text;    ///< the deck's text (stored in restart files to rebuild the model)
  std::string output_dir;   ///< restart files go here; empty: SAVE keeps them in memory only
  std::string restart_dir;  ///< REST reads files of earlier runs here; empty: output_dir
  std::ostream* progress = nullptr;  ///< a line per SAO; null: quiet
  /// How a DYN's time stepping is shown on `progress` (a bar on a terminal, lines otherwise).
  ProgressStyle progress_style = ProgressStyle::kLines;
  /// Wall-clock seconds for the progress reports (empty: the steady clock); for tests.
  std::function<double()> clock;
  StaticSolver solve_static;  ///< empty: solve::SolveStatic
  /// Input-consistency errors found while running (a LOAD node that does not exist, ...) go
  /// here as deck diagnostics; may be null.
  deck::Diagnostics* diags = nullptr;
};

/// Runs every problem of `checked` (which must have no errors: diags of CheckDeck clean).
RunResult RunSession(const CheckedDeck& checked, const SessionOptions& options);

/// Marks `a` failed with a message naming the first non-finite value of its frames (node
/// position or velocity, element tension or unstretched length, reaction), e.g.
/// "NON-FINITE RESULT: node 3 position Y is nan in output record 2 (load factor 0.5)", and
/// drops the frames from that one on. Returns true when it found one.
bool FailOnNonFinite(AnalysisResult* a);

}  // namespace seadyn::run
