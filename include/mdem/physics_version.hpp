// The version of the physics: change it whenever a law in solver/laws (or what the calibration
// derives from a mix) changes, so that cached calibrations and calibration journals made with the
// old laws are not reused (app material cache, calibrate/journal.cpp).
#pragma once

namespace mdem {

// 1: the paper's one-step pore-spring break; 2: softening pore-springs regularised by G_f; 3: the
// shear of a pair acts at the middle of the gap (laws/relative_motion.hpp), steel bars (laws/steel_bar.hpp);
// 4: pre-peak non-linearity of pore-springs in compression (laws/pore_spring.hpp), ε_c1 fitted
// with --fit-strain-at-peak; 5: ε_c1 fitted by default (calibration stage 6 on (κ, ρ), k = 1.05);
// 6: the compressive plateau is plastic (crushing shortens a spring for good and dissipates).
inline constexpr int kPhysicsVersion = 6;

}  // namespace mdem
