// sweep.yaml (see sweep_file.hpp, docs/sweep.md).
#include "app/sweep_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/input_ranges.hpp"
#include "app/run_command.hpp"
#include "app/scenario.hpp"
#include "app/yaml_reader.hpp"
#include "mdem/constants.hpp"
#include "mdem/input_error.hpp"
#include "records/response_spectrum.hpp"
#include "records/scaling.hpp"

namespace mdem::app {
namespace {

namespace fs = std::filesystem;
using D = Dimension;

// The keys of load.ground_motion that say how a record file is read: a record of a sweep may
// carry them; the scenario's own are replaced by the record's.
constexpr std::array<const char*, 6> kReaderKeys = {"format", "unit", "dt", "column", "resample", "baseline"};
// Replaced in every run's copy: the record and its scaling are the sweep's.
constexpr std::array<const char*, 3> kRecordKeys = {"file", "scale", "scale_to_pga"};

bool is_one_of(const std::string& key, const auto& list) {
  return std::find(list.begin(), list.end(), key) != list.end();
}

std::string absolute_from(const fs::path& folder, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : folder / p).lexically_normal().string();
}

// The scenario's load.ground_motion with the record's file and reader keys in place of its own
// and no scaling.
YAML::Node ground_motion_of(const YAML::Node& scenario, const SweepRecord& record) {
  YAML::Node gm(YAML::NodeType::Map);
  for (const auto& kv : scenario["load"]["ground_motion"]) {
    const std::string key = kv.first.as<std::string>();
    if (!is_one_of(key, kRecordKeys) && !is_one_of(key, kReaderKeys)) gm[key] = kv.second;
  }
  gm["file"] = record.path;
  for (const auto& [key, value] : record.keys) gm[key] = value;
  return gm;
}

// The acceleration a ground_motion map gives, read as a run reads it. `name` stands for the
// text in messages.
records::TimeSeries read_motion(const YAML::Node& gm, const std::string& name) {
  YAML::Node doc(YAML::NodeType::Map);
  doc["load"]["ground_motion"] = gm;
  YAML::Emitter out;
  out << doc;
  return read_ground_motion(Node::load_string(out.c_str(), name)["load"]["ground_motion"]);
}

double intensity(const records::TimeSeries& acc, IntensityMeasure m, double period) {
  if (m == IntensityMeasure::pga) return records::peak_abs(acc) / standard_gravity;
  const double periods[] = {period};
  return records::response_spectrum(acc, periods, 0.05).psa[0] / standard_gravity;
}

std::string level_text(double g) { return fmt::format("{:g}", g); }

void read_record_entry(const Node& entry, const Node* file_node, const std::string& file,
                       const std::vector<std::pair<std::string, std::string>>& keys, SweepSpec& spec,
                       std::set<std::string>& names) {
  const Node& at = file_node ? *file_node : entry;
  SweepRecord r;
  r.path = fs::absolute(at.resolve_path(file)).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(r.path, ec)) at.fail("record file not found: " + r.path + " (paths are relative to this file's folder)");
  r.name = fs::path(r.path).stem().string();
  if (!names.insert(r.name).second)
    at.fail("expected records with different file names (a run's folder is named after its record), got \"" +
            r.name + "\" twice");
  r.keys = keys;
  spec.records.push_back(std::move(r));
}

std::vector<std::pair<std::string, std::string>> reader_keys(const Node& map) {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& [key, value] : map.entries())
    if (is_one_of(key, kReaderKeys)) {
      if (!value.is_scalar()) value.fail("expected a single value, as load.ground_motion." + key + " takes");
      keys.emplace_back(key, value.text());
    }
  return keys;
}

void read_records(const Node& recs, SweepSpec& spec) {
  std::set<std::string> names;
  const auto allowed = [](const Node& map, const char* first) {
    map.allow_only({first, "format", "unit", "dt", "column", "resample", "baseline"});
  };
  if (recs.is_sequence()) {
    const auto items = recs.items();
    if (items.empty()) recs.fail("expected at least one record file");
    for (const Node& item : items) {
      if (item.is_scalar()) {
        read_record_entry(item, nullptr, item.text(), {}, spec, names);
      } else if (item.is_map()) {
        allowed(item, "file");
        const Node f = item["file"];
        read_record_entry(item, &f, f.text(), reader_keys(item), spec, names);
      } else {
        item.fail("expected a record file, or {file: F, unit: g, dt: 0.01 s, ...}");
      }
    }
  } else if (recs.is_map()) {
    allowed(recs, "folder");
    const Node f = recs["folder"];
    const fs::path folder = fs::absolute(f.resolve_path(f.text())).lexically_normal();
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) f.fail("folder not found: " + folder.string());
    // Record files in name order (the rows' order does not depend on the file system's); notes
    // (.md), hidden files and sub-folders are not records.
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
      const std::string n = e.path().filename().string();
      if (!e.is_regular_file() || n.empty() || n[0] == '.' || e.path().extension() == ".md") continue;
      files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) f.fail("expected record files in " + folder.string() + ", found none");
    // The folder's reader keys are for its text records; an AT2 file states its own unit and step.
    const auto keys = reader_keys(recs);
    for (const std::string& file : files) {
      const std::string ext = fs::path(file).extension().string();
      read_record_entry(f, &f, file, ext == ".AT2" || ext == ".at2" ? decltype(keys){} : keys, spec, names);
    }
  } else {
    recs.fail("expected a list of record files, or {folder: F}");
  }
}

}  // namespace

std::string measure_name(IntensityMeasure m) { return m == IntensityMeasure::pga ? "PGA" : "Sa(T1,5%)"; }

SweepSpec read_sweep_file(const std::string& path) {
  const Node root = Node::load_file(path);
  root.allow_only({"scenario", "records", "intensity", "seeds", "duration", "collapse", "checkpoint_every"});
  SweepSpec spec;
  spec.file = path;

  const Node sc = root["scenario"];
  spec.scenario_as_given = sc.text();
  spec.scenario = fs::absolute(sc.resolve_path(sc.text())).lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(spec.scenario, ec))
    sc.fail("scenario file not found: " + spec.scenario + " (paths are relative to this file's folder)");
  {
    const Node s = Node::load_file(spec.scenario);
    const bool record = s.has("load") && s["load"].is_map() && s["load"].has("ground_motion") &&
                        s["load"]["ground_motion"].is_map() && s["load"]["ground_motion"].has("kind") &&
                        s["load"]["ground_motion"]["kind"].text() == "record";
    if (!record)
      sc.fail("expected a scenario driven by a recorded ground motion (load.ground_motion with kind: record), got " +
              spec.scenario);
  }

  const Node im = root["intensity"];
  im.allow_only({"measure", "period", "period_window", "levels", "hunt"});
  spec.measure = im["measure"].choice({"PGA", "Sa"}) == "PGA" ? IntensityMeasure::pga : IntensityMeasure::sa;
  if (auto p = im.optional("period")) {
    if (spec.measure == IntensityMeasure::pga) p->fail("expected only with measure: Sa (the period of Sa(T1, 5%))");
    if (p->text() == "measured") spec.period_measured = true;
    else spec.period = p->quantity(D::time, ranges::im_period);
  } else if (spec.measure == IntensityMeasure::sa) {
    im.fail("missing required key `period` (T1 of Sa(T1, 5%), e.g. 0.5 s, or measured)");
  }
  if (auto w = im.optional("period_window")) {
    if (!spec.period_measured) w->fail("expected only with period: measured (the length of its free-vibration run)");
    spec.period_window = w->quantity(D::time, ranges::period_window);
    spec.period_window_text = w->text();
  }
  if (im.has("hunt") == im.has("levels"))
    im.fail(std::string("expected either `levels` (a list of intensities) or `hunt` ({start, step, max}), ") +
            (im.has("hunt") ? "not both" : "got neither"));
  if (auto h = im.optional("hunt")) {
    if (!h->is_map()) h->fail("expected {start: 0.1 g, step: 0.1 g, max: 2 g, fill: 2}");
    h->allow_only({"start", "step", "max", "fill"});
    SweepSpec::Hunt hunt;
    hunt.start = (*h)["start"].quantity(D::acceleration, ranges::pga) / standard_gravity;
    hunt.step = (*h)["step"].quantity(D::acceleration, ranges::pga) / standard_gravity;
    hunt.max = (*h)["max"].quantity(D::acceleration, ranges::pga) / standard_gravity;
    if (hunt.max < hunt.start) (*h)["max"].fail("expected at least start (" + (*h)["start"].text() + ")");
    if ((hunt.max - hunt.start) / hunt.step > 1000)
      (*h)["step"].fail("expected at most 1000 steps from start to max, got " + fmt::format("{:.0f}", (hunt.max - hunt.start) / hunt.step));
    if (auto f = h->optional("fill")) {
      const int64_t n = f->integer(0, 20);
      hunt.fill = static_cast<int>(n);
    }
    spec.hunt = hunt;
  }
  const Node levels = spec.hunt ? im : im["levels"];
  if (!spec.hunt && (!levels.is_sequence() || levels.items().empty()))
    levels.fail("expected a list of intensities, e.g. [0.1 g, 0.2 g, 0.4 g]");
  for (const Node& l : spec.hunt ? std::vector<Node>{} : levels.items()) {
    const double g = l.quantity(D::acceleration, ranges::pga) / standard_gravity;
    for (double earlier : spec.levels)
      if (level_text(earlier) == level_text(g)) l.fail("expected each level once, got " + l.text() + " again");
    spec.levels.push_back(g);
  }

  if (auto s = root.optional("seeds")) {
    if (!s->is_sequence() || s->items().empty()) s->fail("expected a list of packing seeds, e.g. [1, 2, 3]");
    spec.seeds.clear();
    for (const Node& item : s->items()) {
      const int64_t seed = item.integer(0, 2147483647);
      if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) != spec.seeds.end())
        item.fail("expected each seed once, got " + item.text() + " again");
      spec.seeds.push_back(static_cast<int>(seed));
    }
  }
  if (auto d = root.optional("duration")) {
    d->quantity(D::time, ranges::run_duration);
    spec.duration = d->text();
  }
  if (auto c = root.optional("collapse")) {
    if (!c->is_map()) c->fail("expected {drift: 10 %}");
    c->allow_only({"drift"});
    spec.collapse_drift = (*c)["drift"].quantity(D::dimensionless, ranges::drift);
  }
  if (auto c = root.optional("checkpoint_every")) {
    int64_t steps = 0;
    double seconds = 0.0;
    try {
      parse_checkpoint_every(c->text(), &steps, &seconds);
    } catch (const InputError& e) {
      std::string what = e.what();
      const std::string prefix = "--checkpoint-every: ";
      if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
      c->fail(what);
    }
    spec.checkpoint_every = c->text();
  }

  // Records last: each is read as the scenario reads its record, so that a bad file or key stops
  // the sweep here, at its entry.
  const Node recs = root["records"];
  read_records(recs, spec);
  const YAML::Node scenario = YAML::LoadFile(spec.scenario);
  const std::vector<Node> items = recs.is_sequence() ? recs.items() : std::vector<Node>{};
  for (std::size_t k = 0; k < spec.records.size(); ++k) {
    SweepRecord& r = spec.records[k];
    const Node& at = items.empty() ? recs["folder"] : items[k];
    try {
      // A period still to be measured: the record is read (and checked) now, its Sa later.
      r.im_unscaled = intensity(read_motion(ground_motion_of(scenario, r), r.name),
                                spec.period_measured ? IntensityMeasure::pga : spec.measure, spec.period);
    } catch (const InputError& e) {
      std::string what = e.what();
      const auto key = what.find("load.ground_motion");
      at.fail(r.name + ", read as the scenario's " + (key == std::string::npos ? what : what.substr(key)));
    }
    if (!(r.im_unscaled > 0.0) || !std::isfinite(r.im_unscaled))
      at.fail(r.name + ": expected a record that shakes (its " + measure_name(spec.measure) + " is " +
              fmt::format("{:g}", r.im_unscaled) + " g), which no factor scales to a level");
  }
  return spec;
}

namespace {

// The scenario as a YAML tree with its material paths made absolute (a copy lives elsewhere).
YAML::Node scenario_with_absolute_paths(const SweepSpec& spec) {
  const fs::path folder = fs::path(spec.scenario).parent_path();
  YAML::Node root = YAML::LoadFile(spec.scenario);
  if (root["materials"] && root["materials"].IsMap())
    for (auto kv : root["materials"]) {
      YAML::Node v = kv.second;
      if (v.IsScalar()) root["materials"][kv.first.as<std::string>()] = absolute_from(folder, v.as<std::string>());
      else if (v.IsMap() && v["file"] && v["file"].IsScalar()) v["file"] = absolute_from(folder, v["file"].as<std::string>());
    }
  return root;
}

std::string emitted(const YAML::Node& root) {
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

std::string period_run_text(const SweepSpec& spec) {
  YAML::Node root = scenario_with_absolute_paths(spec);
  const std::string scenario_name = root["name"] ? root["name"].as<std::string>() : fs::path(spec.scenario).stem().string();
  root["name"] = "sweep period run: free vibration after a ground pulse (scenario: " + scenario_name + ")";
  YAML::Node gm(YAML::NodeType::Map);
  gm["apply"] = "support";
  gm["kind"] = "sine";
  gm["amplitude"] = "0.05 g";
  gm["period"] = "20 ms";
  gm["cycles"] = 1;
  root["load"]["ground_motion"] = gm;
  root["seed"] = spec.seeds.front();
  root["duration"] = spec.period_window_text;
  return "# mdem sweep " + fs::path(spec.file).filename().string() + ": T1 of " + fs::path(spec.scenario).filename().string() +
         " from its free vibration after a one-cycle ground pulse\n" + emitted(root);
}

double free_vibration_period(const std::vector<double>& time, const std::vector<double>& top) {
  const std::size_t n = std::min(time.size(), top.size());
  if (n < 4) throw InputError("intensity.period: measured: the free-vibration run wrote " + std::to_string(n) + " samples; expected more");
  const double t0 = time.front() + 0.1 * (time[n - 1] - time.front());
  std::size_t first = 0;
  while (first < n && time[first] < t0) ++first;
  double mean = 0.0;
  for (std::size_t k = first; k < n; ++k) mean += top[k];
  mean /= static_cast<double>(n - first);
  std::vector<double> up;  // times of upward crossings of the mean, interpolated
  for (std::size_t k = first + 1; k < n; ++k) {
    const double a = top[k - 1] - mean, b = top[k] - mean;
    if (a < 0.0 && b >= 0.0) up.push_back(time[k - 1] + (time[k] - time[k - 1]) * (-a / (b - a)));
  }
  if (up.size() < 3)
    throw InputError(fmt::format("intensity.period: measured: the top of the structure crossed its mean {} time(s) upwards "
                                 "in {:g} s of free vibration; expected at least 3 (a longer period_window, or give T1)",
                                 up.size(), time[n - 1] - t0));
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

void set_period(SweepSpec& spec, double period) {
  spec.period = period;
  const YAML::Node scenario = YAML::LoadFile(spec.scenario);
  for (SweepRecord& r : spec.records) r.im_unscaled = intensity(read_motion(ground_motion_of(scenario, r), r.name), spec.measure, period);
}

SweepRun sweep_run(const SweepSpec& spec, std::size_t record, double level, int seed) {
  return {spec.records[record].name + "_l" + level_text(level) + "_s" + std::to_string(seed), record, level, seed};
}

std::vector<SweepRun> sweep_runs(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  const std::vector<double> levels = spec.hunt ? std::vector<double>{spec.hunt->start} : spec.levels;
  for (std::size_t r = 0; r < spec.records.size(); ++r)
    for (double level : levels)
      for (int seed : spec.seeds) runs.push_back(sweep_run(spec, r, level, seed));
  return runs;
}

std::optional<double> next_hunt_level(const SweepSpec::Hunt& hunt, const std::vector<std::pair<double, bool>>& so_far) {
  std::size_t first_collapse = so_far.size();
  for (std::size_t k = 0; k < so_far.size(); ++k)
    if (so_far[k].second) {
      first_collapse = k;
      break;
    }
  if (first_collapse == so_far.size()) {  // hunting: the next step up, as a multiple (no drift of sums)
    const double next = hunt.start + static_cast<double>(so_far.size()) * hunt.step;
    if (next > hunt.max * (1 + 1e-9)) return std::nullopt;
    return next;
  }
  const std::size_t fills = so_far.size() - first_collapse - 1;
  if (static_cast<int>(fills) >= hunt.fill) return std::nullopt;
  double hi = 0.0, lo = 0.0;
  bool any = false;
  for (const auto& [level, collapsed] : so_far)
    if (collapsed && (!any || level < hi)) hi = level, any = true;
  for (const auto& [level, collapsed] : so_far)
    if (!collapsed && level < hi) lo = std::max(lo, level);
  const double mid = 0.5 * (lo + hi);
  // Two levels that print alike name one run folder: the fill is as fine as it can be told.
  if (level_text(mid) == level_text(lo) || level_text(mid) == level_text(hi)) return std::nullopt;
  return mid;
}

PreparedRun prepare_run(const SweepSpec& spec, const SweepRun& run) {
  const SweepRecord& record = spec.records[run.record];
  const double level = run.level;
  YAML::Node root = scenario_with_absolute_paths(spec);
  PreparedRun out;
  YAML::Node gm = ground_motion_of(root, record);
  if (spec.measure == IntensityMeasure::pga) {
    gm["scale_to_pga"] = level_text(level) + " g";
    out.scaling = "scale_to_pga: " + level_text(level) + " g";
  } else {
    const double factor = level / record.im_unscaled;
    gm["scale"] = fmt::format("{:.17g}", factor);
    out.scaling = fmt::format("scale: {:.6g} (Sa({:g} s, 5%) {} g)", factor, spec.period, level_text(level));
  }
  out.im = intensity(read_motion(gm, record.name), spec.measure, spec.period);
  root["load"]["ground_motion"] = gm;
  root["seed"] = run.seed;
  if (!spec.duration.empty()) root["duration"] = spec.duration;
  // The scenario's own name may name its own record and scaling: the run's says what it ran.
  const std::string scenario_name = root["name"] ? root["name"].as<std::string>() : fs::path(spec.scenario).stem().string();
  root["name"] = "sweep run " + run.name + ": " + fs::path(record.path).filename().string() + ", " + out.scaling +
                 ", seed " + std::to_string(run.seed) + " (scenario: " + scenario_name + ")";
  out.scenario_text = "# mdem sweep " + fs::path(spec.file).filename().string() + ": run " + run.name + " of " +
                      fs::path(spec.scenario).filename().string() + ", record " + fs::path(record.path).filename().string() +
                      ", " + out.scaling + ", seed " + std::to_string(run.seed) + "\n" + emitted(root);
  return out;
}

}  // namespace mdem::app
