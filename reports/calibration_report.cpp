// Report of a calibration's curves file (<name>.curves.h5, docs/calibration.md §9): the
// virtual tests' stress–strain curves per seed with the targets marked, and target against
// measured properties. Reads the file only; never the solver.
#include "reports/calibration_report.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdem/input_error.hpp"
#include "reports/json.hpp"
#include "reports/plots.hpp"

namespace mdem::reports {
namespace {

namespace fs = std::filesystem;

struct Silence {  // HDF5 prints its own error stack unless told not to
  H5E_auto2_t fn = nullptr;
  void* data = nullptr;
  Silence() { H5Eget_auto2(H5E_DEFAULT, &fn, &data); H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
  ~Silence() { H5Eset_auto2(H5E_DEFAULT, fn, data); }
};

double attr(hid_t file, const char* object, const char* name) {
  double v = 0.0;
  if (H5Aexists_by_name(file, object, name, H5P_DEFAULT) <= 0) return v;
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

std::vector<double> read(hid_t file, const std::string& path, const std::string& name) {
  const hid_t ds = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (ds < 0) throw InputError(name + ": missing dataset " + path);
  const hid_t sp = H5Dget_space(ds);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
  const herr_t st = v.empty() ? 0 : H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(ds);
  if (st < 0) throw InputError(name + ": cannot read " + path);
  return v;
}

std::vector<std::string> seeds_of(hid_t file, const std::string& group) {
  std::vector<std::string> out;
  if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0) return out;
  const hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  H5G_info_t info{};
  H5Gget_info(g, &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char buf[256] = {0};
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf, H5P_DEFAULT);
    out.emplace_back(buf);
  }
  H5Gclose(g);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

}  // namespace

bool is_calibration_file(const std::string& path) {
  Silence quiet;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool yes = H5Lexists(f, "/tests", H5P_DEFAULT) > 0 && H5Lexists(f, "/target", H5P_DEFAULT) > 0 &&
                   H5Lexists(f, "/frames", H5P_DEFAULT) <= 0;
  H5Fclose(f);
  return yes;
}

void generate_calibration_report(const std::string& path, const std::string& outdir) {
  Silence quiet;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": not an HDF5 file");
  const fs::path out(outdir);
  fs::create_directories(out / "figures");
  const char* props[] = {"youngs_modulus", "poisson_ratio", "compressive_strength", "tensile_strength"};
  JsonWriter j;
  j.begin_object();
  j.key("schema").value("mdem-calibration-summary/1");
  j.key("file").value(path);
  for (const char* block : {"target", "measured"}) {
    j.key(block).begin_object();
    for (const char* p : props) j.key(p).value(attr(f, (std::string("/") + block).c_str(), p));
    j.end_object();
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
  j.key("tests").begin_object();
  const char* colours_note = "one line per packing seed; the black level is the target strength";
  for (const char* test : {"compression", "tension"}) {
    const std::string group = std::string("/tests/") + test;
    const auto seeds = seeds_of(f, group);
    if (seeds.empty()) continue;
    std::vector<LineSeries> lines;
    double xmax = 0.0;
    j.key(test).begin_array();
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
      j.value(attr(f, base.c_str(), "peak_stress"));
      lines.push_back(std::move(l));
    }
    j.end_array();
    const double target = attr(f, "/target", std::string(test) == "compression" ? "compressive_strength" : "tensile_strength");
    if (target > 0) lines.push_back({{0.0, xmax}, {target * 1e-6, target * 1e-6}, "target", 1});
    const PlotResult r = plot_lines((out / "figures").string(), std::string(test) + "_stress_strain",
                                    std::string(test) + ": stress–strain", "strain [‰]", "stress [MPa]", lines);
    figures << "<h2>" << test << "</h2><p><img src=\"figures/" << r.png << "\" alt=\"" << test
            << " stress-strain\"></p><p>" << colours_note << "</p>\n";
  }
  j.end_object();
  j.end_object();
  H5Fclose(f);

  std::ofstream(out / "summary.json") << j.str() << "\n";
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
