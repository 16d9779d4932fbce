// The calibration journal (see journal.hpp). File layout: an 8-byte magic, then records of
// [u64 payload size][u64 key][payload][u64 XXH3-64 of key and payload]; the payload is the
// LabResult field by field (little-endian host layout: the journal is a scratch file of one
// machine, deleted once the calibration finishes).
#include "calibrate/journal.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <vector>

#include "mdem/hash.hpp"
#include "mdem/physics_version.hpp"

namespace mdem::calibrate {

namespace {

// The last byte is the format: '1' FNV-1a checksums, '2' XXH3-64 checksums and keys, '3' the
// fracture energy of a test's tail; keys include the physics version.
constexpr char kMagic[8] = {'M', 'D', 'E', 'M', 'J', 'R', 'N', '3'};

class Writer {
 public:
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    out.insert(out.end(), p, p + sizeof v);
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    value(static_cast<uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const char*>(v.data());
    out.insert(out.end(), p, p + v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(static_cast<uint64_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
  std::vector<char> out;
};

class Reader {
 public:
  Reader(const char* p, std::size_t n) : p_(p), end_(p + n) {}
  template <typename T>
  void value(T& v) {
    need(sizeof v);
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
  }
  template <typename T>
  void array(std::vector<T>& v) {
    uint64_t n = 0;
    value(n);
    if (n > static_cast<uint64_t>(end_ - p_) / sizeof(T)) throw std::runtime_error("bad array length");
    v.resize(n);
    if (n) std::memcpy(v.data(), p_, n * sizeof(T));
    p_ += n * sizeof(T);
  }
  void text(std::string& s) {
    uint64_t n = 0;
    value(n);
    need(n);
    s.assign(p_, n);
    p_ += n;
  }
  bool done() const { return p_ == end_; }

 private:
  void need(uint64_t n) const {
    if (n > static_cast<uint64_t>(end_ - p_)) throw std::runtime_error("record too short");
  }
  const char* p_;
  const char* end_;
};

// The same visit both ways: one list of fields, so reading cannot drift from writing.
template <typename IO, typename R>
void fields(IO& io, R& r) {
  io.value(r.kind); io.value(r.peak_stress); io.value(r.strain_at_peak); io.value(r.youngs_modulus);
  io.value(r.poisson_ratio); io.value(r.peak_passed); io.value(r.steps); io.value(r.dt); io.value(r.discs);
  io.value(r.bonds); io.value(r.cracks_tension); io.value(r.cracks_shear); io.value(r.wall_time);
  io.value(r.tail_reached); io.value(r.fracture_energy);
  io.text(r.failure);
  io.array(r.curve.time); io.array(r.curve.strain); io.array(r.curve.gauge_strain); io.array(r.curve.stress);
  io.array(r.curve.lateral_strain); io.array(r.curve.cracks_tension); io.array(r.curve.cracks_shear);
}

uint64_t record_checksum(uint64_t key, const char* payload, std::size_t n) {
  Hasher h;
  h.value(key);
  h.bytes(payload, n);
  return h.digest();
}

}  // namespace

LabJournal::LabJournal(std::string path) : path_(std::move(path)) {
  std::vector<char> data;
  if (std::FILE* in = std::fopen(path_.c_str(), "rb")) {
    char buf[1 << 16];
    for (std::size_t got; (got = std::fread(buf, 1, sizeof buf, in)) > 0;) data.insert(data.end(), buf, buf + got);
    std::fclose(in);
  }
  std::size_t good = 0;  // bytes of whole, verified records (with the magic)
  if (!data.empty()) {
    if (data.size() >= sizeof kMagic && std::memcmp(data.data(), kMagic, sizeof kMagic - 1) == 0 &&
        data[sizeof kMagic - 1] != kMagic[sizeof kMagic - 1])
      throw std::runtime_error(path_ + ": calibration journal of format " + std::string(1, data[sizeof kMagic - 1]) +
                               ", this mdem reads format " + std::string(1, kMagic[sizeof kMagic - 1]) +
                               " (written by another version of mdem: remove it to start afresh)");
    if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
      throw std::runtime_error(path_ + ": not a calibration journal (remove it to start afresh)");
    good = sizeof kMagic;
    while (data.size() - good >= 16) {
      uint64_t size = 0, key = 0, sum = 0;
      std::memcpy(&size, data.data() + good, 8);
      std::memcpy(&key, data.data() + good + 8, 8);
      if (size > data.size() - good - 16 || data.size() - good - 16 - size < 8) break;  // torn tail
      const char* payload = data.data() + good + 16;
      std::memcpy(&sum, payload + size, 8);
      if (sum != record_checksum(key, payload, size)) break;  // torn or damaged: stop here
      LabResult r;
      Reader rd(payload, size);
      fields(rd, r);
      if (!rd.done()) throw std::runtime_error(path_ + ": journal record of unexpected size");
      tests_[key] = std::move(r);
      good += 16 + size + 8;
    }
  }
  loaded_ = tests_.size();
  // Append after the verified part; a torn or damaged tail is cut off by rewriting what was good.
  if (!data.empty() && good == data.size()) {
    file_ = std::fopen(path_.c_str(), "ab");
  } else {
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_ && data.empty()) std::fwrite(kMagic, 1, sizeof kMagic, file_);
    else if (file_) std::fwrite(data.data(), 1, good, file_);
  }
  if (!file_ || std::fflush(file_) != 0) throw std::runtime_error(path_ + ": cannot write the calibration journal");
}

LabJournal::~LabJournal() {
  if (file_) std::fclose(file_);
}

uint64_t LabJournal::key(const LabSpecimen& s, const solver::Material& m, LabTestKind kind, const LabSettings& ls) {
  Hasher h;
  h.value(kPhysicsVersion);
  const solver::Assembly& a = s.assembly;
  h.value(a.thickness); h.array(a.x); h.array(a.z); h.array(a.radius); h.array(a.division); h.array(a.support);
  h.value(s.width); h.value(s.height);
  for (double v : {m.density, m.packing_fraction, m.kn_contact, m.ks_contact, m.kn_pore, m.ks_pore, m.alpha, m.beta,
                   m.cohesion, m.pore_friction, m.contact_friction, m.dashpot_ratio, m.softening_opening,
                   m.compression_peak_strain, m.compression_shape})
    h.value(v);
  h.value(kind);
  for (double v : {ls.strain_rate, ls.sample_strain, ls.max_strain, ls.stop_fraction, ls.stop_strain, ls.dashpot_ratio,
                   ls.tail_fraction})
    h.value(v);
  return h.digest();  // ls.threads is left out: results do not depend on it
}

std::optional<LabResult> LabJournal::recall(uint64_t key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = tests_.find(key);
  if (it == tests_.end()) return std::nullopt;
  ++recalled_;
  return it->second;
}

int64_t LabJournal::recalled() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recalled_;
}

void LabJournal::record(uint64_t key, const LabResult& result) {
  Writer w;
  fields(w, result);
  const uint64_t size = w.out.size(), sum = record_checksum(key, w.out.data(), w.out.size());
  std::lock_guard<std::mutex> lock(mutex_);
  tests_[key] = result;
  const bool ok = std::fwrite(&size, 8, 1, file_) == 1 && std::fwrite(&key, 8, 1, file_) == 1 &&
                  std::fwrite(w.out.data(), 1, w.out.size(), file_) == w.out.size() &&
                  std::fwrite(&sum, 8, 1, file_) == 1 && std::fflush(file_) == 0;
  // A system_error, so that `mdem calibrate` tells a full disk (exit 5) from bad input.
  if (!ok) throw std::system_error(errno, std::generic_category(), path_ + ": cannot write the calibration journal");
}

LabResult run_or_recall(LabJournal* journal, const LabSpecimen& specimen, const solver::Material& material,
                        LabTestKind kind, const LabSettings& settings) {
  if (!journal) return run_lab_test(specimen, material, kind, settings);
  const uint64_t key = LabJournal::key(specimen, material, kind, settings);
  if (auto known = journal->recall(key)) return *std::move(known);
  LabResult r = run_lab_test(specimen, material, kind, settings);
  journal->record(key, r);
  return r;
}

}  // namespace mdem::calibrate
