// PEER AT2 reader: both header line-4 styles, units from header line 3.
#include <cmath>
#include <regex>

#include "mdem/input_error.hpp"
#include "records/checks.hpp"
#include "records/readers.hpp"
#include "records/text_input.hpp"
#include "records/units.hpp"

namespace mdem::records {
namespace {

using text::fail;

constexpr int header_lines = 4;

// Line 3: "ACCELERATION TIME HISTORY IN UNITS OF G[.]" → factor to m/s².
double header_units(const std::string& path, const std::string& line3, std::string* unit_written) {
  static const std::regex kind(R"(\b(VELOCITY|DISPLACEMENT)\b)", std::regex::icase);
  std::smatch m;
  if (std::regex_search(line3, m, kind))
    fail(path, 3, int(m.position(1)) + 1,
         "expected an acceleration record (AT2), got a " + m.str(1) + " time history");
  static const std::regex units(R"(UNITS\s+OF\s+([^\s,]+))", std::regex::icase);
  if (!std::regex_search(line3, m, units))
    fail(path, 3, 1, "expected the PEER AT2 units line \"... IN UNITS OF G\", got " + text::quote(line3));
  std::string unit = m.str(1);
  while (!unit.empty() && (unit.back() == '.' || unit.back() == ';')) unit.pop_back();
  *unit_written = unit;
  try {
    return acceleration_unit(unit);
  } catch (const InputError&) {
    fail(path, 3, int(m.position(1)) + 1,
         "expected the units G, CM/S/S or CM/S^2, got " + text::quote(unit));
  }
}

struct NptsDt {
  long npts;
  double dt;
};

// Line 4 in either style: "NPTS=  4000, DT= .01000 SEC" or "7165    0.0050    NPTS, DT".
NptsDt header_npts_dt(const std::string& path, const std::string& line4) {
  static const std::regex old_npts(R"(NPTS\s*=\s*([^\s,]+))", std::regex::icase);
  static const std::regex old_dt(R"(\bDT\s*=\s*([^\s,]+))", std::regex::icase);
  static const std::regex new_style(R"(^\s*([^\s,]+)[\s,]+([^\s,]+)[\s,]+NPTS\s*,\s*DT\b)", std::regex::icase);
  const std::string expected =
      "expected the PEER AT2 line \"NPTS=  4000, DT= .01000 SEC\" or \"4000  0.0100  NPTS, DT\", got " +
      text::quote(line4);
  std::smatch mn, md;
  std::string npts_text, dt_text;
  int npts_col = 1, dt_col = 1;
  if (std::regex_search(line4, mn, old_npts) && std::regex_search(line4, md, old_dt)) {
    npts_text = mn.str(1), npts_col = int(mn.position(1)) + 1;
    dt_text = md.str(1), dt_col = int(md.position(1)) + 1;
  } else if (std::regex_search(line4, mn, new_style)) {
    npts_text = mn.str(1), npts_col = int(mn.position(1)) + 1;
    dt_text = mn.str(2), dt_col = int(mn.position(2)) + 1;
  } else {
    fail(path, 4, 1, expected);
  }
  const auto npts = text::parse_number(npts_text);
  if (!npts || *npts < 1 || *npts != std::floor(*npts) || *npts > 1e9)
    fail(path, 4, npts_col, "NPTS: expected a positive whole number, got " + text::quote(npts_text));
  const auto dt = text::parse_number(dt_text);
  if (!dt || !(*dt > 0)) fail(path, 4, dt_col, "DT: expected a positive time step [s], got " + text::quote(dt_text));
  return {long(*npts), *dt};
}

}  // namespace

Record read_peer_at2(const std::string& path) {
  const auto lines = text::read_lines(path);
  if (lines.size() < std::size_t(header_lines))
    fail(path, int(lines.size()) + 1, 1,
         "expected a 4-line PEER AT2 header, the file ends after " + std::to_string(lines.size()) + " line(s)");
  std::string unit;
  const double to_si = header_units(path, lines[2], &unit);
  const NptsDt h = header_npts_dt(path, lines[3]);
  std::size_t text_bytes = 0;
  for (const auto& l : lines) text_bytes += l.size() + 1;

  Record r;
  r.description = text::trim(lines[1]);
  if (r.description.empty()) r.description = text::trim(lines[0]);
  r.npts = std::size_t(h.npts);
  r.dt = h.dt;
  r.unit = unit;
  r.unit_to_si = to_si;
  r.acceleration.t0 = 0;
  r.acceleration.dt = h.dt;
  r.acceleration.after_end = TimeSeries::AfterEnd::zero;
  auto& v = r.acceleration.values;
  // The header's NPTS is not trusted for memory: a value takes at least two bytes of text.
  v.reserve(std::min<std::size_t>(r.npts, text_bytes / 2 + 1));
  int last_data_line = header_lines;
  for (std::size_t li = header_lines; li < lines.size(); ++li) {
    const int line_no = int(li) + 1;
    for (const auto& f : text::split_fields(lines[li])) {
      const auto x = text::parse_number(f.text);
      if (!x) fail(path, line_no, f.column, "expected a number (acceleration value), got " + text::quote(f.text));
      if (v.size() == r.npts)
        fail(path, line_no, f.column,
             "expected NPTS = " + std::to_string(r.npts) + " values (header line 4), found more");
      v.push_back(*x * to_si);
      if (!r.first_data_line) r.first_data_line = line_no;
      last_data_line = line_no;
    }
  }
  if (v.size() != r.npts)
    fail(path, last_data_line, 0,
         "expected NPTS = " + std::to_string(r.npts) + " values (header line 4), found " + std::to_string(v.size()));
  return r;
}

}  // namespace mdem::records
