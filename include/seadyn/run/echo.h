#pragma once
/// \file
/// The input listing of `seadyn check`, after SEADYN's IPRO echo (section 6.3 word 5):
/// IPRO = 0 echoes every record with its words named (the manual's variable names), then the
/// interpreted model: generated nodes with coordinates and fixity, elements with their nodes,
/// material, stretched and unstretched lengths and initial tensions, and the tables.
/// IPRO = 1 adds each element's slope and approximate transit time; IPRO = -1 prints only a
/// one-line summary of the problem.
///
/// Transit time (IPRO = 1) is the axial wave transit time l / c with c = sqrt(EA/m), EA the
/// material's tangent stiffness dT/dε at the element's initial strain and m its mass per
/// unit unstretched length (G3 + γ_ref·πd²/4)/g (doc/readings.md); it is left blank without gravity
/// (no mass can be derived from weights) or for a zero stiffness. Slope is the angle of the
/// element above the horizontal plane (degrees), or its direction cosines without gravity.

#include <cstddef>
#include <string>

#include "seadyn/run/check.h"

namespace seadyn::run {

/// The listing of the whole deck: a header line naming `file`, then EchoProblem of each problem.
std::string EchoDeck(const CheckedDeck& checked, const std::string& file);

/// The listing of problem `index` (into checked.deck.problems): "==== PROBLEM n: heading",
/// its titles, its REST record or its definition echoed per IPRO, its SAOs, END or NEW.
std::string EchoProblem(const CheckedDeck& checked, std::size_t index);

}  // namespace seadyn::run
