// Coulomb's bound on a tangential force, |F_t| ≤ limit (paper eq. 7 for a cracked pore-spring's
// friction, Cundall's slip for element springs). One function for every place a force is clipped.
#pragma once
#include <cmath>

namespace mdem::solver::laws {

// f clipped to [−limit, limit], keeping its sign; limit ≥ 0 [N].
inline double coulomb_clip(double f, double limit) { return std::abs(f) > limit ? std::copysign(limit, f) : f; }

}  // namespace mdem::solver::laws
