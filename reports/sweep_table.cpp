// sweep.h5 and sweep.csv (reports/sweep_table.hpp): one column table drives the writer, the
// reader and the CSV, so the three cannot disagree on a name, a unit or the order.
#include "reports/sweep_table.hpp"

#include <charconv>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <variant>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "reports/report_parts.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

constexpr const char* sweep_format = "mdem-sweep";
constexpr int64_t sweep_version = 1;

// One column of the table: its dataset /runs/<name>, units, description and the field of
// SweepRow it holds. Listed in the order of SweepRow's fields (the CSV's order).
struct Column {
  const char* name;
  const char* units;
  const char* description;
  std::variant<std::string SweepRow::*, double SweepRow::*, int SweepRow::*, bool SweepRow::*> field;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> cols{
      {"record", "", "the record's name (file stem)", &SweepRow::record},
      {"im", "im_unit (root attr)", "intensity measure of the run", &SweepRow::im},
      {"level", "", "the intensity level as asked (a scale factor or an IM value, docs/sweep.md)", &SweepRow::level},
      {"seed", "", "packing seed of the run (a whole number)", &SweepRow::seed},
      {"max_drift", "1", "peak |top drift| / height (a ratio, not %)", &SweepRow::max_drift},
      {"residual_drift", "1", "|top drift| / height at the end of the run (a ratio)", &SweepRow::residual_drift},
      {"damage_index", "1", "fraction of broken pore-springs (reports::summarize)", &SweepRow::damage_index},
      {"peak_base_shear", "N", "peak |base shear|", &SweepRow::peak_base_shear},
      {"damage_state", "", "none | slight | moderate | extensive | collapse (reports/damage.hpp)",
       &SweepRow::damage_state},
      {"collapse", "", "1 collapsed by the sweep's collapse_definition (root attr), 0 not", &SweepRow::collapse},
      {"status", "", "finished | unstable | failed", &SweepRow::status},
      {"wall_time", "s", "wall-clock time of the run", &SweepRow::wall_time},
      {"run", "", "the run's run.h5, relative to the sweep folder", &SweepRow::run},
  };
  return cols;
}

std::string iso_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// Shortest text that reads back to the same double.
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

std::string csv_text(const SweepTable& table) {
  std::string out;
  for (std::size_t c = 0; c < columns().size(); ++c) {
    if (c) out += ',';
    out += columns()[c].name;
  }
  out += '\n';
  for (const SweepRow& row : table.rows) {
    for (std::size_t c = 0; c < columns().size(); ++c) {
      if (c) out += ',';
      std::visit(
          [&](auto member) {
            const auto& v = row.*member;
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, std::string>) out += csv_field(v);
            else if constexpr (std::is_same_v<V, double>) out += number_text(v);
            else out += std::to_string(static_cast<int64_t>(v));
          },
          columns()[c].field);
    }
    out += '\n';
  }
  return out;
}

void write_h5(const std::string& path, const SweepTable& table) {
  h5::File f(path, h5::File::Mode::create);
  f.attr("/", "format", std::string(sweep_format));
  f.attr("/", "version", sweep_version);
  f.attr("/", "scenario", table.scenario);
  f.attr("/", "intensity_measure", table.intensity_measure);
  f.attr("/", "im_unit", table.im_unit);
  f.attr("/", "period", table.period);
  f.attr("/", "collapse_definition", table.collapse_definition);
  f.attr("/", "created", iso_now());
  f.group("/runs");
  for (const Column& col : columns()) {
    const std::string p = std::string("/runs/") + col.name;
    std::visit(
        [&](auto member) {
          using V = std::decay_t<decltype(SweepRow{}.*member)>;
          if constexpr (std::is_same_v<V, std::string>) {
            std::vector<std::string> v;
            for (const SweepRow& r : table.rows) v.push_back(r.*member);
            f.write_strings(p, v);
          } else if constexpr (std::is_same_v<V, bool>) {
            std::vector<int64_t> v;
            for (const SweepRow& r : table.rows) v.push_back(r.*member ? 1 : 0);
            f.write(p, v);
          } else {
            std::vector<double> v;
            for (const SweepRow& r : table.rows) v.push_back(static_cast<double>(r.*member));
            f.write(p, v);
          }
        },
        col.field);
    f.attr(p, "units", std::string(col.units));
    f.attr(p, "description", std::string(col.description));
  }
  f.close();
}

}  // namespace

void write_sweep_table(const std::string& dir, const SweepTable& table) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the sweep folder (" + ec.message() + ")");
  const std::string h5_path = (fs::path(dir) / "sweep.h5").string();
  const std::string tmp = h5_path + ".partial";
  try {
    write_h5(tmp, table);
  } catch (const h5::Error& e) {
    fs::remove(tmp, ec);
    throw InputError(h5_path + ": cannot write (" + e.what() + ")");
  }
  fs::rename(tmp, h5_path, ec);
  if (ec) throw InputError(h5_path + ": cannot write (" + ec.message() + ")");
  write_atomically((fs::path(dir) / "sweep.csv").string(), csv_text(table));
}

SweepTable read_sweep_table(const std::string& dir_or_file) {
  std::error_code ec;
  const std::string path =
      fs::is_directory(dir_or_file, ec) ? (fs::path(dir_or_file) / "sweep.h5").string() : dir_or_file;
  auto fail = [&](const std::string& what) -> void { throw InputError(path + ": " + what); };
  if (!fs::exists(path, ec)) fail("cannot open: no such file");
  if (!h5::is_hdf5(path)) fail("not an HDF5 file");
  h5::File f;
  try {
    f.open(path, h5::File::Mode::read);
  } catch (const h5::Error&) {
    fail("cannot open as HDF5 (damaged or still being written?)");
  }
  const std::optional<std::string> format = f.attr_string("/", "format");
  if (format != sweep_format)
    fail("not an mdem sweep (attribute format is " + (format ? "\"" + *format + "\"" : std::string("absent")) +
         ", expected \"mdem-sweep\")");
  if (const auto v = f.attr_int("/", "version"); v && *v > sweep_version)
    fail("sweep format version " + std::to_string(*v) + " is newer than this mdem reads (" +
         std::to_string(sweep_version) + ")");

  SweepTable t;
  auto s = [&](const char* n, std::string& out) {
    if (auto v = f.attr_string("/", n)) out = *v;
  };
  s("scenario", t.scenario);
  s("intensity_measure", t.intensity_measure);
  s("im_unit", t.im_unit);
  s("collapse_definition", t.collapse_definition);
  if (auto v = f.attr_double("/", "period")) t.period = *v;

  std::size_t rows = 0;
  const char* first = nullptr;
  for (const Column& col : columns()) {
    const std::string p = std::string("/runs/") + col.name;
    if (!f.exists(p)) fail("missing dataset " + p);
    try {
      std::visit(
          [&](auto member) {
            using V = std::decay_t<decltype(SweepRow{}.*member)>;
            std::vector<V> values;
            if constexpr (std::is_same_v<V, std::string>) {
              values = f.read_strings(p);
            } else {
              for (double d : f.read<double>(p)) values.push_back(static_cast<V>(d));
            }
            if (!first) {
              first = col.name;
              rows = values.size();
              t.rows.resize(rows);
            } else if (values.size() != rows) {
              fail(p + " has " + std::to_string(values.size()) + " rows, /runs/" + first + " has " +
                   std::to_string(rows) + ": columns of unequal length");
            }
            for (std::size_t k = 0; k < rows; ++k) t.rows[k].*member = values[k];
          },
          col.field);
    } catch (const h5::Error& e) {
      fail(e.what());
    }
  }
  return t;
}

}  // namespace mdem::reports
