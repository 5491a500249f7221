// The CHEK subanalysis records (section 7.4 and the BFAC extension): their word parser and
// SaoParser::AddCheck, AddBottomFactor.

#include <cmath>
#include <limits>
#include <utility>

#include "sao_internal.h"
#include "seadyn/common/format.h"
#include "seadyn/deck/keywords.h"
#include "seadyn/deck/record_reader.h"
#include "seadyn/deck/sao_records.h"

namespace seadyn::deck {

using namespace sao_internal;  // NOLINT(build/namespaces): the shared SAO parsing helpers

namespace {

void FillCheck(RecordReader& r, CheckRequest& c) {
  const bool anchor = c.kind == CheckKind::kAnchor;
  c.id =
      Required(r, 2, "NELD", c.kind == CheckKind::kLine ? "the element number" : "the node number");
  // ICODE (note 6): anchors 1-6 (negative: use the vertical load, note 2), buoys 1-2, lines 0-5.
  int icode = r.IntOr(3, "ICODE", 0);
  bool no_inventory = false;
  switch (c.kind) {
    case CheckKind::kAnchor:
      c.vertical_load = icode < 0;
      icode = std::abs(icode);
      if (icode < 1 || icode > 6) {
        r.Error(3, "ICODE",
                "invalid anchor component code " + Int(icode) +
                    " (expected 1 to 6, negative for the vertical load)");
        icode = 1;
      }
      c.component = static_cast<AnchorType>(icode);
      no_inventory = icode >= 4;
      break;
    case CheckKind::kBuoy:
      if (icode < 1 || icode > 2) {
        r.Error(3, "ICODE", "invalid buoy component code " + Int(icode) + " (expected 1 or 2)");
        icode = 1;
      }
      c.component = static_cast<BuoyType>(icode);
      no_inventory = icode == 2;
      break;
    case CheckKind::kLine:
      if (icode < 0 || icode > 5) {
        r.Error(3, "ICODE", "invalid line component code " + Int(icode) + " (expected 0 to 5)");
        icode = 0;
      }
      c.component = static_cast<LineType>(icode);
      no_inventory = icode == 5;
      break;
  }
  const int jcode = r.IntOr(4, "JCODE", 0);
  if (anchor) {
    if (jcode != 0) {
      if (jcode < 1 || jcode > 5) {
        r.Error(4, "JCODE", "invalid bottom factor code " + Int(jcode) + " (expected 1 to 5)");
      } else {
        c.bottom = static_cast<BottomType>(jcode);
      }
    }
  } else if (jcode != 0) {
    r.Warning(4, "JCODE", "ignored: bottom factor codes apply to anchors only (section 7.4.2)");
  }
  if (r.Nonzero(5)) {
    c.capacity = r.RealOr(5, "CAPY", 0.0);
    if (*c.capacity < 0.0) {
      r.Error(5, "CAPY", "expected a capacity > 0, found " + common::FormatG(*c.capacity, 12));
      c.capacity.reset();
    }
  }
  c.component_id = r.RealOr(6, "CMPID", 0.0);
  c.safety_factor = r.Real(7, "SAFAC", 1.0);
  if (c.safety_factor < 0.0) {
    r.Error(7, "SAFAC",
            "expected a safety factor > 0, found " + common::FormatG(c.safety_factor, 12));
    c.safety_factor = 1.0;
  }
  if (!c.capacity) {
    if (no_inventory) {
      r.Error(5, "CAPY",
              "component code " + Int(icode) +
                  " has no inventory: the capacity must be given (section 7.4.2)");
    } else if (c.component_id == 0.0) {
      // Section 10.2: "CAPACITY AND COMPONENT ID BOTH ZERO".
      r.RecordError("CAPACITY AND COMPONENT ID BOTH ZERO (give CAPY, word 5, or CMPID, word 6)");
    } else if (anchor && !c.bottom) {
      r.Error(4, "JCODE",
              "the bottom factor code (1 to 5) must be given for an inventory "
              "anchor check");
    }
  }
}

}  // namespace

void SaoParser::AddCheck(RawRecord&& record, int key) {
  const std::string label = Label(Name(key));
  Diagnostics* d = diags_;
  if (key == kDone) {
    if (chek_done_) {
      RecordWarning(d, record.pos, label, "ignored: the CHEK requests were already ended by DONE");
    }
    chek_done_ = true;
    return;
  }
  if (key == kConf) {
    const SourcePos pos = record.pos;
    Replace(kConf, sao_.conf.has_value(), label, pos);
    sao_.conf =
        Parse<ConfRecord>(std::move(record), label, 2, d, [&](RecordReader& r, ConfRecord& c) {
          if (!sao_.checks.empty() || chek_done_) {
            r.RecordError("CONF must come before the ANCH, BUOY and LINE requests (section 7.4)");
          }
          c.heading_set = r.Int(2, "", 1);
          if (c.heading_set < 0) {
            r.Error(2, "", "expected a wave heading set number >= 1, found " + Int(c.heading_set));
            c.heading_set = 1;
          }
        });
    return;
  }
  if (key == kBfac) {
    AddBottomFactor(std::move(record), label);
    return;
  }
  const CheckKind kind =
      key == kAnch ? CheckKind::kAnchor : (key == kBuoy ? CheckKind::kBuoy : CheckKind::kLine);
  sao_.checks.push_back(
      Parse<CheckRequest>(std::move(record), label, 7, d, [&](RecordReader& r, CheckRequest& c) {
        if (chek_done_) {
          r.RecordError(
              "the CHEK requests were ended by DONE "
              "(section 7.4.2)");
        }
        c.kind = kind;
        FillCheck(r, c);
      }));
}

// BFAC (our extension; sao_records.h): BFAC, JCODE, FACTOR, ICODE.
void SaoParser::AddBottomFactor(RawRecord&& record, const std::string& label) {
  int ordinal = 0;
  for (const auto& [k, count] : counts_) {
    if (k == "BFAC") ordinal = count;
  }
  bool ok = true;
  BottomFactorRecord b = Parse<BottomFactorRecord>(
      std::move(record), label, 4, diags_, [&](RecordReader& r, BottomFactorRecord& f) {
        if (!sao_.checks.empty() || chek_done_) {
          r.RecordError("BFAC must come before the ANCH, BUOY and LINE requests");
          ok = false;
        }
        constexpr int kBadInt = std::numeric_limits<int>::min();
        const int jcode = r.IntOr(2, "JCODE", kBadInt);
        if (!r.Given(2)) {
          r.Error(2, "JCODE", "the bottom factor code (1 to 5) must be given");
          ok = false;
        } else if (jcode == kBadInt) {
          ok = false;  // not an integer: reported by IntOr
        } else if (jcode < 1 || jcode > 5) {
          r.Error(2, "JCODE", "invalid bottom factor code " + Int(jcode) + " (expected 1 to 5)");
          ok = false;
        } else {
          f.bottom = static_cast<BottomType>(jcode);
        }
        // An explicit 0 is a factor (a bottom that holds nothing); a missing word is an error,
        // never a silent zero.
        const Word* fw = r.record().Find(3);
        if (!r.Given(3)) {
          r.Error(3, "FACTOR", "the bottom factor must be given (a number >= 0)");
          ok = false;
        } else if (fw->kind != WordKind::kNumber) {
          r.RealOr(3, "FACTOR", 0.0);  // reports "expected a number"
          ok = false;
        } else if (!(fw->number >= 0.0) || !std::isfinite(fw->number)) {
          r.Error(3, "FACTOR",
                  "expected a bottom factor >= 0, found " + common::FormatG(fw->number, 12));
          ok = false;
        } else {
          f.factor = fw->number;
        }
        const int icode = r.Given(4) ? r.IntOr(4, "ICODE", kBadInt) : 0;
        if (icode == kBadInt) {
          ok = false;  // not an integer: reported by IntOr
        } else if (icode >= 4 && icode <= 6) {
          r.Error(4, "ICODE",
                  "anchor component code " + Int(icode) +
                      " has no inventory, so no bottom factor applies (give CAPY on its ANCH "
                      "request)");
          ok = false;
        } else if (icode < 0 || icode > 6) {
          r.Error(4, "ICODE",
                  "invalid anchor component code " + Int(icode) +
                      " (expected 1, 2 or 3, or 0 for all three inventory anchor types)");
          ok = false;
        } else if (icode != 0) {
          f.anchor = static_cast<AnchorType>(icode);
        }
      });
  if (!ok) return;
  b.ordinal = ordinal;
  for (const BottomFactorRecord& e : sao_.bottom_factors) {
    if (e.bottom == b.bottom && e.anchor == b.anchor) {
      RecordWarning(diags_, b.raw.pos, label,
                    "replaces BFAC record " + Int(e.ordinal) + " for bottom factor code " +
                        Int(static_cast<int>(b.bottom)) + " (the last one given is used)");
    }
  }
  sao_.bottom_factors.push_back(std::move(b));
}

}  // namespace seadyn::deck
