// Plane-section (Bernoulli) analysis of a rectangular RC section under constant axial load: the
// nominal flexural strength M_n that the DEM pushover results are checked against (issue 14,
// item 4; docs/validation.md, "Section analysis"). Independent of the solver: standard library only.
#pragma once
#include <vector>

namespace mdem::validation {

// Reinforcing steel: bilinear with linear hardening, the same in tension and compression.
struct SteelGrade {
  double E = 200e9;          // Young's modulus [Pa]
  double fy = 500e6;         // yield strength [Pa]
  double fu_over_fy = 1.08;  // f_u / f_y [-] (B500B); 1 gives elastic–perfectly plastic steel
  double eps_u = 0.05;       // rupture strain [-]; the hardening runs from (f_y/E, f_y) to (eps_u, f_u)

  // σ(ε) [Pa], an odd function of the strain (tension and compression alike): E·ε up to f_y/E,
  // then linear to f_u at eps_u; 0 beyond ±eps_u (the bar has ruptured).
  double stress(double strain) const;
};

// The concrete's stress block (EN 1992-1-1 §3.1.7).
enum class ConcreteBlock {
  parabola_rectangle,  // §3.1.7(1), eq. 3.17–3.18
  rectangular,         // §3.1.7(3), λ = 0.8, η = 1 (f_ck ≤ 50 MPa)
};

struct Concrete {
  double fc = 30e6;        // compressive strength, used directly (no partial factors, no α_cc) [Pa]
  double eps_c2 = 0.002;   // strain at which the parabola reaches f_c [-] (EC2 table 3.1, f_ck ≤ 50)
  double eps_cu2 = 0.0035; // ultimate compressive strain [-] (table 3.1, f_ck ≤ 50 MPa)
  double n = 2.0;          // exponent of the parabola [-] (table 3.1, f_ck ≤ 50 MPa)
  ConcreteBlock block = ConcreteBlock::parabola_rectangle;

  // σ(ε) [Pa], compression positive; 0 in tension (no tensile strength).
  // parabola_rectangle: eq. 3.17 σ = f_c·[1 − (1 − ε/ε_c2)^n] for 0 ≤ ε < ε_c2, eq. 3.18 σ = f_c
  //   from ε_c2 on.
  // rectangular: η·f_c where ε ≥ (1 − λ)·ε_cu2, 0 below. With the extreme fibre at ε_cu2 that is
  //   §3.1.7(3)'s block exactly (η·f_c over the depth λ·x); at smaller top strains it is this law's
  //   reading of the block, meaningful only near the ultimate, which is where M_n is taken.
  // Neither is defined beyond ε_cu2; the analysis never goes there.
  double stress(double strain) const;
};

struct BarLayer {
  double depth;  // from the compressed face to the bars' axis [m]
  double area;   // steel area of the layer [m²]
};

struct RectSection {
  double depth;  // h: the section's dimension in the bending direction [m]
  double width;  // b: the other dimension [m]
  std::vector<BarLayer> bars;
};

// One state of the section; strains are compression positive unless said otherwise.
struct SectionPoint {
  double curvature;         // φ [1/m]; the strain at depth y is top_strain − φ·y
  double neutral_axis;      // x = top_strain/φ, depth of zero strain below the compressed face [m];
                            // beyond h when the whole section is compressed, +∞ when φ = 0
  double moment;            // about the section's mid-depth, positive compressing the top [N·m]
  double axial;             // the section's axial force in that state, compression positive [N]
  double top_strain;        // strain of the extreme compressed fibre [-]
  double max_steel_strain;  // the largest tensile strain of any bar, TENSION positive so that it
                            // compares with eps_u directly; negative when every bar is compressed
};

// The concrete of a b × h rectangle at a top strain and a curvature: the resultant of its
// compressive stresses [N] and that resultant's depth below the compressed face [m] (0 when the
// resultant is 0). For a compression zone of depth x inside the section, force = α·f_c·b·x and
// centroid_depth = β·x with EC2's stress-block factors α and β.
struct ConcreteForce {
  double force;
  double centroid_depth;
};
ConcreteForce concrete_force(const Concrete& concrete, double width, double depth, double top_strain,
                             double curvature);

// The state at a given extreme-fibre compressive strain (0 ≤ top_strain ≤ eps_cu2) in which the
// section's axial force equals the compressive axial load N ≥ 0 (applied at mid-depth): the
// curvature is found by bisection to machine precision (the axial force falls monotonically with
// the curvature at a fixed top strain). Throws std::domain_error when no such state exists: N is
// more than the section carries at that top strain, or equilibrium would need a ruptured bar.
SectionPoint section_at_top_strain(const RectSection& section, const Concrete& concrete,
                                   const SteelGrade& steel, double N, double top_strain);

// The nominal strength M_n: the largest moment on the moment–curvature curve, from the uncracked
// start (φ = 0) up to the first of two limits: the extreme fibre at eps_cu2 (concrete crushing) or
// the deepest bar at eps_u (rupture). Returns the point where it is reached.
SectionPoint nominal_strength(const RectSection& section, const Concrete& concrete,
                              const SteelGrade& steel, double N);

// The moment–curvature curve up to that limit: `points` (≥ 2) states at top strains evenly spaced
// from the smallest one that carries N (uniform strain, φ = 0) to the limit, in that order.
std::vector<SectionPoint> moment_curvature(const RectSection& section, const Concrete& concrete,
                                           const SteelGrade& steel, double N, int points = 100);

}  // namespace mdem::validation
