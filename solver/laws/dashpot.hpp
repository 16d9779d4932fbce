// The relative-velocity dashpot beside every spring (paper eq. 1–2's damping, taken per spring as
// in Cundall's DEM): F = 2ζ·sqrt(m_red·k)·v, so two discs on one spring of stiffness k form an
// oscillator of damping ratio exactly ζ (tests/solver/test_damping.cpp measures it).
#pragma once
#include <cmath>

namespace mdem::solver::laws {

// Reduced mass of a pair [kg]: m_i m_j / (m_i + m_j).
inline double reduced_mass(double mi, double mj) { return mi * mj / (mi + mj); }

// ratio: ζ; mred: reduced mass [kg]; k: the spring's stiffness [N/m]; v: relative velocity
// along the spring [m/s]. Returns the dashpot force [N], same sign convention as v.
inline double dashpot(double ratio, double mred, double k, double v) { return 2.0 * ratio * std::sqrt(mred * k) * v; }

}  // namespace mdem::solver::laws
