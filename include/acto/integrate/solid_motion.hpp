#pragma once
// SolidMotion: how a solid's points, moved by the step's rigid velocity v + ω × a, are made rigid
// again (IntegratorParameters::solid_motion; docs/numerics.md, "Restoring the constraints").
//   best_fit  Cytosim's: the best-fit rigid transform about the drag centre, a turn by
//             atan |ω|. The default.
//   held      a turn by exactly |ω|, translated so that the points keep, on average weighted by
//             how strongly the step holds each (its drag plus θτ × the stiffness of the springs
//             anchored there), where the step put them: a free sphere keeps its centre's v, a
//             multilinker held by one hand keeps that anchor, at any angle. Only the springs
//             the effects give as anchored_links hold: a wall's or a steric contact's
//             stiffness on a solid does not, so a sphere pressed on a wall while held by one
//             hand may be pushed into it by up to the best fit's throw.
#include <string_view>

namespace acto {

enum class SolidMotion { best_fit, held };

/// "best_fit" or "held".
inline std::string_view name_of(SolidMotion m) { return m == SolidMotion::held ? "held" : "best_fit"; }

}  // namespace acto
