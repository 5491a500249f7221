// The user models of a problem from its DRAG, TFNU and CURU records, and the check of every
// reference to them (MATE/BODY drag codes, FLOW and TFUN user codes).

#include "seadyn/model/user_model_builder.h"

#include <string>
#include <string_view>
#include <utility>

#include "seadyn/deck/record_reader.h"

namespace seadyn::model {

std::shared_ptr<const physics::UserModels> UserModelsFromRecords(
    const std::vector<deck::UserModelRecord>& records) {
  auto models = std::make_shared<physics::UserModels>();
  for (const deck::UserModelRecord& r : records) {
    if (!r.valid || r.expressions.empty()) continue;
    switch (r.kind) {
      case deck::UserModelKind::kDrag:
        models->AddDrag({r.number, r.expressions[0].text,
                         r.expressions.size() > 1 ? r.expressions[1].text : "0"});
        break;
      case deck::UserModelKind::kTimeFunction:
        models->AddTimeFunction({r.number, r.expressions[0].text});
        break;
      case deck::UserModelKind::kFlow: {
        physics::UserFlowField f;
        f.number = r.number;
        for (std::size_t i = 0; i < 3; ++i) {
          f.v[i] = i < r.expressions.size() ? r.expressions[i].text : "0";
        }
        models->AddFlow(std::move(f));
        break;
      }
    }
  }
  return models;
}

bool CheckUserModelReferences(const deck::ProblemDefinition& def, const physics::UserModels* models,
                              deck::Diagnostics* diags) {
  bool ok = true;
  const auto has = [&](int (physics::UserModels::*find)(int) const, int number) {
    return models != nullptr && (models->*find)(number) >= 0;
  };
  if (def.prob.user_drag) {
    const auto check_drag = [&](const deck::RawRecord& raw, std::string_view keyword, int ordinal,
                                std::string_view name, int code) {
      if (code == 0 || has(&physics::UserModels::FindDrag, code)) return;
      ok = false;
      deck::WordError(diags, raw, deck::RecordLabel(keyword, ordinal), 2, name,
                      "drag model " + std::to_string(code) +
                          " is not defined (INDRAG != 0 calls the user drag model of a nonzero "
                          "drag code: give DRAG record " +
                          std::to_string(code) +
                          ", or use drag code 0 for the built-in coefficients)");
    };
    for (const deck::MateRecord& m : def.mate) {
      check_drag(m.raw, "MATE", m.ordinal, "IDRG", m.drag_code);
    }
    for (const deck::BodyRecord& b : def.body) {
      check_drag(b.raw, "BODY", b.ordinal, "IDRB", b.drag_code);
    }
  }
  for (const deck::FlowRecord& f : def.flow) {
    if (f.code >= 0 || has(&physics::UserModels::FindFlow, -f.code)) continue;
    ok = false;
    deck::WordError(diags, f.raw, deck::RecordLabel("FLOW", f.ordinal), 2, "IFLCOD",
                    "user flow field " + std::to_string(-f.code) + " is not defined (code " +
                        std::to_string(f.code) + " calls CURU model " + std::to_string(-f.code) +
                        ")");
  }
  for (const deck::TfunRecord& t : def.tfun) {
    if (t.code >= 0 || has(&physics::UserModels::FindTimeFunction, -t.code)) continue;
    ok = false;
    deck::WordError(diags, t.raw, deck::RecordLabel("TFUN", t.ordinal), 2, "ITFCOD",
                    "user time function " + std::to_string(-t.code) + " is not defined (code " +
                        std::to_string(t.code) + " calls TFNU model " + std::to_string(-t.code) +
                        ")");
  }
  return ok;
}

}  // namespace seadyn::model
