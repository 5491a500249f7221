#include "seadyn/solve/viscous_relaxation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../sao_shims.h"
#include "reference/discrete_chain.h"
#include "reference/vertical_line.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/deck/reader.h"
#include "seadyn/model/builder.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {
namespace {

// A deck read and built, its SAOs run in order (the state of each feeding the next): the VR
// ones through SolveViscousRelaxation with a trace (the trace of the last VR SAO is kept), the
// others through SolveStatic.
class VrRun {
 public:
  explicit VrRun(const std::string& text) : diags_("vr.sdn") {
    deck_ = deck::ReadDeck(text, &diags_);
    if (diags_.has_errors() || deck_.problems.empty()) return;
    build_ = model::BuildModel(deck_.problems[0].definition, &diags_);
    if (!build_) return;
    model::State state = build_->state;
    for (const deck::Sao& sao : deck_.problems[0].saos) {
      StaticContext context;
      model::SubanalysisContext resolve;
      resolve.diags = &diags_;
      if (sao.method == deck::SolutionMethod::kVrr || sao.method == deck::SolutionMethod::kVrs) {
        Summary failure;
        std::optional<ForceModel> problem =
            CreateForceModel(build_->model, sao, context, state, &failure, resolve);
        if (!problem) {
          StaticResult r;
          r.summary = failure;
          results_.push_back(r);
          break;
        }
        trace_ = VrTrace{};
        results_.push_back(SolveViscousRelaxation(*problem, StaticOptionsOf(sao), &trace_));
      } else {
        results_.push_back(SolveStatic(build_->model, sao, context, state, resolve));
      }
      state = results_.back().state;
      if (results_.back().summary.failed()) break;
    }
  }

  bool built() const { return build_.has_value(); }
  const std::string Diagnostics() const { return diags_.FormatAll(); }
  const model::Model& model() const { return build_->model; }
  const std::vector<StaticResult>& results() const { return results_; }
  const StaticResult& last() const { return results_.back(); }
  const VrTrace& trace() const { return trace_; }
  Eigen::Vector3d Node(int number) const {
    return last().state.positions.segment<3>(3 * (number - 1));
  }
  Eigen::Vector3d Reaction(int number) const {
    for (const solve::Reaction& r : last().reactions) {
      if (r.node.number == number) return r.force;
    }
    return Eigen::Vector3d::Zero();
  }
  std::string Messages() const {
    std::string s = diags_.FormatAll();
    for (const StaticResult& r : results_) {
      s += std::string(ToString(r.summary.status)) + ", " + std::to_string(r.summary.iterations) +
           " iterations, residual " + std::to_string(r.summary.residual) + "\n";
      for (const std::string& m : r.summary.messages) s += "  " + m + "\n";
    }
    return s;
  }
  std::string TraceText() const {
    std::string s;
    char line[200];
    for (const VrIteration& i : trace_.iterations) {
      std::snprintf(line, sizeof line,
                    "%3d step %3d lf %.3f mu %.3g h %.3g r %.3e v %.3e d %.3e ev %d\n", i.iteration,
                    i.step, i.load_factor, i.damping, i.step_size, i.residual_norm, i.velocity_norm,
                    i.displacement_norm, static_cast<int>(i.event));
      s += line;
    }
    return s;
  }

 private:
  deck::Diagnostics diags_;
  deck::Deck deck_;
  std::optional<model::BuildResult> build_;
  std::vector<StaticResult> results_;
  VrTrace trace_;
};

bool AllFinite(const StaticResult& result) {
  const auto state_ok = [](const model::State& s) {
    return s.positions.allFinite() && s.velocities.allFinite() && s.tensions.allFinite() &&
           std::isfinite(s.time);
  };
  if (!state_ok(result.state) || !std::isfinite(result.summary.residual)) return false;
  for (const solve::Reaction& r : result.reactions) {
    if (!r.force.allFinite()) return false;
  }
  for (const Frame& f : result.frames) {
    if (!state_ok(f.state)) return false;
  }
  return true;
}

std::string G(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// A chain of n elements between fixed supports at (0, 0, 0) and (span, rise, 0), gravity −Y,
// started from a parabolic guess of mid-span sag `sag` with the node positions as the
// unstretched state (ISIGO = 1: zero tension). w = weight per unstretched length, ea = EA.
std::string ChainDeck(int n, double span, double rise, double sag, double w, double ea,
                      const std::string& solu, const std::string& step = "") {
  std::string s = "HANGING CHAIN;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) +
                  ",-2\nMATE\n1,,0.1," + G(w) + ",W8,0," + G(ea) + ",1\nNODE\n";
  for (int i = 0; i <= n; ++i) {
    const double x = span * i / n;
    const double y = rise * x / span - 4.0 * sag * x * (span - x) / (span * span);
    s += std::to_string(i + 1) + ",," + G(x) + "," + G(y) + ",0";
    if (i == 0 || i == n) s += ",1,1,1";
    s += "\n";
  }
  s += "ELEM\n1,1,2,,1,0,1,1\n" + std::to_string(n) + "," + std::to_string(n) + "," +
       std::to_string(n + 1) + ",,1\nDEAD\n" + solu + "\n" + step + (step.empty() ? "" : "\n") +
       "END\n";
  return s;
}

// The discrete chain reference for ChainDeck's model (its unstretched lengths).
reference::ChainProblem ChainReference(const model::Model& model, double span, double rise,
                                       double w, double ea) {
  reference::ChainProblem p;
  p.span = span;
  p.rise = rise;
  for (const model::Element& e : model.elements) {
    p.elements.push_back({e.unstretched_length, ea, w * e.unstretched_length});
  }
  return p;
}

// Table 8-3's towed body (approach 3: the unstretched line sloped at a guessed angle), with the
// built-in drag (INDRAG = 0) instead of table 8-5's user model.
std::string TowedBodyDeck(const std::string& solu) {
  return "APPROACH 3 --- START FROM SLOPED LINE;\n"
         "PROB;11,10,2,,1,0,386\n"
         "FLUI;0,0,.00252,.037\n"
         "BODY;1,0,-580.9,12\n"
         "BLOC;1,1\n"
         "MATE\n"
         "1,1,.35,.014112,1,W8,0,1.92E5,1\n"
         "NODE\n"
         "1,,3195.55,1038.297\n"
         "11,W6,1,1,1\n"
         "LINE;9,1,11\n"
         "ELEM\n"
         "1,1,2,,1,W8,1\n"
         "10,10,11,,1\n"
         "FLOW;1,1, 212.8\n"
         "LIVE\n"
         "    " +
         solu +
         "\n"
         "    CURR,1\n"
         "END\n";
}

// A vertical line of n elements hung from node 1 at the origin (fixed), 100 long, weight 0.5
// per length, a body of weight 50 at the bottom node; `mate` the MATE record's data line.
std::string VerticalLineDeck(int n, const std::string& mate, const std::string& solu) {
  std::string s = "VERTICAL LINE;\nPROB\n" + std::to_string(n + 1) + "," + std::to_string(n) +
                  ",-2\nMATE\n" + mate + "\nBODY;1,,-50,1\nBLOC;1," + std::to_string(n + 1) +
                  "\nNODE\n1,,0,0,0,1,1,1\n";
  for (int i = 1; i <= n; ++i) s += std::to_string(i + 1) + ",,0," + G(-100.0 * i / n) + ",0\n";
  s += "ELEM\n1,1,2,,1,0,1,1\n";
  if (n > 1)
    s += std::to_string(n) + "," + std::to_string(n) + "," + std::to_string(n + 1) + ",,1\n";
  return s + "DEAD\n" + solu + "\nEND\n";
}

// A mooring chain: anchor node 1 fixed at the origin, fairlead fixed, n = 20 elements of 10,
// nodes 1-9 lying on the seabed y = 0 (a bottom limit), the rest straight up at 30 degrees.
std::string MooringDeck(const std::string& solu) {
  const int n = 20, grounded = 8;
  std::string s =
      "MOORING;\nPROB\n21,20,-2\nMATE\n1,,0.1,0.2,W8,0,1E5,1\nLIMI;1,0,0,,1\nLLOC;1,2,20\nNODE\n";
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  for (int i = 0; i <= n; ++i) {
    double x = i <= grounded ? 10.0 * i : 10.0 * grounded + 10.0 * (i - grounded) * c;
    double y = i <= grounded ? 0.0 : 10.0 * (i - grounded) * sn;
    s += std::to_string(i + 1) + ",," + G(x) + "," + G(y) + ",0";
    if (i == 0 || i == n) s += ",1,1,1";
    s += "\n";
  }
  s += "ELEM\n1,1,2,,1,0,1,1\n20,20,21,,1\nDEAD\n" + solu + "\nEND\n";
  return s;
}

std::string Approach1Deck() {
  return "APPROACH 1 --- START FROM VERTICAL;\n"
         "PROB\n11,10,2,,1,0,386\nFLUI\n0,0,.00252,.037\nBODY\n1,,-580.9,12\n"
         "MATE\n1,1,.35,.014112,1,W8,0,1.92E5,1\nNODE\n1,,,3360\n11,1,W6,1,1,1\n"
         "ELEM\n1,1,2,,1,W8,1\n10 10 11,,1\nBLOC;1,1\nFLOW\n1,1, 212.8\n"
         "DEAD\nSOLU,,.001\n"
         "LIVE\nCURR,1,1,1\nSOLU,RFB\nSTEP,10\n"
         "LIVE\nCURR,1\nSOLU,,,1E-8,1E-6\n"
         "END\n";
}

// A single element from the fixed node 1 at the origin to node 2 at (10, 0, 0), unstretched,
// EA = 1e5, weightless, a body of weight 100 at node 2: it must swing down to (0, -10.01).
std::string PendulumDeck(const std::string& solu) {
  return "PENDULUM;\nPROB\n2,1,-2\nMATE\n1,,0.1,0,W8,0,1E5,1\nBODY;1,,-100,1\nBLOC;1,2\n"
         "NODE\n1,,0,0,0,1,1,1\n2,,10,0,0\nELEM\n1,1,2,,1,0,1,1\nDEAD\n" +
         solu + "\nEND\n";
}

// Two elements of 10 along X, w = 1, EA = 1e5, unstretched, and no node fixed.
std::string UnsupportedDeck(const std::string& solu) {
  return "UNSUPPORTED;\nPROB\n3,2,-2\nMATE\n1,,0.1,1,W8,0,1E5,1\nNODE\n1,,0,0,0\n2,,10,0,0\n"
         "3,,20,0,0\nELEM\n1,1,2,,1,0,1,1\n2,2,3,,1\nDEAD\n" +
         solu + "\nEND\n";
}

// ---------------------------------------------------------------------------------------------
// Hanging chain

TEST(ViscousRelaxationChain, VrrFromAnUntensionedGuessMatchesTheExactDiscreteChain) {
  const double span = 100.0, rise = 20.0, w = 1.0, ea = 1e5;
  VrRun run(ChainDeck(10, span, rise, 25.0, w, ea, "SOLU,VRR,,1E-9,1E-9"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  ASSERT_EQ(run.results().size(), 1u);
  const StaticResult& r = run.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
  EXPECT_TRUE(AllFinite(r));
  EXPECT_LE(r.summary.iterations, 20) << run.TraceText();
  EXPECT_LE(r.summary.residual, 1e-9);
  EXPECT_EQ(r.summary.iterations, static_cast<int>(run.trace().iterations.size()));
  EXPECT_EQ(run.trace().iterations.back().event, VrEvent::kConverged);
  const auto exact = reference::SolveDiscreteChain(ChainReference(run.model(), span, rise, w, ea));
  ASSERT_TRUE(exact.has_value());
  for (int i = 0; i <= 10; ++i) {
    EXPECT_NEAR(run.Node(i + 1).x(), exact->nodes[i][0], 1e-6) << "node " << i + 1;
    EXPECT_NEAR(run.Node(i + 1).y(), exact->nodes[i][1], 1e-6) << "node " << i + 1;
    EXPECT_EQ(run.Node(i + 1).z(), 0.0);
  }
  for (int e = 0; e < 10; ++e) {
    EXPECT_NEAR(r.state.tensions[e], exact->tensions[e], 1e-6 * exact->tensions[e]);
  }
  EXPECT_NEAR(run.Reaction(1).x(), exact->reaction_a[0], 1e-6 * exact->horizontal_tension);
  EXPECT_NEAR(run.Reaction(1).y(), exact->reaction_a[1], 1e-6 * exact->horizontal_tension);
  EXPECT_NEAR(run.Reaction(11).x(), exact->reaction_b[0], 1e-6 * exact->horizontal_tension);
  EXPECT_NEAR(run.Reaction(11).y(), exact->reaction_b[1], 1e-6 * exact->horizontal_tension);
  // The frames: the start (the guess, λ = 0) and the end.
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.frames[0].load_factor, 0.0);
  EXPECT_EQ(r.frames[0].state.positions, run.results()[0].frames[0].state.positions);
  EXPECT_EQ(r.frames[1].state.positions, r.state.positions);
}

TEST(ViscousRelaxationChain, VrrAndNewtonReachTheSameEquilibrium) {
  const std::string vr = ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,,1E-9,1E-9");
  const std::string mnr = ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,MNR,.001,1E-9,1E-9");
  VrRun a(vr), b(mnr);
  ASSERT_TRUE(a.built() && b.built()) << a.Diagnostics() << b.Diagnostics();
  ASSERT_EQ(a.last().summary.status, SolveStatus::kConverged) << a.Messages();
  ASSERT_EQ(b.last().summary.status, SolveStatus::kConverged) << b.Messages();
  for (int i = 1; i <= 11; ++i) {
    EXPECT_NEAR((a.Node(i) - b.Node(i)).norm(), 0.0, 1e-6) << "node " << i;
  }
  EXPECT_NEAR((a.Reaction(1) - b.Reaction(1)).norm(), 0.0, 1e-5);
  // Newton with its damping needed many more iterations than VRR here until the damping
  // decayed with the residual (static_solver.h); now no more than VRR.
  EXPECT_LE(b.last().summary.iterations, a.last().summary.iterations);
}

TEST(ViscousRelaxationChain, IntegrationParameterAndStepSizeDoNotChangeTheAnswer) {
  const double span = 100.0, rise = 20.0, w = 1.0, ea = 1e5;
  // DALPHA = 0.5 (trapezoidal), DBETA = 0.25; and DBETA = 10.
  for (const char* solu : {"SOLU,VRR,,1E-9,1E-9,0.5,0.25", "SOLU,VRR,,1E-9,1E-9,1,10"}) {
    VrRun run(ChainDeck(10, span, rise, 25.0, w, ea, solu));
    ASSERT_TRUE(run.built()) << run.Diagnostics();
    ASSERT_EQ(run.last().summary.status, SolveStatus::kConverged) << solu << run.Messages();
    EXPECT_TRUE(AllFinite(run.last()));
    const auto exact =
        reference::SolveDiscreteChain(ChainReference(run.model(), span, rise, w, ea));
    ASSERT_TRUE(exact.has_value());
    for (int i = 0; i <= 10; ++i) {
      EXPECT_NEAR(run.Node(i + 1).x(), exact->nodes[i][0], 1e-6) << solu << " node " << i + 1;
      EXPECT_NEAR(run.Node(i + 1).y(), exact->nodes[i][1], 1e-6) << solu << " node " << i + 1;
    }
  }
  VrRun half(ChainDeck(10, span, rise, 25.0, w, ea, "SOLU,VRR,,1E-9,1E-9,0.5,0.25"));
  EXPECT_EQ(half.trace().iterations.front().step_size, 0.25);
  EXPECT_EQ(half.trace().iterations.front().damping, kVrDefaultDamping);
}

TEST(ViscousRelaxationChain, LoadStepsWithStartupSubstepsThenIterations) {
  const double span = 100.0, rise = 20.0, w = 1.0, ea = 1e5;
  VrRun run(ChainDeck(10, span, rise, 25.0, w, ea, "SOLU,VRR,,1E-9,1E-9\nOUTP,1", "STEP,5,3"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
  // The first step of 0.2 in substeps of 1/6, 2/6, 3/6 of it, then 0.4, 0.6, 0.8, then 1.
  const std::vector<double> expected = {0.2 / 6, 0.2 / 2, 0.2, 0.4, 0.6, 0.8, 1.0};
  std::vector<double> accepted;
  for (const VrIteration& i : run.trace().iterations) {
    if (i.event == VrEvent::kAccepted || i.event == VrEvent::kConverged) {
      accepted.push_back(i.load_factor);
    }
  }
  ASSERT_GE(accepted.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(accepted[k], expected[k], 1e-15);
  for (std::size_t k = expected.size(); k < accepted.size(); ++k) EXPECT_EQ(accepted[k], 1.0);
  // Frames (NIPR = 1): the start, every load step below 1, the end.
  ASSERT_EQ(r.frames.size(), 8u);
  for (std::size_t k = 0; k + 1 < expected.size(); ++k) {
    EXPECT_NEAR(r.frames[k + 1].load_factor, expected[k], 1e-15);
  }
  EXPECT_EQ(r.frames.back().load_factor, 1.0);
  EXPECT_TRUE(AllFinite(r));
  const auto exact = reference::SolveDiscreteChain(ChainReference(run.model(), span, rise, w, ea));
  ASSERT_TRUE(exact.has_value());
  for (int i = 0; i <= 10; ++i) {
    EXPECT_NEAR(run.Node(i + 1).x(), exact->nodes[i][0], 1e-6);
    EXPECT_NEAR(run.Node(i + 1).y(), exact->nodes[i][1], 1e-6);
  }
}

TEST(ViscousRelaxationChain, LiveFromTheConvergedDeadStateTakesOneIteration) {
  std::string deck = ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,,1E-9,1E-9");
  deck.replace(deck.find("END\n"), 4, "LIVE\nSOLU,VRR,,1E-9,1E-9\nEND\n");
  VrRun run(deck);
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  ASSERT_EQ(run.results().size(), 2u);
  ASSERT_EQ(run.last().summary.status, SolveStatus::kConverged) << run.Messages();
  EXPECT_EQ(run.last().summary.iterations, 1);
  EXPECT_TRUE(run.last().summary.messages.empty());
  EXPECT_NEAR((run.last().state.positions - run.results()[0].state.positions).norm(), 0.0, 1e-9);
}

TEST(ViscousRelaxationChain, SolveStaticDispatchesVrr) {
  const std::string text = ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,,1E-9,1E-9");
  VrRun traced(text);
  ASSERT_TRUE(traced.built());
  deck::Diagnostics diags("vr.sdn");
  const deck::Deck d = deck::ReadDeck(text, &diags);
  const auto build = model::BuildModel(d.problems[0].definition, &diags);
  ASSERT_TRUE(build.has_value());
  const StaticResult r =
      SolveStatic(build->model, d.problems[0].saos[0], StaticContext{}, build->state);
  EXPECT_EQ(r.summary.status, SolveStatus::kConverged);
  EXPECT_EQ(r.summary.iterations, traced.last().summary.iterations);
  EXPECT_EQ(r.state.positions, traced.last().state.positions);
  EXPECT_EQ(r.summary.messages, traced.last().summary.messages);
}

// ---------------------------------------------------------------------------------------------
// Vertical line with a weight: the top reaction W_end + w·S and the stretch, exact.

TEST(ViscousRelaxationVerticalLine, PowerLawAndTableExactForAnyElementCount) {
  const auto power = reference::StrainOfTension::PowerLaw(1e4, 1.0);
  const auto table = reference::StrainOfTension::Table({{0, 0}, {0.005, 40}, {0.02, 200}});
  for (int n : {1, 4, 16}) {
    for (int law = 0; law < 2; ++law) {
      const std::string mate =
          law == 0 ? "1,,0.1,0.5,W8,0,1E4,1" : "1,,0.1,0.5,W8,3,0,0,W13,40,0.005,200,0.02";
      VrRun run(VerticalLineDeck(n, mate, "SOLU,VRR,,1E-10,1E-10"));
      ASSERT_TRUE(run.built()) << run.Diagnostics();
      ASSERT_EQ(run.last().summary.status, SolveStatus::kConverged) << run.Messages();
      EXPECT_TRUE(AllFinite(run.last()));
      const auto exact =
          reference::SolveVerticalLine(100.0, 0.5, 50.0, n, law == 0 ? power : table);
      EXPECT_NEAR(run.Reaction(1).y(), exact.top_reaction, 1e-6 * exact.top_reaction)
          << n << " elements, law " << law;
      EXPECT_NEAR(run.Reaction(1).x(), 0.0, 1e-9);
      const double stretch = -run.Node(n + 1).y() - 100.0;
      EXPECT_NEAR(stretch, exact.stretch, 1e-6 * exact.stretch) << n << " elements, law " << law;
      for (int j = 0; j <= n; ++j) {
        EXPECT_NEAR(run.Node(j + 1).y(), -exact.node_depths[j], 1e-7);
        EXPECT_NEAR(run.Node(j + 1).x(), 0.0, 1e-12);
      }
      EXPECT_LE(run.last().summary.iterations, 20) << run.TraceText();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Table 8-3: the towed body from the unstretched sloped line (zero tension).

TEST(ViscousRelaxationTowedBody, SlopedUnstretchedStartConvergesToApproach1sEquilibrium) {
  VrRun vr(TowedBodyDeck("SOLU,VRR,,1E-8,1E-6"));
  ASSERT_TRUE(vr.built()) << vr.Diagnostics();
  const StaticResult& r = vr.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << vr.Messages();
  EXPECT_TRUE(AllFinite(r));
  EXPECT_LE(r.summary.iterations, 40) << vr.TraceText();
  // The start had no tension at all.
  for (int e = 0; e < 10; ++e) EXPECT_EQ(vr.results()[0].frames[0].state.tensions[e], 0.0);
  EXPECT_LT(vr.Reaction(11).x(), 0.0);  // the tow point holds the line against the current
  // Approach 1 (hanging start, RFB in 10 steps, then MNR) reaches the same state.
  VrRun a1(Approach1Deck());
  ASSERT_TRUE(a1.built()) << a1.Diagnostics();
  ASSERT_EQ(a1.results().size(), 3u);
  ASSERT_EQ(a1.last().summary.status, SolveStatus::kConverged) << a1.Messages();
  for (int i = 1; i <= 11; ++i) {
    EXPECT_NEAR((vr.Node(i) - a1.Node(i)).norm(), 0.0, 1e-4 * 3360.0) << "node " << i;
  }
  EXPECT_NEAR((vr.Reaction(11) - a1.Reaction(11)).norm(), 0.0, 1e-4 * a1.Reaction(11).norm());
  // The body trails behind and below the tow point.
  EXPECT_GT(vr.Node(1).x(), 2000.0);
  EXPECT_GT(vr.Node(1).y(), 1000.0);
}

// ---------------------------------------------------------------------------------------------
// Limits: a mooring chain on the seabed (bottom limit), from a guess with 8 elements on it.

TEST(ViscousRelaxationLimits, MooringChainOnTheSeabed) {
  VrRun run(MooringDeck("SOLU,VRR,,1E-9,1E-9"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  ASSERT_EQ(run.last().summary.status, SolveStatus::kConverged) << run.Messages();
  EXPECT_TRUE(AllFinite(run.last()));
  const double c = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  const auto exact = reference::SolveMooringChain(80 + 120 * c, 120 * sn, 200, 0.2, 1e5, 20);
  ASSERT_TRUE(exact.has_value());
  for (int i = 0; i <= 20; ++i) {
    EXPECT_NEAR(run.Node(i + 1).x(), exact->nodes[i][0], 1e-6) << "node " << i + 1;
    EXPECT_NEAR(run.Node(i + 1).y(), exact->nodes[i][1], 1e-6) << "node " << i + 1;
    EXPECT_GE(run.Node(i + 1).y(), 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// The adaptive strategy and its messages.

TEST(ViscousRelaxationMessages, ExcessiveStrainRaisesTheDampingAndTheLineSwingsDown) {
  // DMU = 1e-8: the first step moves node 2 by P/(μ·EA/l) = 100/1e-4 = 1e6 down (strain
  // 1e5 − 1), then 1e5 (strain 1e4 − 1); with 1e-6 the strain is 999.00005, accepted.
  VrRun run(PendulumDeck("SOLU,VRR,1E-8,1E-10,1E-10"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
  EXPECT_TRUE(AllFinite(r));
  const std::vector<std::string> first(r.summary.messages.begin(), r.summary.messages.begin() + 4);
  EXPECT_EQ(first, (std::vector<std::string>{
                       "EXCESSIVE STRAIN ON ELEMENT 1 ON STEP 1, 99999", "NEW DAMPING = 1e-07",
                       "EXCESSIVE STRAIN ON ELEMENT 1 ON STEP 1, 9999", "NEW DAMPING = 1e-06"}));
  EXPECT_EQ(run.trace().Count(VrEvent::kExcessiveStrain), 2);
  EXPECT_NEAR(run.Node(2).x(), 0.0, 1e-7);
  EXPECT_NEAR(run.Node(2).y(), -10.01, 1e-9);
  EXPECT_NEAR(run.Reaction(1).y(), 100.0, 1e-6);
}

TEST(ViscousRelaxationMessages, RepeatedExcessiveStrainFails) {
  // KONVRT = 1: the second rejection in a row gives up; the state is the start.
  VrRun run(PendulumDeck("SOLU,VRR,1E-8,W14,1"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(r.summary.messages,
            (std::vector<std::string>{"EXCESSIVE STRAIN ON ELEMENT 1 ON STEP 1, 99999",
                                      "NEW DAMPING = 1e-07",
                                      "EXCESSIVE STRAIN ON ELEMENT 1 ON STEP 1, 9999",
                                      "FAILURE IN VISCOUS RELAXATION SOLUTION"}));
  EXPECT_EQ(r.summary.iterations, 2);
  EXPECT_TRUE(AllFinite(r));
  EXPECT_EQ(run.Node(2), Eigen::Vector3d(10, 0, 0));
  EXPECT_EQ(run.Node(1), Eigen::Vector3d(0, 0, 0));
}

TEST(ViscousRelaxationMessages, IncreasingNormsAreDampedAndTheIterationRecovers) {
  // Very light damping on the untensioned chain guess: the first steps are wild.
  const double span = 100.0, rise = 20.0, w = 1.0, ea = 1e5;
  VrRun run(ChainDeck(10, span, rise, 25.0, w, ea, "SOLU,VRR,1E-7,1E-9,1E-9"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
  EXPECT_TRUE(AllFinite(r));
  const std::vector<std::string>& m = r.summary.messages;
  const VrTrace& trace = run.trace();
  ASSERT_GE(trace.Count(VrEvent::kVelocityIncrease), 1) << run.Messages();
  ASSERT_GE(trace.Count(VrEvent::kResidualIncrease), 1) << run.Messages();
  // Every rejection message names the norms of the trace and is followed by NEW DAMPING with
  // ten times the damping of the rejected iteration.
  std::size_t next = 0;
  for (const VrIteration& it : trace.iterations) {
    if (it.event != VrEvent::kVelocityIncrease && it.event != VrEvent::kResidualIncrease) {
      continue;
    }
    const std::string head = it.event == VrEvent::kVelocityIncrease
                                 ? "INCREASING VELOCITY NORM ON STEP "
                                 : "INCREASING RESIDUAL NORM ON STEP ";
    while (next < m.size() && m[next].rfind(head, 0) != 0) ++next;
    ASSERT_LT(next + 1, m.size());
    char value[40];
    if (it.event == VrEvent::kVelocityIncrease) {
      std::snprintf(value, sizeof value, "%.6g REPEAT STEP", it.velocity_norm);
    } else {
      std::snprintf(value, sizeof value, "%.6g", it.residual_norm);
    }
    const std::string tail = value;
    EXPECT_EQ(m[next].rfind(head + std::to_string(it.step) + " ", 0), 0u) << m[next];
    EXPECT_EQ(m[next].substr(m[next].size() - tail.size()), tail) << m[next];
    char damping[40];
    std::snprintf(damping, sizeof damping, "NEW DAMPING = %.6g", it.damping * kVrDampingFactor);
    EXPECT_EQ(m[next + 1], damping);
    ++next;
  }
  // The pattern INCREASING VELOCITY NORM ... NORM VALUES a b c d REPEAT STEP (four values).
  for (const std::string& s : m) {
    if (s.rfind("INCREASING VELOCITY NORM ON STEP ", 0) == 0) {
      EXPECT_NE(s.find(" NORM VALUES "), std::string::npos);
    }
    if (s.rfind("INCREASING RESIDUAL NORM ON STEP ", 0) == 0) {
      EXPECT_NE(s.find(" LAST THREE RESIDUAL NORMS "), std::string::npos);
    }
  }
  const auto exact = reference::SolveDiscreteChain(ChainReference(run.model(), span, rise, w, ea));
  ASSERT_TRUE(exact.has_value());
  for (int i = 0; i <= 10; ++i) {
    EXPECT_NEAR(run.Node(i + 1).x(), exact->nodes[i][0], 1e-6);
    EXPECT_NEAR(run.Node(i + 1).y(), exact->nodes[i][1], 1e-6);
  }
}

TEST(ViscousRelaxationMessages, SlowConvergenceReducesTheDamping) {
  // DMU = 0.1 (heavy): sluggish, the residual falls steadily but slowly.
  VrRun run(ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,0.1,1E-9,1E-9"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
  const std::vector<std::string>& m = r.summary.messages;
  ASSERT_GE(m.size(), 2u);
  // The first report after four steps at λ = 1, with the trace's norms, then NEW DAMPING.
  const VrTrace& t = run.trace();
  char expected[400];
  std::snprintf(expected, sizeof expected,
                "SLOW CONVERGENCE ON STEP 4 LAST FOUR VELOCITY NORMS %.6g %.6g %.6g %.6g "
                "LAST RESIDUAL NORMS %.6g %.6g %.6g",
                t.iterations[0].velocity_norm, t.iterations[1].velocity_norm,
                t.iterations[2].velocity_norm, t.iterations[3].velocity_norm,
                t.iterations[1].residual_norm, t.iterations[2].residual_norm,
                t.iterations[3].residual_norm);
  EXPECT_EQ(m[0], expected);
  EXPECT_EQ(m[1], "NEW DAMPING = 0.01");
  EXPECT_EQ(t.iterations[4].damping, 0.01);
  EXPECT_EQ(t.Count(VrEvent::kVelocityIncrease) + t.Count(VrEvent::kResidualIncrease), 0);
  EXPECT_LT(t.final_damping, 0.01);
}

TEST(ViscousRelaxationFailure, UnsupportedStructureRunsToTheIterationLimit) {
  // No node is fixed: the line falls without end. Each step moves every node by
  // F/(μ·d) = 0.5 (node loads 5, 10, 5; d = EA/l = 1e4, 2e4, 1e4): VNORM = sqrt(3·0.25/9),
  // RNORM = sqrt(150/9)/10 (no tension: the largest load 10 is the scale).
  VrRun run(UnsupportedDeck("SOLU,VRR,W13,40"));
  ASSERT_TRUE(run.built()) << run.Diagnostics();
  const StaticResult& r = run.last();
  EXPECT_EQ(r.summary.status, SolveStatus::kFailed);
  EXPECT_EQ(r.summary.iterations, 40);
  std::vector<std::string> expected;
  for (int k = 1; k <= 10; ++k) {
    expected.push_back("SLOW CONVERGENCE ON STEP " + std::to_string(4 * k) +
                       " LAST FOUR VELOCITY NORMS 0.288675 0.288675 0.288675 0.288675 LAST "
                       "RESIDUAL NORMS 0.408248 0.408248 0.408248");
    expected.push_back("NEW STEP SIZE = " + std::to_string(1 << k));
  }
  expected.push_back(
      "VR ITERATION LIMIT 40 REACHED ON STEP 41, RESIDUAL NORM 0.408248 VELOCITY NORM 0.288675");
  expected.push_back("FAILURE IN VISCOUS RELAXATION SOLUTION");
  EXPECT_EQ(r.summary.messages, expected);
  EXPECT_NEAR(r.summary.residual, std::sqrt(150.0 / 9.0) / 10.0, 1e-12);
  EXPECT_NEAR(run.trace().iterations[0].velocity_norm, std::sqrt(1.0 / 12.0), 1e-12);
  EXPECT_TRUE(AllFinite(r));
  // The state returned is the best one: after the first step, 0.5 down.
  EXPECT_NEAR(run.Node(2).y(), -0.5, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// VRS: the SLI format, stopping on the velocities alone.

TEST(ViscousRelaxationStopping, VrsStopsOnMotionAloneVrrAlsoOnTheResidual) {
  // A loose DERR: VRS stops after its first step whatever the residual; VRR goes on until
  // the residual is below RERR too.
  VrRun vrs(ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRS,,1E-9,1E3"));
  VrRun vrr(ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,,1E-9,1E3"));
  ASSERT_TRUE(vrs.built() && vrr.built());
  ASSERT_EQ(vrs.last().summary.status, SolveStatus::kConverged) << vrs.Messages();
  ASSERT_EQ(vrr.last().summary.status, SolveStatus::kConverged) << vrr.Messages();
  EXPECT_EQ(vrs.last().summary.iterations, 1);
  EXPECT_GT(vrs.last().summary.residual, 1e-3);
  EXPECT_GT(vrr.last().summary.iterations, 5);
  EXPECT_LE(vrr.last().summary.residual, 1e-9);
  // The first steps of the two are the same step.
  EXPECT_EQ(vrs.trace().iterations[0].velocity_norm, vrr.trace().iterations[0].velocity_norm);
}

TEST(ViscousRelaxationStopping, VrrConvergesOnAVeryLowResidualAlone) {
  // DERR = 1e-30 cannot be met; RNORM ≤ 0.01·RERR ends the iteration.
  VrRun run(ChainDeck(10, 100, 20, 25, 1, 1e5, "SOLU,VRR,,1E-6,1E-30"));
  ASSERT_TRUE(run.built());
  ASSERT_EQ(run.last().summary.status, SolveStatus::kConverged) << run.Messages();
  const VrIteration& last = run.trace().iterations.back();
  EXPECT_LE(last.residual_norm, kVrVeryLowResidual * 1e-6);
  EXPECT_GT(last.displacement_norm, 1e-30);
}

TEST(ViscousRelaxationStopping, VrsCarriesTheLinearisationErrorThatFallsWithTheLoadSteps) {
  const double span = 100.0, rise = 20.0, w = 1.0, ea = 1e5;
  double previous_error = 1e300, previous_residual = 1e300;
  for (int steps : {1, 5, 25}) {
    VrRun run(ChainDeck(10, span, rise, 25.0, w, ea, "SOLU,VRS,,1E-9,1E-9",
                        "STEP," + std::to_string(steps)));
    ASSERT_TRUE(run.built()) << run.Diagnostics();
    const StaticResult& r = run.last();
    ASSERT_EQ(r.summary.status, SolveStatus::kConverged) << run.Messages();
    EXPECT_TRUE(AllFinite(r));
    const VrIteration& last = run.trace().iterations.back();
    EXPECT_LE(last.displacement_norm, 1e-9);
    EXPECT_LE(last.velocity_norm, 1e-9);
    const auto exact =
        reference::SolveDiscreteChain(ChainReference(run.model(), span, rise, w, ea));
    ASSERT_TRUE(exact.has_value());
    double error = 0.0;
    for (int i = 0; i <= 10; ++i) {
      error = std::max(error, std::hypot(run.Node(i + 1).x() - exact->nodes[i][0],
                                         run.Node(i + 1).y() - exact->nodes[i][1]));
    }
    // Not an equilibrium (the residual is never fed back), but closer with more steps.
    EXPECT_GT(r.summary.residual, 1e-4) << steps;
    EXPECT_LT(error, previous_error) << steps;
    EXPECT_LT(r.summary.residual, previous_residual) << steps;
    previous_error = error;
    previous_residual = r.summary.residual;
  }
}

// ---------------------------------------------------------------------------------------------
// Options

TEST(ViscousRelaxationOptions, OutOfRangeWordsAreRefusedWithTheirWord) {
  struct Case {
    const char* solu;
    const char* message;
  };
  for (const Case& c : {
           Case{"SOLU,VRR,W6,1.5",
                "DEAD subanalysis, SOLU record, word 6 (DALPHA): the VR integration parameter "
                "must be in (0, 1], found 1.5"},
           Case{"SOLU,VRS,W6,-0.5",
                "DEAD subanalysis, SOLU record, word 6 (DALPHA): the VR integration parameter "
                "must be in (0, 1], found -0.5"},
           Case{"SOLU,VRR,W7,-1",
                "DEAD subanalysis, SOLU record, word 7 (DBETA): the VR initial pseudo-time step "
                "must be positive, found -1"},
       }) {
    VrRun run(ChainDeck(4, 100, 20, 25, 1, 1e5, c.solu));
    ASSERT_TRUE(run.built()) << c.solu << run.Diagnostics();
    const StaticResult& r = run.last();
    EXPECT_EQ(r.summary.status, SolveStatus::kFailed) << c.solu;
    EXPECT_EQ(r.summary.messages, std::vector<std::string>{c.message});
    EXPECT_EQ(r.summary.iterations, 0);
    EXPECT_TRUE(AllFinite(r));
    EXPECT_EQ(r.state.positions, run.results()[0].frames[0].state.positions);
  }
}

TEST(ViscousRelaxationOptions, Defaults) {
  VrRun run(ChainDeck(4, 100, 20, 25, 1, 1e5, "SOLU,VRR"));
  ASSERT_TRUE(run.built());
  EXPECT_EQ(run.trace().iterations.front().damping, 0.001);
  EXPECT_EQ(run.trace().iterations.front().step_size, 1.0);
  VrRun given(ChainDeck(4, 100, 20, 25, 1, 1e5, "SOLU,VRR,0.01,W7,2"));
  ASSERT_TRUE(given.built());
  EXPECT_EQ(given.trace().iterations.front().damping, 0.01);
  EXPECT_EQ(given.trace().iterations.front().step_size, 2.0);
}

}  // namespace
}  // namespace seadyn::solve
