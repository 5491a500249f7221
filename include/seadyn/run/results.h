#pragma once
/// \file
/// results.json (the results contract: README, `seadyn run`) and the `--csv` tables of `seadyn
/// run`.
///
/// results.json:
///
///     {"title": page heading of the first problem,
///      "problems": [{"title", "nodes": NN, "elements": NE,
///                    "gravity": [3] unit vector in the direction gravity acts (IDIR;
///                               zero without gravity; not written without a model)
///                    "restart": "restart file 01 record 1 (...)"   (REST problems only)
///                    "messages": [...]                             (problem-level, when any)
///                    "analyses": [{"type": "DEAD", "method": "MNR" (not for MODE, CHEK),
///                                  "status": "converged" | "completed" | "failed",
///                                  "messages": [...], "iterations": n,
///                                  "residual": r, "line": flag record line,
///                                  "restarted": true (a SAO continued by REST only),
///                                  "skipped": true (not run after a failure only),
///                                  "integrator": "DIM" | "RFB" | "NEWMARK", "steps": n,
///                                  "min_dt", "max_dt" (DYN only),
///                                  "nodes", "elements" (only when payout grew the model:
///                                               the frames' model),
///                                  "mode_file": path (MODE with MSOL MODEI2 < 0),
///                                  "saved": {"file": 1, "records": [1, 2]} (SAVE only),
///                                  "frames": [{"time": load factor or time,
///                                              "nodes": [{"id", "x": [3], "v": [3]}],
///                                              "elements": [{"id", "n1", "n2", "tension",
///                                                            "length", "unstretched",
///                                                            "active"}],
///                                              "reactions": [{"id", "f": [3]}]}],
///                                  "modes": [{"omega", "period" (null when ω = 0), "shape":
///                                             [[x, y, z] per node], "number", "frequency",
///                                             "eigenvalue", "modal_mass"}]   (MODE only),
///                                  "checks": [{"kind", "id", "demand", "capacity",
///                                              "safety_factor", "adequate", "component",
///                                              "code", "component_id" (given only),
///                                              "from_inventory", "bottom_factor" (anchors),
///                                              "bottom_factor_source" (where it came from),
///                                              "lines", "ratio" (null for no demand),
///                                              "skipped" (true only), "message" (when any)}]
///                                             (CHEK only)}]}]}
///
/// The contract's fields keep its names and order ("frames", then "modes" or "checks");
/// "gravity", "residual", "line", "restarted", the DYN, MODE and CHEK extras,
/// "skipped", "saved", "restart" and the problem's "title" and "messages" are additions
/// (the contract is extended only by adding fields). Values are in the deck's units, numbers
/// the deck's; "length" is the distance between the element's nodes (the chord for a catenary
/// element). A non-finite number is never written: the session fails the analysis first
/// (FailOnNonFinite), and the writer writes null for any that is left.
///
/// CSV (`--csv`): per analysis a directory `problemP/analysisA_TYPE/` (P, A 1-based; A counts
/// the analyses as listed in results.json) with
///   nodes.csv     frame,time,node,x,y,z,vx,vy,vz,dx,dy,dz   (d = displacement from the start)
///   elements.csv  frame,time,element,n1,n2,tension,strain,length,unstretched,active
///   reactions.csv frame,time,node,fx,fy,fz
/// one row per frame × node / element / reaction; numbers in shortest round-trip form, a
/// non-finite one left empty. Strain is the engineering strain (l − l0)/l0 (doc/readings.md).

#include <string>
#include <vector>

#include "seadyn/run/session.h"

namespace seadyn::run {

/// The text of results.json (2-space indented, a final newline).
std::string ResultsJson(const RunResult& result);

/// One CSV file: its path relative to the output directory and its text.
struct CsvFile {
  std::string path;
  std::string text;
};

/// The `--csv` tables of every analysis that has frames.
std::vector<CsvFile> CsvTables(const RunResult& result);

/// Writes `text` to `path`, creating missing parent directories. False with `*why` on failure.
bool WriteTextFile(const std::string& path, const std::string& text, std::string* why);

/// Shortest text that reads back as `v` ("0.1", "1e-07", "336"); "" when v is not finite.
std::string FormatNumber(double v);

/// The distance between an element's nodes in `state` (L).
double ElementLength(const model::Model& model, const model::State& state, int element_index);

/// The engineering strain (l − l0)/l0 of an element (0 when l0 is 0).
double ElementStrain(const model::Model& model, const model::State& state, int element_index);

}  // namespace seadyn::run
