// sweep.yaml → the runs of a record sweep (`mdem sweep`, docs/sweep.md): a scenario, records,
// an intensity measure with its levels, seeds, what counts as collapse. The only place that
// knows the sweep file's YAML, and the one that writes each run's scenario copy.
#pragma once
#include <string>
#include <optional>
#include <utility>
#include <vector>

namespace mdem::app {

enum class IntensityMeasure { pga, sa };

struct SweepRecord {
  std::string name;  // the file's stem: the first part of its runs' names, the record column
  std::string path;  // absolute
  // Reader keys of load.ground_motion given with the record (format, unit, dt, column,
  // resample, baseline), as written.
  std::vector<std::pair<std::string, std::string>> keys;
  double im_unscaled = 0.0;  // the record's own intensity (as the run reads it, before scaling) [g]
};

struct SweepSpec {
  std::string file;               // sweep.yaml as given
  std::string scenario;           // absolute path of the scenario
  std::string scenario_as_given;  // as written in sweep.yaml
  std::vector<SweepRecord> records;
  IntensityMeasure measure = IntensityMeasure::pga;
  double period = 0.0;            // T₁ [s] of Sa(T₁, 5%); 0 for PGA (and until measured)
  // `period: measured`: T₁ from a small-amplitude run of the structure (free vibration after a
  // one-cycle ground pulse), `period_window` long [s]; then set_period() once it is known.
  bool period_measured = false;
  double period_window = 2.0;
  std::string period_window_text = "2 s";
  std::vector<double> levels;     // target intensities [g], in the order given (empty with hunt)
  // Hunt and fill (Vamvatsikos & Cornell 2004), instead of levels: per record and seed, runs at
  // start, start + step, ... until one collapses (or max is passed), then `fill` more runs, each
  // halfway between the highest level that stood and the lowest that collapsed [g].
  struct Hunt {
    double start = 0.0, step = 0.0, max = 0.0;
    int fill = 2;
  };
  std::optional<Hunt> hunt;
  std::vector<int> seeds{1};      // packing seeds
  std::string duration;           // each run's duration as written ("2 s"); empty: the scenario's
  double collapse_drift = 0.10;   // max drift ratio beyond which a run counts as collapsed
  std::string checkpoint_every = "10min";  // passed to each run (mdem run --checkpoint-every)
};

// Reads and checks the whole file, and reads every record as the scenario's
// load.ground_motion would (so that a bad record stops the sweep before its first run). Any
// problem is an mdem::InputError "sweep.yaml:line:column: key: ...".
SweepSpec read_sweep_file(const std::string& path);

// The scenario copy of the period measurement: the structure, seed spec.seeds[0], under a
// one-cycle sine pulse of the ground (0.05 g, 20 ms) and then free vibration for
// period_window. Paths made absolute, as for the runs.
std::string period_run_text(const SweepSpec& spec);

// T₁ from that run's series (time, top displacement relative to the ground [m]): the mean time
// between upward zero crossings of the top displacement about its mean, after the pulse (the
// first 10% of the window left out). InputError when it crosses fewer than 3 times (no swing
// seen: a longer period_window, or a structure that does not sway).
double free_vibration_period(const std::vector<double>& time, const std::vector<double>& top_displacement);

// Sets T₁ and the records' own Sa(T₁, 5%) (after a measured period).
void set_period(SweepSpec& spec, double period);

// One (record, level, seed): its folder name under DIR/runs/, e.g. "ElCentro1940_IELC180_l0.3_s1".
struct SweepRun {
  std::string name;
  std::size_t record = 0;
  double level = 0.0;  // [g]
  int seed = 0;
};
SweepRun sweep_run(const SweepSpec& spec, std::size_t record, double level, int seed);
// All runs, record by record, then level, then seed: the order of the sweep table's rows. With
// hunt: the first run of each record and seed (the others follow from their outcomes).
std::vector<SweepRun> sweep_runs(const SweepSpec& spec);
// Hunt and fill: the next level of one record and seed after the runs so far (levels in the
// order they were run, and whether each collapsed), or none when the hunt is over.
std::optional<double> next_hunt_level(const SweepSpec::Hunt& hunt, const std::vector<std::pair<double, bool>>& so_far);

// The scenario copy a run runs (its record, scaling, seed and duration substituted; paths
// made absolute, so that the copy runs from its own folder), and the intensity of the scaled
// record as the run will read it [g].
struct PreparedRun {
  std::string scenario_text;
  double im = 0.0;
  std::string scaling;  // "scale_to_pga: 0.3 g" or "scale: 1.234 (Sa(0.5 s) 0.3 g)"
};
PreparedRun prepare_run(const SweepSpec& spec, const SweepRun& run);

// "PGA" or "Sa(T1,5%)", as in the sweep table.
std::string measure_name(IntensityMeasure m);

}  // namespace mdem::app
