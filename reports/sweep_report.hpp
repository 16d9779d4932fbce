// `mdem report DIR/` for a record sweep (issue 18): IDA curves with their 16/50/84 % fractiles,
// a lognormal fragility per damage state (reports/fragility.hpp), the runs' table with links to
// their own reports; DIR/report.html, DIR/sweep_summary.json, figures/ (docs/report.md, "Sweeps").
#pragma once
#include <array>
#include <string>
#include <vector>

#include "reports/fragility.hpp"
#include "reports/sweep_table.hpp"

namespace mdem::reports {

// Rank of a damage_state of sweep.h5: none 0, slight 1, moderate 2, extensive 3 (reports/damage.hpp
// calls it severe: the same rank), collapse 4; -1 for anything else.
int damage_rank(const std::string& state);

// The states a fragility is fitted for, in rank order. A run reaches state k when it collapsed
// (the `collapse` column) or, for k below collapse, when damage_rank(damage_state) >= k.
inline constexpr std::array<const char*, 4> fragility_states{"slight", "moderate", "extensive", "collapse"};
bool reaches(const SweepRow& row, int rank);

// A run counts in the IDA and the fits when it finished, or when it stopped but the sweep
// called it collapsed (the collapse detector stops a run); failed and unstable runs that did not
// collapse are left out and listed.
bool counts(const SweepRow& row);

// The p-fractile of values in which +inf stands for a collapsed run: with a share c of them, a
// fractile p > 1 − c is collapse (+inf); below, it is the p/(1 − c) fractile of the finite values
// (type 7 of Hyndman & Fan: linear between order statistics, h = (m−1)·q). NaN for no values.
double counted_fractile(std::vector<double> values, double p);

// One stripe of the IDA: the counted runs of one `level`, their mean IM, and the 16/50/84 %
// fractiles of max drift and damage index across them, a collapsed run counting as +inf.
struct IdaStripe {
  double level = 0.0, im = 0.0;
  int runs = 0, collapsed = 0;
  std::array<double, 3> drift{}, damage_index{};  // ratios; +inf where the fractile is collapse
};
inline constexpr std::array<double, 3> ida_fractiles{0.16, 0.50, 0.84};
std::vector<IdaStripe> ida_stripes(const SweepTable& table);

// The fragility of each of fragility_states: the fit over the counted runs (each at its own IM)
// and the observed fraction per level (at the level's mean IM), for the figure.
struct StateFragility {
  std::string state;
  FragilityFit fit;
  std::vector<FragilityGroup> observed;
};
// Throws mdem::InputError "FILE: /runs/damage_state: ..." for a counted run whose damage_state
// is none of the states.
std::vector<StateFragility> fit_sweep(const SweepTable& table, const std::string& file);

// True when `path` is a folder that holds sweep.h5, or an HDF5 file whose root attribute format
// is "mdem-sweep".
bool is_sweep_input(const std::string& path);

// Reads the sweep (a folder or its sweep.h5) and writes outdir/report.html,
// outdir/sweep_summary.json and outdir/figures/{ida_drift,ida_damage_index,fragility_<state>}.{png,svg},
// the two text files under a temporary name then renamed. Throws mdem::InputError naming the
// file for unreadable input and for an output folder that cannot be written.
void generate_sweep_report(const std::string& sweep, const std::string& outdir);

}  // namespace mdem::reports
