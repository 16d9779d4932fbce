// run.h5 writer (docs/output.md) and its XDMF companion.
#include "solver/run_writer.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/h5_file.hpp"

namespace mdem::solver {

namespace {

constexpr std::size_t kSeriesBuffer = 256;  // rows kept in memory between HDF5 appends

std::string iso_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

struct RunWriter::Impl {
  explicit Impl(const std::string& path) : final_path(path), partial_path(path + ".partial"), file(partial_path) {}
  std::string final_path, partial_path;
  h5::File file;
  std::size_t n = 0, m = 0, divisions = 0;
  h5::Appendable f_time, f_pos, f_vel, f_rot, f_state, f_bond_force, f_contact_offset, f_ci, f_cj, f_cf;
  int64_t contacts_written = 0;
  // Series: one buffer per dataset, flushed every kSeriesBuffer rows.
  std::vector<std::string> series_names;
  std::vector<h5::Appendable> series_sets;
  std::vector<std::vector<double>> series_rows;
  h5::Appendable s_ct, s_cs, s_div_t, s_div_s;
  std::vector<int64_t> rows_ct, rows_cs, rows_div_t, rows_div_s;
  h5::Appendable k_time, k_bond, k_cause, k_x, k_z;
  std::size_t cracks_written = 0;
  std::vector<double> scratch_d;
  std::vector<uint8_t> scratch_u;
  std::vector<int32_t> scratch_i, scratch_j;

  void flush_series();
};

RunWriter::RunWriter(const std::string& path, const Simulation& sim) : impl_(std::make_unique<Impl>(path)) {
  Impl& w = *impl_;
  h5::File& f = w.file;
  const Discs& d = sim.discs();
  const Bonds& b = sim.bonds();
  const Model& model = sim.model();
  w.n = d.size();
  w.m = b.size();
  w.divisions = model.assembly.division_names.size();

  for (const char* g : {"/meta", "/divisions", "/particles", "/supports", "/bonds", "/frames", "/series", "/cracks"})
    f.group(g);
  f.attr("/meta", "version", std::string(MDEM_VERSION));
  f.attr("/meta", "scenario", model.scenario_text);
  f.attr("/meta", "scenario_name", model.name);
  f.attr("/meta", "seed", static_cast<int64_t>(model.settings.seed));
  f.attr("/meta", "dt", sim.dt());
  f.attr("/meta", "dt_criterion", sim.time_step().criterion);
  f.attr("/meta", "threads", static_cast<int64_t>(model.settings.threads));
  f.attr("/meta", "created", iso_now());
  f.attr("/meta", "thickness", model.assembly.thickness);
  f.attr("/meta", "end_time", model.settings.duration);
  f.attr("/meta", "complete", int64_t{0});
  f.attr("/meta", "status", std::string("running"));
  f.attr("/meta", "steps", int64_t{0});

  f.write_strings("/divisions/name", model.assembly.division_names);
  f.write_strings("/supports/name", model.assembly.support_names);
  f.write("/particles/radius", d.radius);
  f.write("/particles/mass", d.mass);
  f.write("/particles/division", d.division);
  f.write("/particles/support", d.support);
  std::vector<double> xz(2 * w.n);
  for (std::size_t k = 0; k < w.n; ++k) { xz[2 * k] = d.x0[k]; xz[2 * k + 1] = d.z0[k]; }
  f.write("/particles/initial_position", xz, {w.n, 2});
  f.write("/bonds/i", b.i);
  f.write("/bonds/j", b.j);
  f.write("/bonds/rest_length", b.rest_length);
  std::vector<int32_t> bond_division(w.m);
  for (std::size_t q = 0; q < w.m; ++q) bond_division[q] = std::min(d.division[b.i[q]], d.division[b.j[q]]);
  f.write("/bonds/division", bond_division);
  std::vector<int32_t> conn(2 * w.m);
  for (std::size_t q = 0; q < w.m; ++q) { conn[2 * q] = b.i[q]; conn[2 * q + 1] = b.j[q]; }
  f.write("/bonds/connectivity", conn, {w.m, 2});

  using h5::Appendable;
  w.f_time = Appendable::create<double>(f, "/frames/time", {}, 64, false);
  w.f_pos = Appendable::create<double>(f, "/frames/position", {w.n, 2}, 1, true);
  w.f_vel = Appendable::create<double>(f, "/frames/velocity", {w.n, 2}, 1, true);
  w.f_rot = Appendable::create<double>(f, "/frames/rotation", {w.n}, 1, true);
  w.f_state = Appendable::create<uint8_t>(f, "/frames/bond_state", {w.m}, 1, true);
  w.f_bond_force = Appendable::create<double>(f, "/frames/bond_normal_force", {w.m}, 1, true);
  w.f_contact_offset = Appendable::create<int64_t>(f, "/frames/contact_offset", {}, 64, false);
  w.f_ci = Appendable::create<int32_t>(f, "/frames/contact_i", {}, 65536, true);
  w.f_cj = Appendable::create<int32_t>(f, "/frames/contact_j", {}, 65536, true);
  w.f_cf = Appendable::create<double>(f, "/frames/contact_normal_force", {}, 65536, true);
  const int64_t zero = 0;
  w.f_contact_offset.append(&zero, 1);

  w.series_names = {"time", "ground_acceleration", "ground_displacement", "base_shear", "top_displacement",
                    "kinetic_energy", "strain_energy", "platen_force", "platen_displacement", "lateral_strain"};
  for (const auto& name : w.series_names)
    w.series_sets.push_back(Appendable::create<double>(f, "/series/" + name, {}, 1024, false));
  w.series_rows.resize(w.series_names.size());
  w.s_ct = Appendable::create<int64_t>(f, "/series/cracks_tension", {}, 1024, false);
  w.s_cs = Appendable::create<int64_t>(f, "/series/cracks_shear", {}, 1024, false);
  w.s_div_t = Appendable::create<int64_t>(f, "/series/division_cracks_tension", {w.divisions}, 1024, false);
  w.s_div_s = Appendable::create<int64_t>(f, "/series/division_cracks_shear", {w.divisions}, 1024, false);

  w.k_time = Appendable::create<double>(f, "/cracks/time", {}, 4096, false);
  w.k_bond = Appendable::create<int32_t>(f, "/cracks/bond", {}, 4096, false);
  w.k_cause = Appendable::create<uint8_t>(f, "/cracks/cause", {}, 4096, false);
  w.k_x = Appendable::create<double>(f, "/cracks/x", {}, 4096, false);
  w.k_z = Appendable::create<double>(f, "/cracks/z", {}, 4096, false);
  f.flush();
}

RunWriter::~RunWriter() = default;

const std::string& RunWriter::path() const { return impl_->final_path; }

void RunWriter::write_frame(const Simulation& sim) {
  Impl& w = *impl_;
  const Discs& d = sim.discs();
  const Bonds& b = sim.bonds();
  const Contacts& c = sim.contacts();
  const double t = sim.time();
  w.f_time.append(&t, 1);
  w.scratch_d.resize(2 * w.n);
  for (std::size_t k = 0; k < w.n; ++k) { w.scratch_d[2 * k] = d.x[k]; w.scratch_d[2 * k + 1] = d.z[k]; }
  w.f_pos.append(w.scratch_d.data(), 1);
  for (std::size_t k = 0; k < w.n; ++k) { w.scratch_d[2 * k] = d.vx[k]; w.scratch_d[2 * k + 1] = d.vz[k]; }
  w.f_vel.append(w.scratch_d.data(), 1);
  w.f_rot.append(d.phi.data(), 1);
  w.f_state.append(b.state.data(), 1);
  w.scratch_d.resize(std::max(w.m, 2 * w.n));
  for (std::size_t q = 0; q < w.m; ++q) w.scratch_d[q] = -sim.bond_normal_force(q);  // compression positive
  w.f_bond_force.append(w.scratch_d.data(), 1);
  w.scratch_i.clear(); w.scratch_j.clear();
  std::vector<double>& cf = w.scratch_d;
  cf.clear();
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (!c.touching[q]) continue;
    w.scratch_i.push_back(c.i[q]);
    w.scratch_j.push_back(c.j[q]);
    cf.push_back(sim.contact_normal_force(q));
  }
  w.f_ci.append(w.scratch_i.data(), w.scratch_i.size());
  w.f_cj.append(w.scratch_j.data(), w.scratch_j.size());
  w.f_cf.append(cf.data(), cf.size());
  w.contacts_written += static_cast<int64_t>(w.scratch_i.size());
  w.f_contact_offset.append(&w.contacts_written, 1);
  write_cracks(sim);
  w.flush_series();
}

void RunWriter::write_series(const Simulation& sim) {
  Impl& w = *impl_;
  const Observables o = sim.observe();
  const double row[] = {o.time, o.ground_acceleration, o.ground_displacement, o.base_shear, o.top_displacement,
                        o.kinetic_energy, o.strain_energy, o.platen_force, o.platen_displacement, o.lateral_strain};
  for (std::size_t k = 0; k < w.series_rows.size(); ++k) w.series_rows[k].push_back(row[k]);
  w.rows_ct.push_back(o.cracks_tension);
  w.rows_cs.push_back(o.cracks_shear);
  for (const auto& dc : sim.division_cracks()) {
    w.rows_div_t.push_back(dc[0]);
    w.rows_div_s.push_back(dc[1]);
  }
  if (w.rows_ct.size() >= kSeriesBuffer) w.flush_series();
}

void RunWriter::Impl::flush_series() {
  if (rows_ct.empty()) return;
  for (std::size_t k = 0; k < series_rows.size(); ++k) {
    series_sets[k].append(series_rows[k].data(), series_rows[k].size());
    series_rows[k].clear();
  }
  s_ct.append(rows_ct.data(), rows_ct.size());
  s_cs.append(rows_cs.data(), rows_cs.size());
  if (divisions > 0) {
    s_div_t.append(rows_div_t.data(), rows_ct.size());
    s_div_s.append(rows_div_s.data(), rows_ct.size());
  }
  rows_ct.clear(); rows_cs.clear(); rows_div_t.clear(); rows_div_s.clear();
}

void RunWriter::write_cracks(const Simulation& sim) {
  Impl& w = *impl_;
  const auto& cracks = sim.cracks();
  if (w.cracks_written >= cracks.size()) return;
  std::vector<double> t, x, z;
  std::vector<int32_t> bond;
  std::vector<uint8_t> cause;
  for (std::size_t k = w.cracks_written; k < cracks.size(); ++k) {
    t.push_back(cracks[k].time); bond.push_back(cracks[k].bond); cause.push_back(cracks[k].cause);
    x.push_back(cracks[k].x); z.push_back(cracks[k].z);
  }
  w.k_time.append(t.data(), t.size());
  w.k_bond.append(bond.data(), bond.size());
  w.k_cause.append(cause.data(), cause.size());
  w.k_x.append(x.data(), x.size());
  w.k_z.append(z.data(), z.size());
  w.cracks_written = cracks.size();
}

void RunWriter::flush() {
  impl_->flush_series();
  impl_->file.flush();
}

void RunWriter::finish(const Simulation& sim, const std::string& status, bool complete, double step_loop_seconds) {
  Impl& w = *impl_;
  write_cracks(sim);
  w.flush_series();
  h5::File& f = w.file;
  f.attr("/meta", "steps", static_cast<int64_t>(sim.steps()));
  f.attr("/meta", "status", status);
  f.attr("/meta", "complete", static_cast<int64_t>(complete ? 1 : 0));
  f.attr("/meta", "step_loop_seconds", step_loop_seconds);
  f.attr("/meta", "mean_interactions", sim.mean_interactions());
  f.attr("/meta", "neighbour_rebuilds", static_cast<int64_t>(sim.neighbour_rebuilds()));
  // Close every dataset before the file, then make the name final.
  w.f_time = {}; w.f_pos = {}; w.f_vel = {}; w.f_rot = {}; w.f_state = {}; w.f_bond_force = {};
  w.f_contact_offset = {}; w.f_ci = {}; w.f_cj = {}; w.f_cf = {};
  w.series_sets.clear();
  w.s_ct = {}; w.s_cs = {}; w.s_div_t = {}; w.s_div_s = {};
  w.k_time = {}; w.k_bond = {}; w.k_cause = {}; w.k_x = {}; w.k_z = {};
  f.close();
  std::filesystem::rename(w.partial_path, w.final_path);
  std::filesystem::path xdmf = w.final_path;
  xdmf.replace_extension(".xdmf");
  write_xdmf(w.final_path, xdmf.string());
}

void write_xdmf(const std::string& h5_path, const std::string& xdmf_path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + h5_path + " to describe it in XDMF");
  auto dims_of = [&](const char* path) {
    std::vector<hsize_t> dims;
    const hid_t ds = H5Dopen2(f, path, H5P_DEFAULT);
    if (ds < 0) return dims;
    const hid_t sp = H5Dget_space(ds);
    dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(sp)));
    H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
    H5Sclose(sp);
    H5Dclose(ds);
    return dims;
  };
  const auto pos = dims_of("/frames/position");
  const auto bst = dims_of("/frames/bond_state");
  std::vector<double> times(pos.empty() ? 0 : pos[0]);
  if (!times.empty()) {
    const hid_t ds = H5Dopen2(f, "/frames/time", H5P_DEFAULT);
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times.data());
    H5Dclose(ds);
  }
  H5Fclose(f);
  const std::size_t frames = times.size();
  const hsize_t n = pos.size() > 1 ? pos[1] : 0;
  const hsize_t m = bst.size() > 1 ? bst[1] : 0;
  const std::string h5 = std::filesystem::path(h5_path).filename().string();

  std::ostringstream x;
  auto slab = [&](std::size_t frame, const char* dataset, hsize_t count, hsize_t comps, const char* number, int precision) {
    std::ostringstream s;
    const std::string result = comps > 1 ? std::to_string(count) + " " + std::to_string(comps) : std::to_string(count);
    s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << result << "\">"
      << "<DataItem Dimensions=\"3 " << (comps > 1 ? 3 : 2) << "\" Format=\"XML\">" << frame << " 0" << (comps > 1 ? " 0" : "")
      << " 1 1" << (comps > 1 ? " 1" : "") << " 1 " << count << (comps > 1 ? " " + std::to_string(comps) : "") << "</DataItem>"
      << "<DataItem Dimensions=\"" << frames << " " << count << (comps > 1 ? " " + std::to_string(comps) : "")
      << "\" NumberType=\"" << number << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5 << ":" << dataset
      << "</DataItem></DataItem>";
    return s.str();
  };
  auto whole = [&](const char* dataset, const std::string& dims, const char* number, int precision) {
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + number + "\" Precision=\"" +
           std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + dataset + "</DataItem>";
  };
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
  x << "<Grid Name=\"discs\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t fr = 0; fr < frames; ++fr) {
    x << "<Grid Name=\"discs_" << fr << "\" GridType=\"Uniform\"><Time Value=\"" << times[fr] << "\"/>"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>"
      << "<Geometry GeometryType=\"XY\">" << slab(fr, "/frames/position", n, 2, "Float", 8) << "</Geometry>"
      << "<Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">"
      << whole("/particles/radius", std::to_string(n), "Float", 8) << "</Attribute>"
      << "<Attribute Name=\"division\" AttributeType=\"Scalar\" Center=\"Node\">"
      << whole("/particles/division", std::to_string(n), "Int", 4) << "</Attribute>"
      << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
      << slab(fr, "/frames/velocity", n, 2, "Float", 8) << "</Attribute>"
      << "<Attribute Name=\"rotation\" AttributeType=\"Scalar\" Center=\"Node\">"
      << slab(fr, "/frames/rotation", n, 1, "Float", 8) << "</Attribute></Grid>\n";
  }
  x << "</Grid>\n";
  if (m > 0) {
    x << "<Grid Name=\"pore_springs\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t fr = 0; fr < frames; ++fr) {
      x << "<Grid Name=\"pore_springs_" << fr << "\" GridType=\"Uniform\"><Time Value=\"" << times[fr] << "\"/>"
        << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" << m << "\" NodesPerElement=\"2\">"
        << whole("/bonds/connectivity", std::to_string(m) + " 2", "Int", 4) << "</Topology>"
        << "<Geometry GeometryType=\"XY\">" << slab(fr, "/frames/position", n, 2, "Float", 8) << "</Geometry>"
        << "<Attribute Name=\"state\" AttributeType=\"Scalar\" Center=\"Cell\">"
        << slab(fr, "/frames/bond_state", m, 1, "UChar", 1) << "</Attribute>"
        << "<Attribute Name=\"normal_force\" AttributeType=\"Scalar\" Center=\"Cell\">"
        << slab(fr, "/frames/bond_normal_force", m, 1, "Float", 8) << "</Attribute></Grid>\n";
    }
    x << "</Grid>\n";
  }
  x << "</Domain>\n</Xdmf>\n";
  const std::string tmp = xdmf_path + ".partial";
  {
    std::ofstream out(tmp);
    out << x.str();
    if (!out) throw std::runtime_error("cannot write " + xdmf_path);
  }
  std::filesystem::rename(tmp, xdmf_path);
}

}  // namespace mdem::solver
