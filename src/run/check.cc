#include "seadyn/run/check.h"

#include <fstream>
#include <sstream>

#include "seadyn/deck/record_reader.h"
#include "seadyn/model/subanalysis_builder.h"
#include "seadyn/run/restart_file.h"

namespace seadyn::run {

namespace {

/// The restart file an SAO's SAVE writes (section 7.1.12 note 1): 1 DEAD, 2 LIVE and TSSS,
/// 3 DYN; 0 when it saves nothing.
int SavedFile(const deck::Sao& sao) {
  if (!sao.save || sao.save->mode == deck::SaveMode::kNone) return 0;
  return RestartFileCode(sao.type);
}

}  // namespace

bool ReadFile(const std::string& path, std::string* text, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open '" + path + "'";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    *why = "cannot read '" + path + "'";
    return false;
  }
  *text = ss.str();
  return true;
}

CheckedDeck CheckDeck(std::string_view text, deck::Diagnostics* diags) {
  CheckedDeck out;
  const int errors_before_read = diags->error_count();
  out.deck = deck::ReadDeck(text, diags);
  const bool read_ok = diags->error_count() == errors_before_read;
  const auto& problems = out.deck.problems;
  out.builds.resize(problems.size());
  out.restart_source.assign(problems.size(), -1);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const deck::Problem& p = problems[i];
    if (p.is_restart()) {
      // A restart continues a SAVE of an earlier problem of this run (table 8-6) when one
      // wrote the file NTAPE names; otherwise the file comes from an earlier run.
      const int tape = p.restart->tape;
      for (int j = static_cast<int>(i) - 1; j >= 0 && out.restart_source[i] < 0; --j) {
        for (const deck::Sao& sao : problems[j].saos) {
          if (SavedFile(sao) == tape) out.restart_source[i] = j;
        }
      }
      if (out.restart_source[i] < 0) {
        diags->Note(deck::WordPos(p.restart->raw, 2),
                    "REST record, word 2 (NTAPE): no earlier problem of this run saves restart "
                    "file " +
                        std::to_string(tape) +
                        "; it must come from an earlier run (section 6.2 note 1)");
      }
      continue;
    }
    // Only problems that read cleanly are built: a deck error makes the model meaningless.
    if (!read_ok) continue;
    out.builds[i] = model::BuildModel(p.definition, diags,
                                      out.deck.ship_loads.empty() ? nullptr : &out.deck.ship_loads);
    // The SAO records that need only the model are checked before anything runs.
    if (out.builds[i]) {
      deck::SetupErrors errors(diags, nullptr);
      for (const deck::Sao& sao : p.saos) {
        model::CheckSurfaceRecords(out.builds[i]->model, sao,
                                   std::string(deck::Keyword(sao.type)) + " subanalysis", &errors);
      }
    }
  }
  return out;
}

}  // namespace seadyn::run
