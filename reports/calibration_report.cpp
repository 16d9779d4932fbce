// Report of a calibration's curves file (<name>.curves.h5, docs/calibration.md §9): the
// virtual tests' stress–strain curves per seed with the targets marked, and target against
// measured properties. Reads the file only; never the solver.
#include "reports/calibration_report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"
#include "reports/json.hpp"
#include "reports/plots.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

// An attribute as a number; 0 when absent (the table then shows 0 rather than failing).
double attr(const h5::File& f, const std::string& object, const char* name) {
  return f.attr_double(object, name).value_or(0.0);
}

std::vector<double> read(const h5::File& f, const std::string& path, const std::string& name) {
  if (!f.exists(path)) throw InputError(name + ": missing dataset " + path);
  try {
    return f.read<double>(path);
  } catch (const h5::Error&) {
    throw InputError(name + ": cannot read " + path);
  }
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

}  // namespace

bool is_calibration_file(const std::string& path) {
  if (!h5::is_hdf5(path)) return false;
  try {
    const h5::File f(path, h5::File::Mode::read);
    return f.exists("/tests") && f.exists("/target") && !f.exists("/frames");
  } catch (const h5::Error&) {
    return false;
  }
}

void generate_calibration_report(const std::string& path, const std::string& outdir) {
  h5::File f;
  try {
    if (!h5::is_hdf5(path)) throw h5::Error("not HDF5");
    f.open(path, h5::File::Mode::read);
  } catch (const h5::Error&) {
    throw InputError(path + ": not an HDF5 file");
  }
  const fs::path out(outdir);
  fs::create_directories(out / "figures");
  const char* props[] = {"youngs_modulus", "poisson_ratio", "compressive_strength", "tensile_strength"};
  Json j = {{"schema", "mdem-calibration-summary/1"}, {"file", path}};
  for (const char* block : {"target", "measured"}) {
    Json& b = j[block] = Json::object();
    for (const char* p : props) b[p] = attr(f, std::string("/") + block, p);
  }
  std::ostringstream rows;
  const char* units[] = {"GPa", "", "MPa", "MPa"};
  const double scale[] = {1e-9, 1.0, 1e-6, 1e-6};
  for (int k = 0; k < 4; ++k) {
    const std::string sd = std::string(props[k]) + "_std";
    rows << "<tr><td>" << props[k] << (units[k][0] ? std::string(" [") + units[k] + "]" : "") << "</td><td>"
         << attr(f, "/target", props[k]) * scale[k] << "</td><td>" << attr(f, "/measured", props[k]) * scale[k]
         << " ± " << attr(f, "/measured", sd.c_str()) * scale[k] << "</td></tr>\n";
  }
  std::ostringstream figures;
  Json& tests = j["tests"] = Json::object();
  const char* colours_note = "one line per packing seed; the black level is the target strength";
  for (const char* test : {"compression", "tension"}) {
    const std::string group = std::string("/tests/") + test;
    const auto seeds = f.members(group);
    if (seeds.empty()) continue;
    std::vector<LineSeries> lines;
    double xmax = 0.0;
    Json& peaks = tests[test] = Json::array();
    int colour = 2;
    for (const auto& s : seeds) {
      const std::string base = group + "/" + s;
      LineSeries l;
      l.x = read(f, base + "/strain", path);
      l.y = read(f, base + "/stress", path);
      for (double& x : l.x) { x *= 1e3; xmax = std::max(xmax, x); }
      for (double& y : l.y) y *= 1e-6;
      l.label = s;
      l.colour = colour++ > 6 ? 2 : colour - 1;
      peaks.push_back(attr(f, base, "peak_stress"));
      lines.push_back(std::move(l));
    }
    const double target = attr(f, "/target", std::string(test) == "compression" ? "compressive_strength" : "tensile_strength");
    if (target > 0) lines.push_back({{0.0, xmax}, {target * 1e-6, target * 1e-6}, "target", 1});
    const PlotResult r = plot_lines((out / "figures").string(), std::string(test) + "_stress_strain",
                                    std::string(test) + ": stress–strain", "strain [‰]", "stress [MPa]", lines);
    figures << "<h2>" << test << "</h2><p><img src=\"figures/" << r.png << "\" alt=\"" << test
            << " stress-strain\"></p><p>" << colours_note << "</p>\n";
  }
  f.close();

  std::ofstream(out / "summary.json") << to_json_text(j);
  std::ofstream html(out / "report.html");
  html << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>mdem calibration</title>"
          "<style>body{font-family:sans-serif;max-width:900px;margin:2em auto}td,th{padding:4px 10px;"
          "border-bottom:1px solid #ccc}</style></head><body><h1>Calibration: "
       << html_escape(fs::path(path).filename().string()) << "</h1>\n<table><tr><th>property</th><th>target</th>"
       << "<th>measured (mean ± sd over seeds)</th></tr>\n" << rows.str() << "</table>\n" << figures.str()
       << "</body></html>\n";
  if (!html) throw InputError(outdir + ": cannot write report.html");
}

}  // namespace mdem::reports
