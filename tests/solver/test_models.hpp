// Small hand-built models shared by the solver tests.
#pragma once
#include <cmath>

#include "solver/model.hpp"

namespace mdem::fixtures {

inline solver::Material stiff_material(double kn, double ks) {
  solver::Material m;
  m.density = 2400.0;
  m.packing_fraction = 1.0;
  m.kn_pore = kn;
  m.ks_pore = ks;
  m.kn_contact = kn;
  m.ks_contact = ks;
  m.alpha = 1.05;
  m.beta = 1e9;        // never breaks by tension
  m.cohesion = 1e30;   // never breaks by shear
  m.pore_friction = 0.5;
  m.contact_friction = 0.5;
  return m;
}

// nx × nz triangular lattice of discs of radius r at spacing `spacing` (≥ 2r leaves a gap,
// so contacts stay inactive at small amplitude), one division "block", no supports.
inline solver::Model lattice(int nx, int nz, double r, double spacing, const solver::Material& mat) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("block");
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      a.add(spacing * (i + 0.5 * (k % 2)), spacing * std::sqrt(3.0) / 2.0 * k, r, div);
  model.materials = {mat};
  model.loads.gravity = 0.0;
  return model;
}

}  // namespace mdem::fixtures
