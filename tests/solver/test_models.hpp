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

// A lattice block between platens (20 × 30 discs), compressed by the top platen until it
// cracks: bonds break, contacts form and the Verlet list is rebuilt while it runs.
inline solver::Model compressed_block(int threads, double cohesion, double gravity, double duration) {
  const double r = 0.005;
  solver::Material mat = stiff_material(2e7, 5e6);
  mat.beta = 1.002;
  mat.cohesion = cohesion;
  mat.dashpot_ratio = 0.1;
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int block = a.division_index("block");
  const int platen = a.division_index("platen");
  const int bottom = a.support_index("platen_bottom");
  const int top = a.support_index("platen_top");
  const int nx = 20, nz = 30;
  const double h = std::sqrt(3.0) * r;
  for (int k = -1; k <= nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const bool is_platen = k < 0 || k == nz;
      a.add(2 * r * (i + 0.5 * ((k + 2) % 2)), h * k, r, is_platen ? platen : block,
            k < 0 ? bottom : (k == nz ? top : 0));
    }
  a.joints.push_back({block, platen, solver::JointKind::none});
  model.materials = {mat, mat};
  model.loads.gravity = gravity;
  model.loads.supports = {{}, {solver::SupportMotion::Kind::constant_velocity, 0.0, -0.5}};
  model.settings.threads = threads;
  model.settings.duration = duration;
  model.name = "compressed block";
  model.scenario_text = "name: compressed block\n";
  return model;
}

}  // namespace mdem::fixtures
