// Physical constants shared by every library (vocabulary only: no code that links).
#pragma once

namespace mdem {

// Standard gravity g_n [m/s²] (3rd CGPM, 1901): the "g" of record headers and input files,
// the default gravity of a model, and the unit of spectra plotted in g.
inline constexpr double standard_gravity = 9.80665;

}  // namespace mdem
