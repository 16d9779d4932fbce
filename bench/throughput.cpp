// Throughput benchmarks (issues 2 and 7). One CSV row per case and thread count:
//   case, discs, bonds, mean_contacts, threads, steps, ns per particle-step,
//   ns per interaction-step, M particle-steps/s, M interaction-steps/s, peak RSS per disc,
//   neighbour rebuilds during the timed steps.
// Cases: a bonded triangular lattice under platen compression at any size (`lattice:N`), and
// the named scenarios of scenarios/bench/ (`wall`: random-packed masonry wall under a sine,
// ~2·10⁴ discs, cracking; `specimen`: a specimen compressed through failure).
//   build/bench/mdem_bench_throughput [--cases lattice:10000,lattice:100000,wall,specimen]
//                                  [--threads 1,2] [--steps 2000] [--memory] [--skin M]
// --skin M overrides the Verlet skin [m]: a small one forces neighbour rebuilds, whose
// transient memory then shows in the peak RSS (the lattice cases rebuild rarely otherwise).
// Each case runs in a fresh process when given alone, so the RSS column is that case's own.
#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "app/scenario.hpp"
#include "mdem/constants.hpp"
#include "solver/simulation.hpp"
#include "structures/templates.hpp"

using namespace mdem;

namespace {

std::vector<std::string> split(const char* s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

// Concrete-like micro-parameters (E ≈ 33 GPa, ν ≈ 0.2 via the lattice relations, t = 0.1 m).
solver::Material concrete() {
  solver::Material m;
  m.density = 2400.0;
  m.kn_pore = 1.2e9;
  m.ks_pore = 0.4e9;
  m.kn_contact = 1.2e9;
  m.ks_contact = 0.4e9;
  m.alpha = 1.05;
  m.beta = 1.0004;
  m.cohesion = 2000.0;
  m.pore_friction = 0.5;
  m.contact_friction = 0.5;
  m.dashpot_ratio = 0.05;
  return m;
}

solver::Model lattice_model(long n) {
  const double d = 0.01;
  const auto side = static_cast<int64_t>(std::sqrt(static_cast<double>(n) / 2.0));  // a 1 : 2 block
  solver::Model model;
  model.assembly = structures::triangular_block(side, 2 * side, d, structures::BlockSupport::platens);
  model.assembly.thickness = 0.1;
  model.materials.assign(model.assembly.division_names.size(), concrete());
  model.loads.gravity = standard_gravity;
  model.loads.supports.assign(model.assembly.support_names.size(), {});
  for (std::size_t k = 0; k < model.assembly.support_names.size(); ++k)
    if (model.assembly.support_names[k] == "platen_top")
      model.loads.supports[k] = {solver::SupportMotion::Kind::constant_velocity, 0.0, -0.5};
  return model;
}

template <typename T>
double bytes(const std::vector<T>& v) { return static_cast<double>(v.capacity() * sizeof(T)); }

// --memory: where the bytes per disc go (stderr), from the public state and the heap in use.
void print_memory(const solver::Simulation& sim) {
  const double n = static_cast<double>(sim.discs().size());
  const solver::Discs& d = sim.discs();
  const solver::Bonds& b = sim.bonds();
  const solver::Contacts& c = sim.contacts();
  const solver::Assembly& a = sim.model().assembly;
  const double discs = bytes(d.kin) + bytes(d.phi) + bytes(d.fx) + bytes(d.fz) + bytes(d.moment) + bytes(d.mass) +
                       bytes(d.inv_inertia) + bytes(d.x_ref) +
                       bytes(d.z_ref) + bytes(d.division) + bytes(d.support);
  const double bonds = bytes(b.rest_length) + bytes(b.shear_force) + bytes(b.state);
  const double pairs = bytes(c.first) + bytes(c.bond_first) + bytes(c.j) + bytes(c.shear_force) + bytes(c.params) +
                       bytes(c.force);
  const double model = bytes(a.x) + bytes(a.z) + bytes(a.radius) + bytes(a.division) + bytes(a.support);
  const struct mallinfo2 mi = mallinfo2();
  const double heap = static_cast<double>(mi.uordblks + mi.hblkhd);
  std::fprintf(stderr,
               "memory per disc: discs %.0f B, bonds %.0f B (%.2f per disc), Verlet pairs %.0f B (%.2f per disc), "
               "model geometry %.0f B, other heap in use %.0f B; heap in use %.0f B, peak RSS %.0f B\n",
               discs / n, bonds / n, static_cast<double>(b.size()) / n, pairs / n, static_cast<double>(c.size()) / n,
               model / n, (heap - discs - bonds - pairs - model) / n, heap / n, peak_rss_bytes() / n);
}

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  std::vector<std::string> cases{"lattice:10000", "lattice:100000"};
  std::vector<std::string> threads{"1", "2"};
  long steps = 2000;
  bool memory = false;
  double skin = 0.0;  // 0: the model's own
  const char* usage = "usage: %s [--cases lattice:N,wall,specimen] [--threads 1,2] [--steps S] [--memory] [--skin M]\n";
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    if (!std::strcmp(argv[a], "--memory")) memory = true;
    else if (has_value && !std::strcmp(argv[a], "--cases")) cases = split(argv[++a]);
    else if (has_value && !std::strcmp(argv[a], "--threads")) threads = split(argv[++a]);
    else if (has_value && !std::strcmp(argv[a], "--steps")) steps = std::stol(argv[++a]);
    else if (has_value && !std::strcmp(argv[a], "--skin")) skin = std::stod(argv[++a]);
    else {
      std::fprintf(stderr, usage, argv[0]);
      return 2;
    }
  }
  std::printf("case,discs,bonds,mean_contacts,threads,steps,ns_per_particle_step,ns_per_interaction_step,"
              "M_particle_steps_per_s,M_interaction_steps_per_s,rss_bytes_per_disc,rebuilds\n");
  for (const auto& name : cases) {
    for (const auto& th : threads) {
      solver::Model model;
      std::string label = name;
      if (name.rfind("lattice:", 0) == 0) {
        model = lattice_model(std::stol(name.substr(8)));
        label = "lattice_compression";
      } else {
        const std::string file = std::string(MDEM_SOURCE_DIR) + "/scenarios/bench/" + name + ".yaml";
        model = app::load_scenario(file).model;
      }
      model.settings.threads = std::stoi(th);
      if (skin > 0.0) model.settings.skin = skin;
      solver::Simulation sim(std::move(model));
      for (int k = 0; k < 50; ++k) sim.step();  // warm caches and the Verlet list
      const double inter0 = sim.mean_interactions() * static_cast<double>(sim.steps() + 1);
      const int64_t rebuilds0 = sim.neighbour_rebuilds();
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < steps; ++k)
        if (!sim.step()) {
          std::fprintf(stderr, "%s: %s\n", name.c_str(), sim.instability().c_str());
          return 1;
        }
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double inter = sim.mean_interactions() * static_cast<double>(sim.steps() + 1) - inter0;
      const double discs = static_cast<double>(sim.discs().size());
      const auto touching = static_cast<std::size_t>(sim.touching_contacts());
      const double ps = discs * static_cast<double>(steps);
      std::printf("%s,%zu,%zu,%zu,%s,%ld,%.2f,%.2f,%.2f,%.2f,%.0f,%lld\n", label.c_str(), sim.discs().size(),
                  sim.bonds().size(), touching, th.c_str(), steps, secs * 1e9 / ps, secs * 1e9 / inter,
                  ps / secs / 1e6, inter / secs / 1e6, peak_rss_bytes() / discs,
                  static_cast<long long>(sim.neighbour_rebuilds() - rebuilds0));
      std::fflush(stdout);
      if (memory) print_memory(sim);
    }
  }
  return 0;
}
