#pragma once
// The OrcaFlex chain moorings of the OrcaFlex reference data in test/solve/reference/orcaflex-chain
// as SEADYN decks for the time domain (test/solve/dynamics_orcaflex_test.cc,
// test/bench/dynamics_bench.cc): the line in water (FLUI, 1025 kg/m³), weight in water as G3 (MED
// 1), CAMC 1, a user drag model (DRAG 1: C_N 1.37, C_T 2.01 about d by default), the seabed as a
// bottom limit (LIMI JANCR 1 at the anchor depth, LLOC on the interior nodes; rigid by default, or
// elastic: ChainModel), a DEAD from a guessed layout, then a DYN with the fairlead (the last node)
// heaved by a TFUN sine of amplitude A and period 10 s from T = −10 s as the ZZP1_A1/A2 motion
// files (z = A sin(2π(t + 10)/10)), its amplitude ramped in over the 10 s run-in (TR = 10: the
// motion files start at full velocity, which sends an undamped axial shock through the nearly taut
// chain).

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seadyn::orcaflex {

struct ChainCase {
  const char* name;
  double span;    // anchor to fairlead, horizontal (m)
  double depth;   // (m)
  double length;  // unstretched (m)
  int segments;
};

inline const ChainCase kChainCases[] = {
    {"WD0050", 400.0, 50.0, 410.0, 41},
    {"WD0200", 700.0, 200.0, 760.0, 76},
    {"WD0600", 1500.0, 600.0, 1700.0, 170},
};

constexpr double kChainEa = 1.674e9;
constexpr double kWaterGamma = 1025.0 * 9.81;
inline double ChainWeight() { return (390.0 - 1025.0 * M_PI * 0.252 * 0.252 / 4.0) * 9.81; }

/// A guessed layout (what a user would draw): the inextensible catenary with touchdown whose
/// total length is 0.1 % more than the chain's, nodes evenly spaced along it (so every element
/// starts stretched). Plane coordinates: x from the anchor towards the fairlead, z up from the
/// seabed. `span` anchor to fairlead horizontally, `depth` fairlead above the anchor, `length`
/// the unstretched chain (L).
inline std::vector<std::array<double, 2>> GuessLayout(double span, double depth, double length,
                                                      int n) {
  const double h = depth, total = length * 1.001;
  double lo = 1e-3, hi = 1e9;
  for (int i = 0; i < 400; ++i) {
    const double a = std::sqrt(lo * hi);
    // total(a) = span − a·acosh(1 + h/a) + sqrt(h² + 2ha): from span + h (a → 0) down to
    // span (a → ∞).
    const double t = span - a * std::acosh(1.0 + h / a) + std::sqrt(h * h + 2.0 * h * a);
    (t > total ? lo : hi) = a;
  }
  const double a = std::sqrt(lo * hi);
  const double grounded = span - a * std::acosh(1.0 + h / a);
  std::vector<std::array<double, 2>> p;
  for (int k = 0; k <= n; ++k) {
    const double s = total * k / n;
    if (s <= grounded) {
      p.push_back({s, 0.0});
    } else {
      const double u = s - grounded;
      p.push_back({grounded + a * std::asinh(u / a), a * (std::sqrt(1.0 + u * u / (a * a)) - 1.0)});
    }
  }
  p.back() = {span, h};
  return p;
}

/// What may differ from the model (the defaults): the drag, the seabed, the run-in.
struct ChainModel {
  /// DRAG 1 words 2-3: C_N, C_T about d = 0.252 m. The "1.37,2.01"; OrcaFlex's own
  /// chain line type for a 0.14 m studless bar is kOrcaflexDrag.
  const char* drag = "1.37,2.01";
  /// LIMI words 6 to 9 (the elastic seabed, our extension); empty: the manual's rigid limit.
  const char* seabed = "";
  /// The run-in before t = 0 (s): the DYN starts at −run_in, the heave ramps in over the first
  /// 10 s and then runs at full amplitude (the motion files' phase: the period divides it).
  double run_in = 10.0;
  /// Elements (0: the case's MoorDyn segment count).
  int segments = 0;
};

/// OrcaFlex's chain line type (Orcina, OrcaFlex help, "Chain"): studless chain of bar diameter
/// d_b = 0.14 m has OD 1.8 d_b = 0.252 m, normal drag 2.4 on a drag diameter d_b and axial drag
/// 1.15 on an axial drag diameter d_b/π, i.e. on an area d_b per length; about 0.252 m that is
/// C_N = 2.4·0.14/0.252 = 1.333 and C_T = 1.15·0.14/0.252 = 0.639. The reference README's
/// C_T 2.01 is MoorDyn's CdAx 0.64 referred to π·d.
inline constexpr const char* kOrcaflexDrag = "1.3333333333333333,0.63888888888888889";
/// The seabed of MoorDyn's replica of this case (FloatingArrayDesign/MoorDyn,
/// tests/Mooring/WD0050_Chain.txt): kBot 1e5 Pa/m, cBot 1e4 Pa·s/m, friction 0.5 (OrcaFlex:
/// "typically 0.4 to 0.8"), MoorDyn's default FricDamp 200 s/m, i.e. VFRIC 1/200 m/s.
inline constexpr const char* kMoordynSeabed = "1e5,1e4,0.5,0.005";

/// MoorDyn's replica of the case as MoorDyn runs it (FloatingArrayDesign/MoorDyn,
/// tests/Mooring/WD00x0_Chain.txt): its drag (Cd 1.37, CdAx 0.64 referred to π·d: C_T 2.01),
/// its seabed (kMoordynSeabed), its 10 m segments; a 30 s run-in. What the speed benchmarks
/// (test/bench/dynamics_bench.cc) time against MoorDyn on the same model. MoorDyn's internal
/// axial damping (BA −1) has no counterpart here.
inline ChainModel MoordynReplicaModel() {
  ChainModel model;
  model.seabed = kMoordynSeabed;
  model.run_in = 30.0;
  return model;
}

/// The deck: node 1 the anchor at (span, 0, −depth), node n + 1 the fairlead at the origin.
/// `solu` is the DYN's SOLU record (e.g. "SOLU,DIM"), `dt` TIME word 2, `tmax` TMAX.
inline std::string ChainDeck(const ChainCase& c, double amplitude, const std::string& solu,
                             double dt, double tmax, double dtout,
                             const ChainModel& model = ChainModel{}) {
  const int n = model.segments > 0 ? model.segments : c.segments;
  const double t0 = -model.run_in;
  char buf[512];
  std::string d = std::string("ORCAFLEX CHAIN ") + c.name + ", HEAVE;\nPROB\n";
  std::snprintf(buf, sizeof buf,
                "%d,%d,-3,,-1,1,9.81\nFLUI\n0,0,1e-6,%.17g\nMATE\n1,1,.252,%.17g,1,1,,0,%.17g,1\n"
                "DRAG\n1,%s\nTFUN\n1,2,%.17g,10,%.17g,0,10\n",
                n + 1, n, kWaterGamma, ChainWeight(), kChainEa, model.drag, amplitude, t0);
  d += buf;
  std::snprintf(buf, sizeof buf, "LIMI\n1,%.17g,.001,,1%s%s\nLLOC\n1,2,%d\nNODE\n", -c.depth,
                *model.seabed ? "," : "", model.seabed, n);
  d += buf;
  const std::vector<std::array<double, 2>> p = GuessLayout(c.span, c.depth, c.length, n);
  for (int k = 0; k <= n; ++k) {
    std::snprintf(buf, sizeof buf, "%d,,%.17g,0,%.17g%s\n", k + 1, c.span - p[k][0],
                  p[k][1] - c.depth, k == 0 || k == n ? ",1,1,1" : ",0,1,0");
    d += buf;
  }
  d += "ELEM\n";
  for (int i = 1; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d,%d,%d,,1,0,1,%s,0,%.17g\n", i, i, i + 1, i == 1 ? "2" : "",
                  c.length / n);
    d += buf;
  }
  d += "DEAD\nSOLU,MNR,,1E-10,1E-10\nDYN\n";
  std::snprintf(buf, sizeof buf,
                "TIME,%.17g,%.17g,%.17g\nMOVE,%d,1,0,0,1,0,0,1,1,1\n%s\nOUTP,,%.17g\n", dt, tmax,
                t0, n + 1, solu.c_str(), dtout);
  d += buf;
  return d + "END\n";
}

/// The OrcaFlex fairlead tension history (kN, column 4) of `file` in the reference folder.
inline bool ReadReference(const std::string& path, std::vector<double>* t,
                          std::vector<double>* fairlead_kn) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double c1, c2, c3, c4;
    if (ls >> c1 >> c2 >> c3 >> c4) {
      t->push_back(c1);
      fairlead_kn->push_back(c4);
    }
  }
  return !t->empty();
}

}  // namespace seadyn::orcaflex
