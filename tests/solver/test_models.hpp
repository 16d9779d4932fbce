// Small hand-built models shared by the solver tests.
#pragma once
#include <cmath>
#include <vector>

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

// Two free discs of radius r on one pore-spring, centres `spacing` apart along x (≥ 2r: a gap,
// so the element springs stay apart at small amplitude). Divisions a and b (the same name for
// one division); a different-division pair takes the joint given.
inline solver::Model two_discs(double r, double spacing, const solver::Material& ma, const solver::Material& mb,
                               bool one_division, solver::JointKind joint = solver::JointKind::none) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int da = a.division_index("a");
  const int db = one_division ? da : a.division_index("b");
  a.add(0.0, 0.0, r, da);
  a.add(spacing, 0.0, r, db);
  model.materials = one_division ? std::vector<solver::Material>{ma} : std::vector<solver::Material>{ma, mb};
  if (!one_division) a.joints.push_back({da, db, joint});
  model.loads.gravity = 0.0;
  return model;
}

// A bonded block of 8 + 7 discs (radius r) resting on a plane of fixed, overlapping small discs
// (one support group "ground", so they never push each other), spaced r/16: the plane's bumps
// tilt contact normals by at most asin((r/32)/(1.25 r)) = 1.4°, a geometric friction of ±0.025
// on top of μ_c. Tilting by θ is done by turning gravity: g·cos θ normal to the plane and
// g·sin θ along it as a constant body acceleration (eq. 8–9). Block discs come after the plane's.
inline constexpr int kPlaneDiscs = 560;
inline solver::Model block_on_plane(double theta, double mu, double r = 0.005) {
  const double g = 9.80665;
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int plane = a.division_index("plane");
  const int block = a.division_index("block");
  const int ground = a.support_index("ground");
  const double rp = r / 4.0, s = r / 16.0;
  for (int i = 0; i < kPlaneDiscs; ++i) a.add(-0.02 + s * i, 0.0, rp, plane, ground);
  const double z0 = r + rp;  // each bottom disc sits above a plane disc, touching it
  for (int i = 0; i < 8; ++i) a.add(2.0 * r * i, z0, r, block);
  for (int i = 0; i < 7; ++i) a.add(2.0 * r * i + r, z0 + std::sqrt(3.0) * r, r, block);
  solver::Material m = stiff_material(1e7, 1e7);
  m.contact_friction = mu;
  m.dashpot_ratio = 0.3;
  model.materials = {m, m};  // plane and block: no joint, so only element springs act between them
  model.loads.gravity = g * std::cos(theta);
  model.loads.ground.apply = solver::MotionApply::body;
  model.loads.ground.x.dt = 1.0;
  // Body load is −m·a_g: a_g = −g·sin θ pushes the block towards +x, down the slope.
  model.loads.ground.x.acc.assign(10, -g * std::sin(theta));
  model.loads.ground.x.vel.assign(10, 0.0);
  model.loads.ground.x.disp.assign(10, 0.0);
  return model;
}

// A bonded nx × nz lattice block of radius-r discs standing on a row of `ground` support discs
// of the same division (so the bottom row is bonded to them), with the given ground motion.
inline solver::Model block_on_ground(int nx, int nz, double r, const solver::Material& mat) {
  solver::Model model;
  auto& a = model.assembly;
  a.thickness = 0.1;
  const int div = a.division_index("block");
  const int ground = a.support_index("ground");
  const double h = std::sqrt(3.0) * r;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i < nx; ++i) a.add(2.0 * r * (i + 0.5 * (k % 2)), h * k, r, div, k == 0 ? ground : 0);
  model.materials = {mat};
  model.loads.gravity = 0.0;
  return model;
}

// A ground acceleration a(t) = A·sin(2πf t) sampled at dt, with v and u the exact integrals of
// its linear interpolation from rest (as records::integrate makes them, so that the solver's
// cubic u(t) is continuous across samples).
inline solver::SampledMotion sine_motion(double amplitude, double frequency, double dt, double duration) {
  solver::SampledMotion m;
  m.dt = dt;
  const double w = 2.0 * std::acos(-1.0) * frequency;
  const auto n = static_cast<std::size_t>(duration / dt) + 2;
  for (std::size_t k = 0; k < n; ++k) m.acc.push_back(amplitude * std::sin(w * dt * static_cast<double>(k)));
  m.vel.assign(n, 0.0);
  m.disp.assign(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) {
    m.vel[k] = m.vel[k - 1] + 0.5 * dt * (m.acc[k - 1] + m.acc[k]);
    m.disp[k] = m.disp[k - 1] + dt * m.vel[k - 1] + dt * dt * (2.0 * m.acc[k - 1] + m.acc[k]) / 6.0;
  }
  return m;
}
}  // namespace mdem::fixtures
