// PLplot line plots (pngcairo for the page, svgcairo for print) of /series/* and /cracks.
#include "reports/plots.hpp"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mdem/constants.hpp"
#include "reports/filter.hpp"
#include "reports/spectrum.hpp"

namespace mdem::reports {
namespace {

constexpr double g0 = standard_gravity;  // m/s², for spectra in g
// Low-pass cut-off of the base-shear trend: earthquake records carry most of their energy below
// ~5 Hz, while a stiff wall's own band (tens of Hz) lies well above it.
constexpr double base_shear_cutoff_hz = 5.0;

// Colour map 0 indices used below; index 0 is the (white) background.
enum Colour : PLINT { black = 1, red = 2, blue = 3, green = 4, orange = 5, purple = 6, light_grey = 7, light_blue = 8 };

struct Curve {
  std::vector<double> x, y;
  std::string label;
  PLINT colour = black;
  PLINT style = 1;
  double width = 1.6;
  bool points = false;
};

// Keeps the first and last point and, per bucket of consecutive samples, the lowest and
// highest y in their original order, so peaks survive and files stay small.
Curve decimate(const Curve& c, std::size_t max_points = 4000) {
  const std::size_t n = std::min(c.x.size(), c.y.size());
  if (n <= max_points) return c;
  Curve out{{}, {}, c.label, c.colour, c.style, c.width, c.points};
  const std::size_t buckets = max_points / 2;
  const double width = static_cast<double>(n) / static_cast<double>(buckets);
  for (std::size_t b = 0; b < buckets; ++b) {
    const auto lo = static_cast<std::size_t>(b * width);
    const auto hi = std::min(n, static_cast<std::size_t>((b + 1) * width));
    if (lo >= hi) continue;
    std::size_t kmin = lo, kmax = lo;
    for (std::size_t k = lo; k < hi; ++k) {
      if (c.y[k] < c.y[kmin]) kmin = k;
      if (c.y[k] > c.y[kmax]) kmax = k;
    }
    for (std::size_t k : {std::min(kmin, kmax), std::max(kmin, kmax)}) {
      out.x.push_back(c.x[k]);
      out.y.push_back(c.y[k]);
    }
  }
  out.x.push_back(c.x[n - 1]);
  out.y.push_back(c.y[n - 1]);
  return out;
}

void range(const std::vector<Curve>& curves, bool x_axis, double& lo, double& hi) {
  lo = INFINITY, hi = -INFINITY;
  for (const Curve& c : curves)
    for (double v : x_axis ? c.x : c.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double pad = lo != 0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad, hi += pad;
  } else if (!x_axis) {
    const double pad = 0.05 * (hi - lo);
    lo -= pad, hi += pad;
  }
}

void render(const char* device, const std::string& file, const std::string& title, const std::string& xlabel,
            const std::string& ylabel, const std::vector<Curve>& curves, const PlotAxes& axes) {
  const bool log_x = axes.log_x;
  plstream pls;
  pls.sdev(device);
  pls.sfnam(file.c_str());
  pls.spage(0, 0, 720, 440, 0, 0);
  const PLINT r[] = {255, 0, 214, 31, 44, 255, 148, 220, 166};
  const PLINT g[] = {255, 0, 39, 119, 160, 127, 103, 220, 200};
  const PLINT b[] = {255, 0, 40, 180, 44, 14, 189, 220, 232};
  pls.scmap0(r, g, b, 9);
  pls.init();
  pls.adv(0);
  pls.schr(0, 0.9);
  pls.vpor(0.11, 0.97, 0.12, 0.9);

  std::vector<Curve> shown;
  for (const Curve& c : curves) {
    Curve d = decimate(c);
    if (log_x)
      for (double& x : d.x) x = std::log10(std::max(x, 1e-12));
    shown.push_back(std::move(d));
  }
  double x0, x1, y0, y1;
  range(shown, true, x0, x1);
  range(shown, false, y0, y1);
  if (axes.x_lo < axes.x_hi) {
    x0 = log_x ? std::log10(std::max(axes.x_lo, 1e-12)) : axes.x_lo;
    x1 = log_x ? std::log10(std::max(axes.x_hi, 1e-12)) : axes.x_hi;
  }
  if (axes.y_lo < axes.y_hi) y0 = axes.y_lo, y1 = axes.y_hi;
  pls.wind(x0, x1, y0, y1);
  const char* xopt_grid = log_x ? "gl" : "g";
  pls.col0(light_grey);
  pls.width(0.5);
  pls.box(xopt_grid, 0, 0, "g", 0, 0);
  pls.col0(black);
  pls.width(1.0);
  pls.box(log_x ? "bclnst" : "bcnst", 0, 0, "bcnstv", 0, 0);
  pls.lab(xlabel.c_str(), ylabel.c_str(), title.c_str());
  for (const Curve& c : shown) {
    pls.col0(c.colour);
    pls.width(c.width);
    pls.lsty(c.style);
    // Runs of finite points, so that a gap (NaN) breaks the line instead of ending the plot.
    std::vector<PLFLT> xs, ys;
    auto flush = [&] {
      if (c.points && !xs.empty()) pls.string(static_cast<PLINT>(xs.size()), xs.data(), ys.data(), "●");
      else if (xs.size() > 1) pls.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      xs.clear();
      ys.clear();
    };
    for (std::size_t k = 0; k < std::min(c.x.size(), c.y.size()); ++k) {
      if (std::isfinite(c.x[k]) && std::isfinite(c.y[k])) {
        xs.push_back(c.x[k]);
        ys.push_back(c.y[k]);
      } else {
        flush();
      }
    }
    flush();
  }
  pls.lsty(1);
  std::vector<const Curve*> labelled;
  for (const Curve& c : curves)
    if (!c.label.empty()) labelled.push_back(&c);
  if (curves.size() > 1 && !labelled.empty()) {
    const PLINT n = static_cast<PLINT>(labelled.size());
    std::vector<PLINT> opt(n, PL_LEGEND_LINE), colours(n), styles(n, 1), text_colours(n, black), symbol_numbers(n, 1);
    std::vector<PLFLT> widths(n, 1.6), symbol_scales(n, 1.0);
    std::vector<const char*> text(n), symbols(n, "●");
    for (PLINT k = 0; k < n; ++k) {
      colours[k] = labelled[k]->colour;
      styles[k] = labelled[k]->style;
      widths[k] = labelled[k]->width;
      if (labelled[k]->points) opt[k] = PL_LEGEND_SYMBOL;
      text[k] = labelled[k]->label.c_str();
    }
    PLFLT w, h;
    pls.width(1.0);
    const PLINT corner = axes.legend_bottom_right ? PL_POSITION_BOTTOM | PL_POSITION_RIGHT : PL_POSITION_TOP | PL_POSITION_LEFT;
    pls.legend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, corner | PL_POSITION_INSIDE,
               0.02, 0.02, 0.08, 0, black, 1, 0, 0, n, opt.data(), 0.8, 0.9, 2.0, 0.0, text_colours.data(),
               text.data(), nullptr, nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(),
               colours.data(), symbol_scales.data(), symbol_numbers.data(), symbols.data());
  }
}

bool has_device(const char* name) {
  const char* menus[256];
  const char* devs[256];
  const char** pm = menus;
  const char** pd = devs;
  int n = 256;
  plgDevs(&pm, &pd, &n);
  for (int k = 0; k < n; ++k)
    if (std::string(pd[k]) == name) return true;
  return false;
}

bool all_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0 || !std::isfinite(x); });
}

std::string fmt(const char* f, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

class Plotter {
 public:
  Plotter(const std::string& figdir, const std::string& prefix) : figdir_(figdir), prefix_(prefix) {}
  PlotResult plot(const std::string& key, const std::string& title, const std::string& xlabel,
                  const std::string& ylabel, const std::vector<Curve>& curves, bool log_x = false) {
    PlotAxes axes;
    axes.log_x = log_x;
    return plot(key, title, xlabel, ylabel, curves, axes);
  }
  PlotResult plot(const std::string& key, const std::string& title, const std::string& xlabel,
                  const std::string& ylabel, const std::vector<Curve>& curves, const PlotAxes& axes) {
    PlotResult r{key, title, prefix_ + key + ".png", prefix_ + key + ".svg", ""};
    render("pngcairo", (std::filesystem::path(figdir_) / r.png).string(), title, xlabel, ylabel, curves, axes);
    render(svg_device_, (std::filesystem::path(figdir_) / r.svg).string(), title, xlabel, ylabel, curves, axes);
    return r;
  }
  const char* svg_device_ = has_device("svgcairo") ? "svgcairo" : "svg";

 private:
  std::string figdir_, prefix_;
};

PlotResult skipped(const std::string& key, const std::string& title, const std::string& note) {
  return {key, title, "", "", note};
}

}  // namespace

PlotResult plot_lines(const std::string& figdir, const std::string& key, const std::string& title,
                      const std::string& xlabel, const std::string& ylabel, const std::vector<LineSeries>& lines,
                      const PlotAxes& axes) {
  std::vector<Curve> curves;
  for (const LineSeries& l : lines)
    curves.push_back({l.x, l.y, l.label, static_cast<PLINT>(l.colour), static_cast<PLINT>(l.style), l.width, l.points});
  Plotter p(figdir, "");
  return p.plot(key, title, xlabel, ylabel, curves, axes);
}

bool plplot_available(std::string& why) {
  if (has_device("pngcairo")) return true;
  why = "PLplot has no pngcairo driver (install the Debian package plplot-driver-cairo)";
  return false;
}

std::vector<PlotResult> make_plots(const RunFile& run, const RunSummary& summary, const std::string& figdir,
                                   const std::string& prefix) {
  std::vector<PlotResult> out;
  Plotter p(figdir, prefix);
  const std::vector<double>& t = run.series_time();
  // A series is usable when present (and /series/time with it) and not all zero.
  auto get = [&](const std::string& name, std::vector<double>& v, std::string& why) {
    if (!run.has_series(name)) {
      why = "/series/" + name + " is not in the run file";
      return false;
    }
    v = run.series(name);
    if (v.empty() || all_zero(v)) {
      why = "/series/" + name + " is all zero";
      return false;
    }
    return true;
  };
  auto tcut = [&](const std::vector<double>& v) { return std::vector<double>(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(v.size())); };

  std::vector<double> ag, shear, top, ek, es, pf, pd;
  std::string why;

  const std::string ag_title = "ground acceleration";
  std::string why_ag;
  if (get("ground_acceleration", ag, why_ag)) {
    double pga = 0;
    for (double a : ag) pga = std::max(pga, std::abs(a));
    PlotResult r = p.plot("ground_acceleration", ag_title + " (PGA " + fmt("%.3g", pga) + " m/s², " + fmt("%.3g", pga / g0) + " g)",
                          "time [s]", "a#dg#u [m/s²]", {{tcut(ag), ag, "", black}});
    r.title = ag_title;
    out.push_back(r);
  } else {
    out.push_back(skipped("ground_acceleration", ag_title, why_ag));
  }

  const bool have_shear = get("base_shear", shear, why);
  if (have_shear) {
    std::vector<double> kn(shear.size());
    std::transform(shear.begin(), shear.end(), kn.begin(), [](double v) { return v / 1000; });
    // The raw series of a stiff structure is a band at its own frequencies; the low-pass curve
    // over it shows the force at the ground motion's frequencies.
    const double dt = kn.size() > 1 ? (t[kn.size() - 1] - t[0]) / static_cast<double>(kn.size() - 1) : 0.0;
    const std::vector<double> smooth = lowpass(kn, dt, base_shear_cutoff_hz);
    const std::string filter = "Gaussian-weighted centred moving average (zero phase, GSL gsl_filter_gaussian), " +
                               fmt("σ = %.3g ms", 1000 * lowpass_sigma(base_shear_cutoff_hz)) + ", cut-off (−3 dB) " +
                               fmt("%.3g Hz", base_shear_cutoff_hz) + "; gain exp(−2π²σ²f²)";
    if (!smooth.empty()) {
      PlotResult r = p.plot("base_shear", "base shear", "time [s]", "base shear [kN]",
                            {{tcut(shear), kn, "raw", light_blue, 1, 1.0},
                             {tcut(shear), smooth, fmt("low-pass %.3g Hz", base_shear_cutoff_hz), black, 1, 2.0}});
      r.note = "raw in light blue; black: low-pass, " + filter + ".";
      out.push_back(r);
    } else {
      PlotResult r = p.plot("base_shear", "base shear", "time [s]", "base shear [kN]", {{tcut(shear), kn, "", blue}});
      r.note = "no low-pass curve: the series is sampled every " + fmt("%.3g s", dt) + ", coarser than the filter's σ (" + filter + ").";
      out.push_back(r);
    }
  } else {
    out.push_back(skipped("base_shear", "base shear", why));
  }

  const double H = summary.structure_height;
  std::string why_top;
  const bool have_top = get("top_displacement", top, why_top) && H > 0;
  std::vector<double> drift_pc(top.size());
  for (std::size_t k = 0; k < top.size(); ++k) drift_pc[k] = 100 * top[k] / H;
  if (have_top) {
    out.push_back(p.plot("drift", "top drift (top displacement / height " + fmt("%.3g", H) + " m)", "time [s]",
                         "drift [%]", {{tcut(top), drift_pc, "", red}}));
  } else {
    out.push_back(skipped("drift", "top drift", H > 0 ? why_top : "the structure has no height"));
  }

  if (have_shear && have_top) {
    // A long record draws many loops over each other; one colour per quarter of the run's time
    // shows which loops came when.
    const std::size_t n = std::min(shear.size(), top.size());
    const PLINT window_colours[] = {blue, green, orange, red};
    constexpr std::size_t windows = 4;
    const double t0 = t.empty() ? 0.0 : t[0], t1 = n ? t[n - 1] : t0;
    std::vector<Curve> loops(windows);
    for (std::size_t w = 0; w < windows; ++w) {
      const double a = t0 + (t1 - t0) * static_cast<double>(w) / windows, b = t0 + (t1 - t0) * static_cast<double>(w + 1) / windows;
      loops[w].label = fmt("t %.3g", a) + fmt("–%.3g s", b);
      loops[w].colour = window_colours[w];
    }
    std::size_t previous = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t w = t1 > t0 ? std::min(windows - 1, static_cast<std::size_t>((t[k] - t0) / (t1 - t0) * windows)) : 0;
      if (k > 0 && w != previous) loops[w].x.push_back(drift_pc[k - 1]), loops[w].y.push_back(shear[k - 1] / 1000);  // joins the loops
      loops[w].x.push_back(drift_pc[k]);
      loops[w].y.push_back(shear[k] / 1000);
      previous = w;
    }
    std::erase_if(loops, [](const Curve& c) { return c.x.empty(); });
    PlotResult r = p.plot("hysteresis", "hysteresis: base shear vs top drift", "drift [%]", "base shear [kN]", loops);
    r.note = "coloured by time: blue, green, orange, red for the four quarters of the run (legend).";
    out.push_back(r);
  } else {
    out.push_back(skipped("hysteresis", "hysteresis", !have_shear ? why : why_top));
  }

  // A pushover: the actuator's force against the cap's drift, with the push-direction envelope.
  if (summary.pushover) {
    const auto& po = *summary.pushover;
    std::vector<double> f, u;
    std::string why_po;
    if (get("actuator_force", f, why_po) && get("actuator_displacement", u, why_po)) {
      const std::size_t n = std::min(f.size(), u.size());
      Curve all{{}, {}, "force", black}, env{{}, {}, "envelope", red};
      for (std::size_t k = 0; k < n; ++k) {
        all.x.push_back(100 * u[k] / po.height);
        all.y.push_back(f[k] / 1000);
      }
      for (std::size_t k = 0; k < po.drift.size(); ++k) {
        env.x.push_back(100 * po.drift[k]);
        env.y.push_back(po.force[k] / 1000);
      }
      out.push_back(p.plot("force_drift", "pushover: actuator force vs drift (cap displacement / " + fmt("%.3g", po.height) + " m)",
                           "drift [%]", "lateral force [kN]", {all, env}));
    } else {
      out.push_back(skipped("force_drift", "pushover force–drift", why_po));
    }
  }

  // Crack counts: the series when written, otherwise the /cracks table as steps.
  {
    std::vector<double> ct, cs;
    const bool st = run.has_series("cracks_tension"), ss = run.has_series("cracks_shear");
    Curve tension{{}, {}, "tension", red}, shear_c{{}, {}, "shear", blue};
    std::string note;
    if (st && ss) {
      ct = run.series("cracks_tension");
      cs = run.series("cracks_shear");
      tension.x = tcut(ct), tension.y = ct;
      shear_c.x = tcut(cs), shear_c.y = cs;
    } else {
      const CrackEvents& c = run.cracks();
      std::vector<std::pair<double, uint8_t>> ev;
      for (std::size_t k = 0; k < c.size(); ++k) ev.emplace_back(c.time[k], c.cause[k]);
      std::sort(ev.begin(), ev.end());
      double nt = 0, ns = 0;
      const double t0 = !run.frame_times().empty() ? run.frame_times().front() : 0.0;
      tension.x = {t0}, tension.y = {0}, shear_c.x = {t0}, shear_c.y = {0};
      for (const auto& [time, cause] : ev) {
        Curve& cur = cause == 1 ? tension : shear_c;
        double& n = cause == 1 ? nt : ns;
        if (cause != 1 && cause != 2) continue;
        cur.x.push_back(time), cur.y.push_back(n);
        n += 1;
        cur.x.push_back(time), cur.y.push_back(n);
      }
      const double t_end = std::max(summary.time_reached, t0);
      tension.x.push_back(t_end), tension.y.push_back(nt);
      shear_c.x.push_back(t_end), shear_c.y.push_back(ns);
      note = "from /cracks (no /series/cracks_tension, cracks_shear)";
    }
    const bool any = !all_zero(tension.y) || !all_zero(shear_c.y);
    if (any) {
      PlotResult r = p.plot("cracks", "broken pore-springs by cause", "time [s]", "count", {tension, shear_c});
      r.note = note;
      out.push_back(r);
    } else {
      out.push_back(skipped("cracks", "broken pore-springs by cause", "no pore-spring broke"));
    }
  }

  {
    std::string w1, w2;
    const bool hk = get("kinetic_energy", ek, w1), hs = get("strain_energy", es, w2);
    std::vector<Curve> c;
    if (hk) c.push_back({tcut(ek), ek, "kinetic", red});
    if (hs) c.push_back({tcut(es), es, "strain", blue});
    if (!c.empty())
      out.push_back(p.plot("energy", "energies", "time [s]", "energy [J]", c));
    else
      out.push_back(skipped("energy", "energies", w1 + "; " + w2));
  }

  if (!ag.empty()) {
    const Spectrum s = response_spectrum(tcut(ag), ag, 0.05, spectrum_periods());
    Curve c{s.period, s.psa, "", purple};
    for (double& v : c.y) v /= g0;
    PlotResult r = p.plot("spectrum", "elastic response spectrum of the ground acceleration (5% damping)", "period T [s]",
                          "pseudo-spectral acceleration [g]", {c}, true);
    r.note = "The structure's period T1 is not marked: run.h5 stores none (mdem does no modal analysis), and the "
             "top displacement of a run under a record has no free-vibration part to read it from.";
    out.push_back(r);
  } else {
    out.push_back(skipped("spectrum", "elastic response spectrum", why_ag));
  }

  {
    std::string w1, w2;
    const bool hf = get("platen_force", pf, w1), hd = get("platen_displacement", pd, w2);
    const Extent e = free_disc_extent(run);
    if (hf && hd && e.width() > 0 && e.height() > 0) {
      double thickness = run.meta().thickness;
      std::string note;
      if (!(thickness > 0)) {
        thickness = 1.0;
        note = "/meta thickness absent: stress per 1 m thickness";
      }
      const std::size_t n = std::min(pf.size(), pd.size());
      Curve c{{}, {}, "", black};
      double peak = 0;
      for (std::size_t k = 0; k < n; ++k) {
        c.x.push_back(1000 * pd[k] / e.height());
        c.y.push_back(pf[k] / (e.width() * thickness) / 1e6);
        peak = std::max(peak, c.y.back());
      }
      PlotResult r = p.plot("stress_strain", "stress–strain (peak " + fmt("%.3g", peak) + " MPa)", "strain [‰]",
                            "stress [MPa]", {c});
      r.title = "stress–strain";
      r.note = note.empty() ? "stress = platen force / (" + fmt("%.4g", e.width()) + " m × " + fmt("%.4g", thickness) +
                                  " m); strain = platen displacement / " + fmt("%.4g", e.height()) + " m"
                            : note;
      out.push_back(r);
    } else {
      out.push_back(skipped("stress_strain", "stress–strain", !hf ? w1 : !hd ? w2 : "the specimen has no width or height"));
    }
  }
  return out;
}

}  // namespace mdem::reports
