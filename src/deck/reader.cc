#include "seadyn/deck/reader.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <utility>

#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"

namespace seadyn::deck {

const std::string& Problem::heading() const {
  static const std::string kEmpty;
  return titles.empty() ? kEmpty : titles.back().text;
}

namespace {

/// Keywords of the SAO option records (section 7), to tell a misplaced SAO record from an
/// unknown keyword in the problem definition.
const std::vector<std::string_view>& SaoOptionKeywords() {
  // BFAC: our CHEK extension (sao_records.h).
  static const std::vector<std::string_view> kKeys = {
      "CURR", "FIX",  "FREE", "IMPA", "INIT", "KEEP", "LOAD", "LVAR", "MOVE", "OUTP", "PAYO",
      "SAVE", "SBUO", "SOLU", "STEP", "SURF", "TIME", "WIND", "MSOL", "FSOL", "SPEC", "EXTE",
      "RESU", "HEAD", "RAND", "REGU", "DONE", "CONF", "ANCH", "BUOY", "BFAC"};
  return kKeys;
}

/// Every keyword that may start a record at the problem level, for suggestions.
std::vector<std::string_view> ProblemLevelKeywords() {
  std::vector<std::string_view> keys = DataSetKeywords();
  for (std::string_view k : UserModelKeywords()) keys.push_back(k);
  for (std::string_view k :
       {"DEAD", "LIVE", "TSSS", "DYN", "FREQ", "MODE", "CHEK", "END", "NEW", "PROB", "REST"}) {
    keys.push_back(k);
  }
  return keys;
}

std::string UnknownKeyword(const std::string& word, std::string_view where,
                           const std::vector<std::string_view>& keys) {
  std::string msg = "unknown keyword '" + word + "' " + std::string(where);
  if (word.size() > 10 && FindKeyword(word.substr(0, 4), keys) >= 0) {
    return msg + ": a keyword has at most 10 characters (section 4); '" + word.substr(0, 4) +
           "' alone would do";
  }
  const std::string suggestion = SuggestKeyword(word, keys);
  if (!suggestion.empty()) msg += " (did you mean " + suggestion + "?)";
  return msg;
}

/// The first word of a record when it is an unquoted alphanumeric word, else "".
std::string FlagWord(const RawRecord& rec) {
  const Word* w = rec.Find(1);
  if (w == nullptr || w->kind != WordKind::kAlpha) return {};
  return w->text;
}

class DeckReader {
 public:
  DeckReader(std::string_view text, Diagnostics* diags) : tok_(text, diags), diags_(diags) {}

  Deck Read(std::string_view text);

 private:
  enum class Mode {
    kExpectProblem,   ///< after a title: PROB or REST
    kProbData,        ///< after PROB: its data record
    kRestData,        ///< after REST: its data record
    kProblemData,     ///< problem data sets
    kExpectSao,       ///< after the REST data record: an SAO flag
    kSao,             ///< inside an SAO
    kExpectNewTitle,  ///< after NEW: one apostrophe title record
    kSkipToProblem,   ///< recovering after an error at the problem level
    kEnded,           ///< after END
  };

  void OnRecord(RawRecord&& rec);
  /// The record after NEW. Returns false when it is to be read as the PROB or REST record.
  bool OnNewTitle(const RawRecord& rec, const std::string& word);
  /// PROB or REST after a title (or while recovering at the problem level).
  void OnExpectProblem(const RawRecord& rec, const std::string& word);
  /// The PROB data record. Returns false (the record untouched) when it is to be read as
  /// problem data.
  bool OnProbData(RawRecord& rec, const std::string& word);
  /// A problem-level record with a keyword: an SAO flag or a data set flag. Returns false
  /// for any other keyword.
  bool OnProblemFlag(const RawRecord& rec, const std::string& word);
  /// A record of the problem data sets (section 6).
  void OnProblemData(RawRecord&& rec, const std::string& word);
  bool CheckFlagOnly(const RawRecord& rec, const std::string& flag);
  void StartProblem(const RawRecord& rec, bool restart);
  /// Handles an SAO flag at the problem level or inside an SAO. Returns false if not a flag.
  bool OnSaoFlag(const RawRecord& rec, const std::string& word);
  void FinishSao();
  void FinishProblem();

  Tokenizer tok_;
  Diagnostics* diags_;
  Deck deck_;
  Mode mode_ = Mode::kExpectProblem;
  std::vector<ListedLine> titles_;
  Problem problem_;
  bool have_problem_ = false;
  std::optional<DataSet> set_;
  std::optional<UserModelKind> user_set_;  ///< inside DRAG, TFNU or CURU (our extension)
  std::array<int, 3> user_ordinals_{};
  bool skip_data_ = false;  ///< data records after an unknown flag are skipped (no cascade)
  std::array<int, 15> ordinals_{};
  std::optional<SaoParser> sao_;
  bool reported_after_end_ = false;
  int last_line_ = 0;
};

bool DeckReader::CheckFlagOnly(const RawRecord& rec, const std::string& flag) {
  for (const Word& w : rec.words) {
    if (w.position > 1 && !w.empty()) {
      diags_->Error(w.pos, "the " + Upper(flag) + " flag record takes no data: found " +
                               DescribeWord(&w) + " in word " + std::to_string(w.position) +
                               " (put the data on the next record, e.g. '" + Upper(flag) +
                               ";...')");
      return false;
    }
  }
  return true;
}

void DeckReader::StartProblem(const RawRecord& rec, bool restart) {
  problem_ = Problem{};
  problem_.titles = std::move(titles_);
  titles_.clear();
  problem_.pos = rec.pos;
  problem_.definition.pos = rec.pos;
  have_problem_ = true;
  set_.reset();
  user_set_.reset();
  skip_data_ = false;
  ordinals_.fill(0);
  user_ordinals_.fill(0);
  mode_ = restart ? Mode::kRestData : Mode::kProbData;
}

void DeckReader::FinishSao() {
  if (sao_) {
    problem_.saos.push_back(sao_->Finish());
    sao_.reset();
  }
}

void DeckReader::FinishProblem() {
  FinishSao();
  if (have_problem_) deck_.problems.push_back(std::move(problem_));
  problem_ = Problem{};
  have_problem_ = false;
}

bool DeckReader::OnSaoFlag(const RawRecord& rec, const std::string& word) {
  const std::optional<SaoFlag> flag = MatchSaoFlag(word);
  if (!flag) return false;
  CheckFlagOnly(rec, word);
  FinishSao();
  if (*flag == SaoFlag::kEnd) {
    problem_.ends_with_new = false;
    FinishProblem();
    mode_ = Mode::kEnded;
    return true;
  }
  if (*flag == SaoFlag::kNew) {
    problem_.ends_with_new = true;
    FinishProblem();
    mode_ = Mode::kExpectNewTitle;
    return true;
  }
  const SaoType type = *ToSaoType(*flag);
  if (!problem_.is_restart() && !problem_.definition.prob.dynamics &&
      (type == SaoType::kDyn || type == SaoType::kMode || type == SaoType::kFreq)) {
    diags_->Error(rec.pos, std::string(Keyword(type)) +
                               " is not allowed: PROB word 4 (JDYN) = -1 allocates no mass and "
                               "acceleration storage (DYN, MODE and FREQ not allowed, section "
                               "6.3)");
  }
  const Sao* previous = problem_.saos.empty() ? nullptr : &problem_.saos.back();
  sao_.emplace(type, rec.pos, previous, diags_);
  mode_ = Mode::kSao;
  return true;
}

void DeckReader::OnRecord(RawRecord&& rec) {
  last_line_ = rec.pos.line;
  const std::string word = FlagWord(rec);
  switch (mode_) {
    case Mode::kEnded:
      if (!reported_after_end_) {
        diags_->Error(rec.pos,
                      "record after END: END ends the run (section 7.5); use NEW to "
                      "start another problem");
        reported_after_end_ = true;
      }
      return;

    case Mode::kExpectNewTitle:
      if (OnNewTitle(rec, word)) return;
      [[fallthrough]];

    case Mode::kExpectProblem:
    case Mode::kSkipToProblem:
      OnExpectProblem(rec, word);
      return;

    case Mode::kProbData:
      if (OnProbData(rec, word)) return;
      break;  // handle the record as problem data

    case Mode::kRestData:
      problem_.restart = ParseRestartRecord(std::move(rec), diags_);
      mode_ = Mode::kExpectSao;
      return;

    case Mode::kExpectSao:
      if (OnSaoFlag(rec, word)) return;
      diags_->Error(rec.pos,
                    "a REST data record must be followed by an SAO flag (DEAD, LIVE, "
                    "TSSS, DYN, FREQ, MODE, CHEK, END or NEW; section 6.2), found " +
                        DescribeWord(rec.Find(1)));
      mode_ = Mode::kSkipToProblem;
      return;

    case Mode::kSao:
      if (OnSaoFlag(rec, word)) return;
      if (MatchesKeyword(word, "PROB") || MatchesKeyword(word, "REST")) {
        diags_->Error(rec.pos, Upper(word) +
                                   " may only follow a title record set: end the SAO "
                                   "sequence with NEW and give a title first (section 7.5)");
        return;
      }
      sao_->Add(std::move(rec));
      return;

    case Mode::kProblemData:
      break;
  }
  OnProblemData(std::move(rec), word);
}

bool DeckReader::OnNewTitle(const RawRecord& rec, const std::string& word) {
  const Word* w1 = rec.Find(1);
  if (w1 != nullptr && w1->kind == WordKind::kString) {
    titles_.push_back({rec.pos.line, w1->text});
    for (const Word& w : rec.words) {
      if (w.position > 1 && !w.empty()) {
        diags_->Error(w.pos, "the title record after NEW holds only its string: found " +
                                 DescribeWord(&w) + " in word " + std::to_string(w.position));
        break;
      }
    }
    mode_ = Mode::kExpectProblem;
    return true;
  }
  diags_->Error(rec.pos,
                "NEW must be followed by one title record in apostrophes, e.g. "
                "'SECOND PROBLEM' (section 7.5); found " +
                    DescribeWord(w1));
  mode_ = Mode::kExpectProblem;
  if (MatchesKeyword(word, "PROB") || MatchesKeyword(word, "REST")) return false;
  // Take the record as the (badly delimited) title, so that PROB or REST on the next record
  // does not give a second error.
  std::string title;
  for (const Word& w : rec.words) {
    if (!title.empty()) title += ' ';
    title += w.text;
  }
  titles_.push_back({rec.pos.line, title});
  return true;
}

void DeckReader::OnExpectProblem(const RawRecord& rec, const std::string& word) {
  if (MatchesKeyword(word, "PROB") || MatchesKeyword(word, "REST")) {
    CheckFlagOnly(rec, word);
    StartProblem(rec, MatchesKeyword(word, "REST"));
    return;
  }
  if (mode_ == Mode::kSkipToProblem) {
    if (MatchSaoFlag(word) == SaoFlag::kNew) mode_ = Mode::kExpectNewTitle;
    if (MatchSaoFlag(word) == SaoFlag::kEnd) mode_ = Mode::kEnded;
    return;
  }
  std::string msg = "expected PROB or REST after the title record set (section 6), found " +
                    DescribeWord(rec.Find(1));
  if (!word.empty() && FindKeyword(word, {"PROB", "REST"}) < 0) {
    const std::string s = SuggestKeyword(word, {"PROB", "REST"});
    if (!s.empty()) msg += " (did you mean " + s + "?)";
  }
  diags_->Error(rec.pos, msg);
  mode_ = MatchSaoFlag(word) == SaoFlag::kEnd ? Mode::kEnded : Mode::kSkipToProblem;
}

bool DeckReader::OnProbData(RawRecord& rec, const std::string& word) {
  if (word.empty()) {
    problem_.definition.prob = ParseProbRecord(std::move(rec), diags_);
    mode_ = Mode::kProblemData;
    // NODE and ELEM records usually number NN and NE: reserve (capped, since a typo in NN
    // must not allocate gigabytes; the builder refuses absurd sizes).
    constexpr int kMaxReserve = 10'000'000;
    const int nn = std::clamp(problem_.definition.prob.nodes, 0, kMaxReserve);
    const int ne = std::clamp(problem_.definition.prob.elements, 0, kMaxReserve);
    ReserveLarge(&problem_.definition.node, static_cast<std::size_t>(nn));
    ReserveLarge(&problem_.definition.elem, static_cast<std::size_t>(ne));
    ReserveLarge(&problem_.definition.order, static_cast<std::size_t>(nn) + ne);
    return true;
  }
  diags_->Error(rec.pos,
                "PROB must be followed by its data record (NN, NE, IDIR, JDYN, "
                "IPRO, INDRAG, GRAV, NSFILE; section 6.3), found " +
                    DescribeWord(rec.Find(1)));
  mode_ = Mode::kProblemData;
  return false;
}

bool DeckReader::OnProblemFlag(const RawRecord& rec, const std::string& word) {
  if (OnSaoFlag(rec, word)) return true;
  const int set = FindKeyword(word, DataSetKeywords());
  if (set >= 0) {
    CheckFlagOnly(rec, word);
    set_ = static_cast<DataSet>(set);
    user_set_.reset();
    skip_data_ = false;
    return true;
  }
  if (const std::optional<UserModelKind> kind = FindUserModelKeyword(word)) {
    CheckFlagOnly(rec, word);
    set_.reset();
    user_set_ = kind;
    skip_data_ = false;
    return true;
  }
  return false;
}

void DeckReader::OnProblemData(RawRecord&& rec, const std::string& word) {
  // Problem data sets (section 6).
  if (!word.empty()) {
    if (OnProblemFlag(rec, word)) return;
    skip_data_ = true;
    set_.reset();
    user_set_.reset();
    if (MatchesKeyword(word, "PROB") || MatchesKeyword(word, "REST")) {
      diags_->Error(rec.pos, Upper(word) +
                                 " may only follow a title record set (a problem "
                                 "starts with a title, then PROB or REST)");
      return;
    }
    const int sao_key = FindKeyword(word, SaoOptionKeywords());
    if (sao_key >= 0) {
      diags_->Error(rec.pos, std::string(SaoOptionKeywords()[sao_key]) +
                                 " is a subanalysis record (section 7): it must follow an SAO "
                                 "flag (DEAD, LIVE, TSSS, DYN, FREQ, MODE or CHEK), not a "
                                 "problem data set");
      return;
    }
    diags_->Error(rec.pos,
                  UnknownKeyword(Upper(word), "in the problem definition", ProblemLevelKeywords()));
    return;
  }
  const Word* w1 = rec.Find(1);
  if (w1 != nullptr && w1->kind == WordKind::kString) {
    diags_->Error(w1->pos, "unexpected string " + DescribeWord(w1) +
                               " in the problem definition (a data record starts with a number)");
    return;
  }
  if (skip_data_) return;
  if (user_set_) {
    const int k = static_cast<int>(*user_set_);
    ParseUserModelRecord(*user_set_, std::move(rec), ++user_ordinals_[k],
                         &problem_.definition.user_models, diags_);
    return;
  }
  if (!set_) {
    diags_->Error(rec.pos,
                  "data record before any data set flag: the problem data sets begin "
                  "with a flag record (BLOC, BODY, ELEM, FLOW, FLUI, INVE, LIMI, LINE, "
                  "LLOC, MATE, NODE, SHIP, STRU, TENS or TFUN; or DRAG, TFNU, CURU)");
    skip_data_ = true;
    return;
  }
  const int index = static_cast<int>(*set_);
  ParseProblemRecord(*set_, std::move(rec), ++ordinals_[index], &problem_.definition, diags_);
}

Deck DeckReader::Read(std::string_view text) {
  bool blank = true;
  for (char c : text) {
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
      blank = false;
      break;
    }
  }
  if (blank) {
    diags_->Error({},
                  "the deck is empty: a SEADYN deck begins with a title record set ended "
                  "by $ or ; (section 6.1), then PROB or REST");
    return std::move(deck_);
  }
  if (!tok_.ReadTitleSet(&titles_)) return std::move(deck_);
  if (!titles_.empty()) last_line_ = titles_.back().line;

  // The tokenizer fills a scratch record whose word vector keeps its capacity; each record
  // handed on gets an exactly sized copy (records are kept by the typed records: their
  // footprint, not the allocation count, is what costs on a 100,000-element deck).
  deck_.arena = std::make_shared<RecordArena>();
  RawRecord scratch;
  while (tok_.Next(&scratch)) {
    RawRecord rec;
    rec.pos = scratch.pos;
    rec.words = std::vector<Word, RecordAllocator<Word>>(RecordAllocator<Word>(deck_.arena.get()));
    rec.words.reserve(scratch.words.size());
    std::move(scratch.words.begin(), scratch.words.end(), std::back_inserter(rec.words));
    rec.comment = std::move(scratch.comment);
    scratch.words.clear();
    scratch.comment.clear();
    OnRecord(std::move(rec));
  }

  if (tok_.truncated()) {
    // The deck ended inside a string or a fixed-format block (already reported): whatever
    // followed, END included, was swallowed.
    FinishProblem();
    deck_.comments = tok_.comments();
    return std::move(deck_);
  }
  switch (mode_) {
    case Mode::kEnded:
      break;
    case Mode::kExpectNewTitle:
    case Mode::kSkipToProblem:
    case Mode::kExpectProblem:
      diags_->Error({last_line_, 0}, std::string("the deck ends without END: ") +
                                         (mode_ == Mode::kExpectNewTitle
                                              ? "NEW promises another problem, but none follows"
                                              : "no PROB or REST follows the title") +
                                         " (section 7.5)");
      break;
    default:
      diags_->Error({last_line_, 0},
                    "the deck ends without END (section 7.5: END ends the SAO sequence and the "
                    "run)");
      FinishProblem();
      break;
  }

  deck_.comments = tok_.comments();

  // The appendix B ship-load block (section 5, appendix B): read for the first problem
  // that declares NSFILE > 0.
  int nships = 0;
  SourcePos nsfile_pos;
  for (const Problem& p : deck_.problems) {
    if (!p.is_restart() && p.definition.prob.ship_file > 0) {
      nships = p.definition.prob.ship_file;
      nsfile_pos = WordPos(p.definition.prob.raw, 8);
      break;
    }
  }
  if (tok_.has_fixed_block()) {
    if (nships > 0) {
      deck_.ship_loads = ParseShipLoads(tok_.fixed_block(), nships, diags_);
    } else {
      diags_->Warning(tok_.fixed_block().pos,
                      "fixed-format block ignored: no PROB record has NSFILE > 0 (word 8), so "
                      "no ship load data are expected (appendix B)");
    }
  } else if (nships > 0) {
    diags_->Error(nsfile_pos, "PROB record, word 8 (NSFILE): ship load data for " +
                                  std::to_string(nships) +
                                  " ship(s) are expected in a fixed-format block between '(' "
                                  "and ')' lines (appendix B), but the deck has none");
  }
  return std::move(deck_);
}

}  // namespace

Deck ReadDeck(std::string_view text, Diagnostics* diags) {
  DeckReader reader(text, diags);
  return reader.Read(text);
}

}  // namespace seadyn::deck
