#include "seadyn/run/session.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <utility>
#include <variant>

#include "seadyn/common/format.h"
#include "seadyn/run/restart_file.h"

namespace seadyn::run {

namespace {

std::string Code2(int code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d", code);
  return buf;
}

std::string Line(const deck::RawRecord& raw) { return "line " + std::to_string(raw.pos.line); }

std::optional<deck::SolutionMethod> MethodOf(const deck::Sao& sao) {
  if (sao.type == deck::SaoType::kMode || sao.type == deck::SaoType::kChek) return std::nullopt;
  return sao.method;
}

/// The first 10 characters of `s`, blank-padded, upper-cased (the IDCHK comparison).
std::string Label10(std::string s) {
  s.resize(std::min<std::size_t>(s.size(), 10));
  s.resize(10, ' ');
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string TrimRight(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// Where the model of a problem, or an SAO, comes from: a deck (its file name and text) and
/// the problem (and SAO) index in it. Stored in restart records.
struct Origin {
  std::string file;
  std::string text;
  int problem = 0;
  int sao = 0;
};

/// Why a restart could not be made: an (F) error of section 10.
struct Fatal {
  std::string message;
};

/// A time-domain analysis's progress on the session's reporter.
class ReporterObserver : public analysis::ProgressObserver {
 public:
  explicit ReporterObserver(ProgressReporter* reporter) : reporter_(reporter) {}
  void Begin(const std::string& label, double start, double end) override {
    reporter_->Begin(label, start, end);
  }
  bool Update(double time, double end) override { return reporter_->Update(time, end); }
  void End(double time) override { reporter_->End(time); }

 private:
  ProgressReporter* reporter_;
};

class Session {
 public:
  Session(const CheckedDeck& checked, const SessionOptions& options)
      : checked_(checked), options_(options) {
    if (!options_.solve_static) options_.solve_static = solve::SolveStatic;
  }

  RunResult Run();

 private:
  /// A deck a model or an SAO comes from: this run's, or one stored in a restart file.
  const CheckedDeck* ResolveDeck(const StoredDeck& stored, std::string* why);
  std::shared_ptr<const model::Model> ModelOf(const CheckedDeck* deck, int problem);

  void RunProblem(std::size_t index, ProblemResult* out);
  /// The REST problem's model, state and continued SAO (for TYPE DEAD/LIVE/DYN). Throws
  /// nothing: returns false with `fatal` set.
  bool Restore(const deck::Problem& p, std::size_t index, ProblemResult* out, model::State* state,
               std::optional<deck::Sao>* continued, Origin* model_origin, Origin* sao_origin,
               Fatal* fatal);
  /// The REST record's restart file and record number (1-based), checked (the label, the
  /// TYPE against the saved SAO).
  bool FindRecord(const deck::RestartRecord& rr, std::size_t index, RestartFile** file, int* record,
                  Fatal* fatal);
  /// out->model: the model of `rec`, rebuilt from its deck and grown as it was saved.
  bool RestoreModel(const deck::RestartRecord& rr, const RestartFile& file, const SavedState& rec,
                    const std::string& rec_name, ProblemResult* out, Fatal* fatal);
  RestartFile* LoadTape(int code, std::size_t index, std::string* why);
  std::string RestartDir() const {
    return options_.restart_dir.empty() ? options_.output_dir : options_.restart_dir;
  }

  /// Runs one SAO from `*state` (updated on success) on `*current` (replaced by the grown
  /// model when a DYN's payout grew it).
  AnalysisResult RunSao(std::shared_ptr<const model::Model>* current,
                        const deck::ProblemDefinition* definition, const deck::Sao& sao,
                        int sao_index, bool continued, const std::string& title,
                        const Origin& model_origin, const Origin& sao_origin, model::State* state);
  /// The context of the analysis of an SAO (`continued`: the SAO the REST record continues).
  analysis::AnalysisContext ContextFor(const deck::ProblemDefinition* definition, bool continued);
  /// The growth to store with a state of `model` (its node and element lists when it is not
  /// the model rebuilt from the deck).
  std::optional<SavedState::Growth> GrowthOf(const model::Model* model) const;
  /// Saves the SAO's restart records: `points` (a DYN's restart points, each with the growth
  /// of the model whose sizes it has: `before` or `after` the SAO), or every n-th frame.
  void Save(const deck::Sao& sao, const std::string& title, const Origin& model_origin,
            const Origin& sao_origin, const std::vector<model::State>* points,
            const model::Model* before, const model::Model* after, AnalysisResult* a);
  void Progress(std::size_t problem, const AnalysisResult& a, std::size_t number) const;

  const CheckedDeck& checked_;
  SessionOptions options_;
  std::map<int, RestartFile> tapes_;  ///< restart files written or read in this run, by code
  /// Where each of tapes_ comes from: "written by problem 1 of this run" or its path.
  std::map<int, std::string> tape_origin_;
  std::size_t current_problem_ = 0;
  std::map<std::string, std::unique_ptr<CheckedDeck>> stored_decks_;  ///< by text
  std::map<std::pair<const CheckedDeck*, int>, std::shared_ptr<const model::Model>> models_;
  /// The current problem's model as rebuilt from its deck (a grown model differs from it).
  const model::Model* base_model_ = nullptr;
  /// The REST record whose saved SAO is being continued (null otherwise).
  const deck::RestartRecord* continued_rest_ = nullptr;
  /// The type of the previous SAO of the current problem (CHEK's CONF/FREQ rule).
  std::optional<deck::SaoType> previous_type_;
  int mode_files_ = 0;  ///< mode-shape files written so far
};

RunResult Session::Run() {
  RunResult result;
  const auto& problems = checked_.deck.problems;
  if (!problems.empty()) result.title = problems.front().heading();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    ProblemResult pr;
    pr.index = static_cast<int>(i);
    pr.title = problems[i].heading();
    pr.restart = problems[i].is_restart();
    if (result.fatal) {
      pr.run = false;
      pr.failed = true;
      pr.messages.push_back(
          "not run: the run was stopped by a fatal error (section 10.0, code F) in an earlier "
          "problem");
    } else {
      RunProblem(i, &pr);
      if (!pr.run) result.fatal = true;
    }
    result.problems.push_back(std::move(pr));
  }
  return result;
}

const CheckedDeck* Session::ResolveDeck(const StoredDeck& stored, std::string* why) {
  if (stored.text == options_.deck_text) return &checked_;
  auto it = stored_decks_.find(stored.text);
  if (it == stored_decks_.end()) {
    deck::Diagnostics diags(stored.file);
    auto deck = std::make_unique<CheckedDeck>(CheckDeck(stored.text, &diags));
    if (diags.has_errors()) {
      for (const deck::Diagnostic& d : diags.all()) {
        if (d.severity == deck::Severity::kError) {
          *why = "the deck '" + stored.file + "' stored in it no longer reads: " + diags.Format(d);
          break;
        }
      }
      return nullptr;
    }
    it = stored_decks_.emplace(stored.text, std::move(deck)).first;
  }
  return it->second.get();
}

std::shared_ptr<const model::Model> Session::ModelOf(const CheckedDeck* deck, int problem) {
  if (problem < 0 || static_cast<std::size_t>(problem) >= deck->builds.size() ||
      !deck->builds[static_cast<std::size_t>(problem)]) {
    return nullptr;
  }
  auto& slot = models_[{deck, problem}];
  if (!slot) {
    slot = std::make_shared<const model::Model>(
        deck->builds[static_cast<std::size_t>(problem)]->model);
  }
  return slot;
}

RestartFile* Session::LoadTape(int code, std::size_t index, std::string* why) {
  auto it = tapes_.find(code);
  if (it != tapes_.end()) return &it->second;
  const int source = index < checked_.restart_source.size() ? checked_.restart_source[index] : -1;
  if (source >= 0) {
    // An earlier problem of this run saves this file: only its file will do (an old file of
    // an earlier run in the directory must not be picked up instead).
    *why = "restart file " + Code2(code) + " was not written in this run: problem " +
           std::to_string(source + 1) + ", which saves it, did not reach its SAVE";
    return nullptr;
  }
  const std::string dir = RestartDir();
  if (dir.empty()) {
    *why = "restart file " + Code2(code) +
           " is not written in this run and no restart directory is given";
    return nullptr;
  }
  const std::string path = (std::filesystem::path(dir) / RestartFileName(code)).string();
  auto file = ReadRestartFile(path, why);
  if (!file) return nullptr;
  if (file->code != code) {
    // An alternate file (code 4) is usually a copy of another: accept any code for it.
    if (code != 4) {
      *why = "restart file '" + path + "' holds file " + Code2(file->code) + ", not " + Code2(code);
      return nullptr;
    }
  }
  tape_origin_[code] = path;
  return &tapes_.emplace(code, std::move(*file)).first->second;
}

/// "REST record (line 30): ", the start of its messages.
std::string Where(const deck::RestartRecord& rr) { return "REST record (" + Line(rr.raw) + "): "; }

/// The REST record's words that replace the continued SAO's: NIPR and IBG (OUTP), IRST
/// (SAVE) and, for DYN and TSSS, DTT, TMAX, GAMNEW, BETNEW, ALPNEW (TIME), DTOUT (OUTP) and
/// DTRSRT (SAVE) when nonzero; a message for each of the latter given to a static SAO.
void ApplyRestWords(const deck::RestartRecord& rr, deck::Sao* sao_out,
                    std::vector<std::string>* messages) {
  const std::string where = Where(rr);
  deck::Sao& sao = *sao_out;
  sao.pos = rr.raw.pos;
  // Records made here carry the REST record, so that messages about them point at it.
  if (rr.print_steps > 0 || rr.debug != 0) {
    if (!sao.outp) {
      sao.outp = deck::OutpRecord{};
      sao.outp->raw = rr.raw;
    }
    if (rr.print_steps > 0) sao.outp->print_steps = rr.print_steps;
    if (rr.debug != 0) sao.outp->debug = rr.debug;
  }
  if (rr.save_flag != 0) {
    deck::SaveRecord save;
    save.raw = rr.raw;
    save.mode = rr.save_flag < 0 ? deck::SaveMode::kRewind : deck::SaveMode::kExtend;
    save.every = std::abs(rr.save_flag);
    if (sao.save) {  // the saved SAO's DTRSRT and NIXPRN stay
      save.interval = sao.save->interval;
      save.suppress_extra_output = sao.save->suppress_extra_output;
    }
    sao.save = save;
  }
  if (deck::IsTimeDomain(sao.type)) {
    // REST words 8-14 replace the saved SAO's TIME, OUTP and SAVE words when nonzero.
    if (sao.time) {
      if (rr.time_step != 0.0) {
        sao.time->dt.estimate = rr.time_step < 0.0;  // DTT = -A: the estimate times A
        sao.time->dt.value = std::abs(rr.time_step);
      }
      if (rr.max_time != 0.0) sao.time->tmax = rr.max_time;
      if (rr.gamma != 0.0) sao.time->gamma = rr.gamma;
      if (rr.beta != 0.0) sao.time->beta = rr.beta;
      if (rr.alpha != 0.0) sao.time->alpha = rr.alpha;
    }
    if (rr.output_interval != 0.0) {
      if (!sao.outp) {
        sao.outp = deck::OutpRecord{};
        sao.outp->raw = rr.raw;
      }
      sao.outp->interval = rr.output_interval;
    }
    if (rr.restart_interval != 0.0) {
      if (!sao.save) {
        sao.save = deck::SaveRecord{};
        sao.save->raw = rr.raw;
        sao.save->mode = deck::SaveMode::kExtend;
      }
      sao.save->interval = rr.restart_interval;
    }
  } else {
    static constexpr const char* kNames[] = {"DTT",    "TMAX",  "GAMNEW", "BETNEW",
                                             "ALPNEW", "DTOUT", "DTRSRT"};
    const double values[] = {rr.time_step, rr.max_time,        rr.gamma,           rr.beta,
                             rr.alpha,     rr.output_interval, rr.restart_interval};
    for (int k = 0; k < 7; ++k) {
      if (values[k] != 0.0) {
        messages->push_back(where + "word " + std::to_string(k + 8) + " (" + kNames[k] +
                            ") is ignored: the continued " + std::string(deck::Keyword(sao.type)) +
                            " subanalysis has no time stepping");
      }
    }
  }
}

bool Session::FindRecord(const deck::RestartRecord& rr, std::size_t index, RestartFile** out_file,
                         int* record, Fatal* fatal) {
  const std::string where = Where(rr);
  std::string why;
  RestartFile* file = LoadTape(rr.tape, index, &why);
  if (file == nullptr) {
    fatal->message = where + why;
    return false;
  }
  const int count = static_cast<int>(file->records.size());
  if (count == 0) {
    fatal->message = where + "restart file " + Code2(rr.tape) + " holds no restart records";
    return false;
  }
  const int n = rr.file_record > 0 ? rr.file_record : count;
  if (n > count) {
    fatal->message = where + "word 3 (NFILE): restart file " + Code2(rr.tape) + " holds " +
                     std::to_string(count) + " restart record" + (count == 1 ? "" : "s") +
                     "; record " + std::to_string(n) + " was requested";
    return false;
  }
  if (rr.check_id && Label10(file->label) != Label10(rr.check_word)) {
    fatal->message = "TAPE LABEL '" + TrimRight(file->label.substr(0, 10)) +
                     "' DOES NOT AGREE WITH '" + rr.check_word + "' (" + where +
                     "words 5 and 15, IDCHK and CHKWRD, compare the first 10 characters of the "
                     "title saved on restart file " +
                     Code2(rr.tape) + ")";
    return false;
  }
  const SavedState& rec = file->records[static_cast<std::size_t>(n - 1)];
  const deck::SaoType saved = rec.type;
  bool consistent = true;
  switch (rr.type) {
    case deck::RestartType::kNew:
      break;
    case deck::RestartType::kDead:
      consistent = saved == deck::SaoType::kDead;
      break;
    case deck::RestartType::kLive:
      consistent = saved == deck::SaoType::kLive || saved == deck::SaoType::kTsss;
      break;
    case deck::RestartType::kDyn:
      consistent = saved == deck::SaoType::kDyn;
      break;
  }
  if (!consistent) {
    static constexpr const char* kTypes[] = {"NEW", "DEAD", "LIVE", "DYN"};
    fatal->message =
        "INCONSISTENT ANALYSIS REQUEST ON RESTART: " + where + "TYPE " +
        kTypes[static_cast<int>(rr.type)] + " continues a " +
        std::string(rr.type == deck::RestartType::kLive ? "LIVE or TSSS"
                                                        : kTypes[static_cast<int>(rr.type)]) +
        " subanalysis, but record " + std::to_string(n) + " of restart file " + Code2(rr.tape) +
        " was saved by a " + std::string(deck::Keyword(saved)) + " subanalysis";
    return false;
  }
  *out_file = file;
  *record = n;
  return true;
}

bool Session::RestoreModel(const deck::RestartRecord& rr, const RestartFile& file,
                           const SavedState& rec, const std::string& rec_name, ProblemResult* out,
                           Fatal* fatal) {
  const std::string where = Where(rr);
  std::string why;
  // The model: rebuilt from the deck stored in the file (or this run's, when it is that one).
  const CheckedDeck* model_deck =
      ResolveDeck(file.decks[static_cast<std::size_t>(rec.model_deck)], &why);
  if (model_deck == nullptr) {
    fatal->message = where + rec_name + ": " + why;
    return false;
  }
  out->model = ModelOf(model_deck, rec.model_problem);
  if (!out->model) {
    fatal->message = where + rec_name + ": problem " + std::to_string(rec.model_problem + 1) +
                     " of the deck stored in it does not build";
    return false;
  }
  base_model_ = out->model.get();
  if (rec.growth) {
    // The model as payout grew it: the rebuilt model with the saved node and element lists.
    auto grown = std::make_shared<model::Model>(*out->model);
    grown->nodes = rec.growth->nodes;
    grown->elements = rec.growth->elements;
    for (const model::Element& e : grown->elements) {
      if (e.material_index < 0 ||
          static_cast<std::size_t>(e.material_index) >= grown->materials.size() ||
          e.fluid_index < 0 ||
          (!grown->fluids.empty() &&
           static_cast<std::size_t>(e.fluid_index) >= grown->fluids.size())) {
        fatal->message = where + rec_name + ": its grown model's element " +
                         std::to_string(e.id.number) +
                         " names a material or fluid its deck does not define";
        return false;
      }
    }
    out->model = std::move(grown);
  }
  const model::Model& m = *out->model;
  if (rec.state.positions.size() != 3 * m.node_count() ||
      rec.state.unstretched_lengths.size() != m.element_count()) {
    fatal->message = where + rec_name + " holds a state of " +
                     std::to_string(rec.state.positions.size() / 3) + " nodes and " +
                     std::to_string(rec.state.unstretched_lengths.size()) +
                     " elements, but its model has " + std::to_string(m.node_count()) +
                     " nodes and " + std::to_string(m.element_count()) + " elements";
    return false;
  }
  return true;
}

bool Session::Restore(const deck::Problem& p, std::size_t index, ProblemResult* out,
                      model::State* state, std::optional<deck::Sao>* continued,
                      Origin* model_origin, Origin* sao_origin, Fatal* fatal) {
  const deck::RestartRecord& rr = *p.restart;
  const std::string where = Where(rr);
  RestartFile* file = nullptr;
  int n = 0;
  if (!FindRecord(rr, index, &file, &n, fatal)) return false;
  const SavedState& rec = file->records[static_cast<std::size_t>(n - 1)];
  const deck::SaoType saved = rec.type;
  const std::string rec_name = "record " + std::to_string(n) + " of restart file " + Code2(rr.tape);
  if (!RestoreModel(rr, *file, rec, rec_name, out, fatal)) return false;
  const StoredDeck& md = file->decks[static_cast<std::size_t>(rec.model_deck)];
  *model_origin = Origin{md.file, md.text, rec.model_problem, 0};
  *state = rec.state;
  out->restart_from = "restart file " + Code2(rr.tape) + " record " + std::to_string(n) + " (" +
                      tape_origin_[rr.tape] + "), saved by a " + std::string(deck::Keyword(saved)) +
                      " subanalysis at " + (deck::IsTimeDomain(saved) ? "time " : "load factor ") +
                      common::FormatG(rec.state.time);
  out->messages.push_back("restarted from " + out->restart_from);

  if (rr.type == deck::RestartType::kNew) {
    if (rr.save_flag != 0) {
      out->messages.push_back(where +
                              "word 4 (IRST) is ignored with TYPE NEW: give a SAVE "
                              "record in the subanalysis that should save");
    }
    return true;
  }
  // TYPE DEAD, LIVE, DYN: the saved SAO continues, with the REST record's new values.
  std::string why;
  const CheckedDeck* sao_deck =
      ResolveDeck(file->decks[static_cast<std::size_t>(rec.sao_deck)], &why);
  if (sao_deck == nullptr) {
    fatal->message = where + rec_name + ": " + why;
    return false;
  }
  const auto& sps = sao_deck->deck.problems;
  if (rec.sao_problem < 0 || static_cast<std::size_t>(rec.sao_problem) >= sps.size() ||
      rec.sao_index < 0 ||
      static_cast<std::size_t>(rec.sao_index) >=
          sps[static_cast<std::size_t>(rec.sao_problem)].saos.size()) {
    fatal->message = where + rec_name + ": its subanalysis is not in the deck stored with it";
    return false;
  }
  deck::Sao sao =
      sps[static_cast<std::size_t>(rec.sao_problem)].saos[static_cast<std::size_t>(rec.sao_index)];
  ApplyRestWords(rr, &sao, &out->messages);
  const StoredDeck& sd = file->decks[static_cast<std::size_t>(rec.sao_deck)];
  *sao_origin = Origin{sd.file, sd.text, rec.sao_problem, rec.sao_index};
  *continued = std::move(sao);
  return true;
}

void Session::RunProblem(std::size_t index, ProblemResult* out) {
  const deck::Problem& p = checked_.deck.problems[index];
  current_problem_ = index;
  model::State state;
  Origin model_origin{options_.deck_file, options_.deck_text, static_cast<int>(index), 0};
  const deck::ProblemDefinition* definition = nullptr;
  std::optional<deck::Sao> continued;
  Origin continued_origin;
  if (p.is_restart()) {
    Fatal fatal;
    if (!Restore(p, index, out, &state, &continued, &model_origin, &continued_origin, &fatal)) {
      out->run = false;
      out->failed = true;
      out->messages.push_back(fatal.message);
      out->messages.push_back("the run stops here (section 10.0, code F: fatal)");
      if (options_.progress != nullptr) {
        *options_.progress << "problem " << index + 1 << " (REST): failed: " << fatal.message
                           << "\n";
      }
      return;
    }
    // The problem definition of the model, for the "not supported yet" checks.
    std::string why;
    const CheckedDeck* md = ResolveDeck({model_origin.file, model_origin.text}, &why);
    if (md != nullptr) {
      definition = &md->deck.problems[static_cast<std::size_t>(model_origin.problem)].definition;
    }
  } else {
    out->model = ModelOf(&checked_, static_cast<int>(index));
    if (!out->model) {
      out->failed = true;
      out->messages.push_back("the model of this problem was not built (see the input errors)");
      return;
    }
    state = checked_.builds[index]->state;
    definition = &p.definition;
    base_model_ = out->model.get();
  }
  std::shared_ptr<const model::Model> current = out->model;
  previous_type_.reset();
  continued_rest_ = continued ? &*p.restart : nullptr;

  // The SAO sequence: the continued SAO of a REST (TYPE DEAD/LIVE/DYN) first, then the
  // problem's own.
  const std::size_t total = p.saos.size() + (continued ? 1 : 0);
  int failed_at = -1;  // index into out->analyses of the failed SAO
  for (std::size_t k = 0; k < total; ++k) {
    const bool is_continued = continued && k == 0;
    const std::size_t own = continued ? k - 1 : k;
    const deck::Sao& sao = is_continued ? *continued : p.saos[own];
    if (failed_at >= 0) {
      AnalysisResult skipped;
      skipped.type = sao.type;
      skipped.method = MethodOf(sao);
      skipped.sao_index = is_continued ? -1 : static_cast<int>(own);
      skipped.pos = sao.pos;
      skipped.skipped = true;
      skipped.status = AnalysisStatus::kFailed;
      const AnalysisResult& f = out->analyses[static_cast<std::size_t>(failed_at)];
      skipped.messages.push_back("not run: subanalysis " + std::to_string(failed_at + 1) + " (" +
                                 std::string(deck::Keyword(f.type)) + ", line " +
                                 std::to_string(f.pos.line) +
                                 ") of this problem failed (section 10.0, code N: the rest of "
                                 "the problem is skipped; the run goes on with the next "
                                 "problem)");
      out->analyses.push_back(std::move(skipped));
      Progress(index, out->analyses.back(), k + 1);
      continue;
    }
    const Origin sao_origin = is_continued ? continued_origin
                                           : Origin{options_.deck_file, options_.deck_text,
                                                    static_cast<int>(index), static_cast<int>(own)};
    AnalysisResult a = RunSao(&current, definition, sao, is_continued ? -1 : static_cast<int>(own),
                              is_continued, p.heading(), model_origin, sao_origin, &state);
    a.restarted = is_continued;
    if (!a.model && current != out->model) a.model = current;  // after a grown DYN
    previous_type_ = sao.type;
    out->analyses.push_back(std::move(a));
    Progress(index, out->analyses.back(), k + 1);
    if (out->analyses.back().failed()) {
      failed_at = static_cast<int>(out->analyses.size()) - 1;
      out->failed = true;
    }
  }
}

analysis::AnalysisContext Session::ContextFor(const deck::ProblemDefinition* definition,
                                              bool continued) {
  analysis::AnalysisContext context;
  context.diags = options_.diags;
  context.definition = definition;
  if (continued) {
    analysis::Continuation c;
    if (continued_rest_ != nullptr && continued_rest_->type == deck::RestartType::kDyn) {
      c.time_step = continued_rest_->time_step;
      c.beta = continued_rest_->beta;
    }
    context.continuation = c;
  }
  context.previous = previous_type_;
  context.mode_file = [this] {
    ++mode_files_;
    const std::string name = mode_files_ == 1 ? std::string("modes.txt")
                                              : "modes_" + std::to_string(mode_files_) + ".txt";
    if (options_.output_dir.empty()) return std::string();
    return (std::filesystem::path(options_.output_dir) / name).string();
  };
  context.solve_static = options_.solve_static;
  return context;
}

AnalysisResult Session::RunSao(std::shared_ptr<const model::Model>* current,
                               const deck::ProblemDefinition* definition, const deck::Sao& sao,
                               int sao_index, bool continued, const std::string& title,
                               const Origin& model_origin, const Origin& sao_origin,
                               model::State* state) {
  const std::shared_ptr<const model::Model> before = *current;
  AnalysisResult a;
  a.type = sao.type;
  a.method = MethodOf(sao);
  a.sao_index = sao_index;
  a.pos = sao.pos;
  a.start = *state;
  const std::unique_ptr<analysis::Analysis> analysis = analysis::MakeAnalysis(sao.type);
  if (!analysis) {
    a.messages.push_back(analysis::NoAnalysisMessage(sao));
    a.status = AnalysisStatus::kFailed;
    return a;
  }
  ProgressReporter reporter(options_.progress, options_.progress_style, options_.clock);
  ReporterObserver observer(&reporter);
  analysis::AnalysisContext context = ContextFor(definition, continued);
  context.progress = &observer;
  const analysis::AnalysisInput input{*before, sao, a.start, context};
  a.messages = analysis->Unsupported(input);
  if (!a.messages.empty()) {
    a.status = AnalysisStatus::kFailed;
    return a;
  }
  model::State next = *state;
  std::vector<model::State> restart_points;
  try {
    analysis::AnalysisOutput out = analysis->Run(input);
    static_cast<analysis::AnalysisSummary&>(a) = std::move(out.summary);
    a.frames = std::move(out.frames);
    next = std::move(out.state);
    if (auto* td = std::get_if<analysis::TimeDomainDetail>(&out.detail)) {
      restart_points = std::move(td->restart_points);
      td->restart_points.clear();
      a.model = std::move(td->grown_model);
      td->grown_model.reset();
    }
    a.detail = std::move(out.detail);
  } catch (const std::exception& e) {
    // The analyses never throw; this is the last line of defence against a crash.
    a.frames.clear();
    a.status = AnalysisStatus::kFailed;
    a.messages.push_back(std::string("internal error in the solver: ") + e.what());
  }
  if (!std::isfinite(a.residual)) {
    a.messages.push_back("NON-FINITE RESULT: the residual norm is " + common::FormatG(a.residual));
    a.residual = 0.0;
    a.status = AnalysisStatus::kFailed;
  }
  FailOnNonFinite(&a);
  if (a.failed()) {
    if (sao.save && sao.save->mode != deck::SaveMode::kNone) {
      a.messages.push_back("SAVE record (" + Line(sao.save->raw) +
                           "): nothing saved: the subanalysis failed");
    }
    return a;
  }
  *state = std::move(next);
  if (a.model) *current = a.model;
  const bool dynamic = deck::IsTimeDomain(sao.type);
  Save(sao, title, model_origin, sao_origin, dynamic ? &restart_points : nullptr, before.get(),
       current->get(), &a);
  return a;
}

std::optional<SavedState::Growth> Session::GrowthOf(const model::Model* model) const {
  if (model == nullptr || model == base_model_) return std::nullopt;
  SavedState::Growth g;
  g.nodes = model->nodes;
  g.elements = model->elements;
  return g;
}

void Session::Save(const deck::Sao& sao, const std::string& title, const Origin& model_origin,
                   const Origin& sao_origin, const std::vector<model::State>* points,
                   const model::Model* before, const model::Model* after, AnalysisResult* a) {
  if (!sao.save) return;
  // A DYN saves when it has restart points (DTRSRT alone makes them: IRST 0 extends).
  if (sao.save->mode == deck::SaveMode::kNone && (points == nullptr || points->empty())) return;
  const int code = RestartFileCode(sao.type);
  if (code == 0) return;
  if (points == nullptr && a->frames.size() < 2) return;
  if (points != nullptr && points->empty()) return;
  const int every = std::max(1, sao.save->every);
  const std::string path =
      options_.output_dir.empty()
          ? std::string()
          : (std::filesystem::path(options_.output_dir) / RestartFileName(code)).string();
  if (sao.save->mode == deck::SaveMode::kRewind) {
    RestartFile fresh;
    fresh.code = code;
    fresh.label = title;
    tapes_[code] = std::move(fresh);
  } else if (!tapes_.count(code)) {
    // Extend the present file: the one of an earlier run when there is one.
    RestartFile present;
    present.code = code;
    present.label = title;
    const std::string dir = RestartDir();
    if (!dir.empty()) {
      const std::string old = (std::filesystem::path(dir) / RestartFileName(code)).string();
      std::string why;
      if (std::filesystem::exists(old)) {
        if (auto f = ReadRestartFile(old, &why)) {
          present = std::move(*f);
          present.code = code;
        } else {
          a->messages.push_back("SAVE record (" + Line(sao.save->raw) + "): " + why +
                                "; a new file is started");
        }
      }
    }
    tapes_[code] = std::move(present);
  }
  RestartFile& file = tapes_[code];
  tape_origin_[code] =
      "written by problem " + std::to_string(current_problem_ + 1) + " of this run";
  const int model_deck = file.AddDeck(model_origin.file, model_origin.text);
  const int sao_deck = file.AddDeck(sao_origin.file, sao_origin.text);
  a->saved_file = code;
  auto add = [&](const model::State& state) {
    SavedState s;
    s.model_deck = model_deck;
    s.model_problem = model_origin.problem;
    s.sao_deck = sao_deck;
    s.sao_problem = sao_origin.problem;
    s.sao_index = sao_origin.sao;
    s.type = sao.type;
    s.state = state;
    // The model the state belongs to: the one after the SAO (grown by payout) when the sizes
    // agree, else the one it started with.
    const auto fits = [&](const model::Model* m) {
      return m != nullptr && state.positions.size() == 3 * m->node_count() &&
             state.unstretched_lengths.size() == m->element_count();
    };
    s.growth = GrowthOf(fits(after) ? after : before);
    file.records.push_back(std::move(s));
    a->saved_records.push_back(static_cast<int>(file.records.size()));
  };
  if (points != nullptr) {
    for (const model::State& state : *points) add(state);
  } else {
    // Output records after the start: k = 1 .. F-1; every n-th, and always the final state.
    const std::size_t last = a->frames.size() - 1;
    for (std::size_t k = 1; k <= last; ++k) {
      if (k % static_cast<std::size_t>(every) != 0 && k != last) continue;
      add(a->frames[k].state);
    }
  }
  if (!path.empty()) {
    std::string why;
    if (!WriteRestartFile(path, file, &why)) {
      a->messages.push_back("SAVE record (" + Line(sao.save->raw) + "): " + why);
    }
  }
}

void Session::Progress(std::size_t problem, const AnalysisResult& a, std::size_t number) const {
  if (options_.progress == nullptr) return;
  std::ostream& o = *options_.progress;
  o << "problem " << problem + 1 << ", subanalysis " << number << ": " << deck::Keyword(a.type);
  if (a.method) o << " " << deck::Keyword(*a.method);
  o << " (line " << a.pos.line << "): ";
  if (a.skipped) {
    o << "not run\n";
    return;
  }
  o << solve::ToString(a.status) << ", " << a.iterations << " iterations, residual "
    << common::FormatG(a.residual) << "\n";
  if (a.failed()) {
    for (const std::string& m : a.messages) o << "    " << m << "\n";
  }
}

bool NonFinite(const Eigen::VectorXd& v, Eigen::Index* at) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      *at = i;
      return true;
    }
  }
  return false;
}

}  // namespace

bool RunResult::failed() const {
  if (fatal) return true;
  for (const ProblemResult& p : problems) {
    if (p.failed || !p.run) return true;
    for (const AnalysisResult& a : p.analyses) {
      if (a.failed()) return true;
    }
  }
  return false;
}

bool FailOnNonFinite(AnalysisResult* a) {
  static constexpr const char* kAxis[] = {"X", "Y", "Z"};
  for (std::size_t k = 0; k < a->frames.size(); ++k) {
    const Frame& f = a->frames[k];
    const model::State& s = f.state;
    std::string what;
    Eigen::Index i = 0;
    if (!std::isfinite(s.time)) {
      what = "the time (load factor) is " + common::FormatG(s.time);
    } else if (NonFinite(s.positions, &i)) {
      what = "node " + std::to_string(i / 3 + 1) + " position " + kAxis[i % 3] + " is " +
             common::FormatG(s.positions[i]);
    } else if (NonFinite(s.velocities, &i)) {
      what = "node " + std::to_string(i / 3 + 1) + " velocity " + kAxis[i % 3] + " is " +
             common::FormatG(s.velocities[i]);
    } else if (NonFinite(s.tensions, &i)) {
      what = "element " + std::to_string(i + 1) + " tension is " + common::FormatG(s.tensions[i]);
    } else if (NonFinite(s.unstretched_lengths, &i)) {
      what = "element " + std::to_string(i + 1) + " unstretched length is " +
             common::FormatG(s.unstretched_lengths[i]);
    } else {
      for (const solve::Reaction& r : f.reactions) {
        for (int c = 0; c < 3 && what.empty(); ++c) {
          if (!std::isfinite(r.force[c])) {
            what = "the reaction at node " + std::to_string(r.node.number) + " " + kAxis[c] +
                   " is " + common::FormatG(r.force[c]);
          }
        }
        if (!what.empty()) break;
      }
    }
    if (what.empty()) continue;
    const bool stat = !deck::IsTimeDomain(a->type);
    a->messages.push_back(
        "NON-FINITE RESULT: " + what + " in output record " + std::to_string(k + 1) + " (" +
        (stat ? "load factor " : "time ") +
        (std::isfinite(s.time) ? common::FormatG(s.time) : std::string("unknown")) +
        "); that record and the later ones are not written");
    a->frames.resize(k);
    a->status = AnalysisStatus::kFailed;
    return true;
  }
  return false;
}

RunResult RunSession(const CheckedDeck& checked, const SessionOptions& options) {
  return Session(checked, options).Run();
}

}  // namespace seadyn::run
