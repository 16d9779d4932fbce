// Two-column (time, acceleration) and single-column text records.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "mdem/input_error.hpp"
#include "records/checks.hpp"
#include "records/interpolate.hpp"
#include "records/readers.hpp"
#include "records/text_input.hpp"

namespace mdem::records {
namespace {

using text::fail;

// Smallest change the printed field can show: 1e-4 for "39.8800", 1e-9 for "1.25E-07".
double printed_resolution(std::string_view f) {
  const auto e = f.find_first_of("eEdD");
  const std::string_view mantissa = f.substr(0, e);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string_view::npos ? 0 : int(mantissa.size() - dot - 1);
  int exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view ex = f.substr(e + 1);
    if (!ex.empty() && ex.front() == '+') ex.remove_prefix(1);
    std::from_chars(ex.data(), ex.data() + ex.size(), exponent);  // the field already parsed as a number
  }
  return std::pow(10.0, exponent - decimals);
}

// How far a printed time may sit from the uniform grid: half its last printed digit
// (round-off of printing), at least 1e-6·dt, at most dt/4 so that a dropped or doubled
// sample is always caught.
double grid_tolerance(double resolution, double dt) {
  return std::min(std::max(0.5 * resolution * (1 + 1e-6), 1e-6 * dt), 0.25 * dt);
}

struct DataRow {
  int line;
  std::vector<text::Field> fields;
};

struct TextTable {
  std::string header;  // header lines joined with " | "
  std::vector<DataRow> rows;
};

// Splits header from data: header lines are those before the first line whose first
// field is a number. Every data line must then have exactly `columns` numeric fields.
TextTable read_table(const std::string& path, std::size_t columns, std::vector<std::string>& lines,
                     const char* what) {
  lines = text::read_lines(path);
  TextTable t;
  bool in_data = false;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const int line_no = int(li) + 1;
    const std::string_view line = lines[li];
    auto fields = text::split_fields(line);
    if (fields.empty() || fields.front().text.front() == '#') continue;
    if (!in_data && !text::parse_number(fields.front().text)) {
      const std::string h = text::trim(line);
      t.header += (t.header.empty() ? "" : " | ") + h;
      continue;
    }
    in_data = true;
    for (const auto& f : fields)
      if (!text::parse_number(f.text)) fail(path, line_no, f.column, std::string("expected a number, got ") + text::quote(f.text));
    if (fields.size() != columns)
      fail(path, line_no, fields.size() > columns ? fields[columns].column : 0,
           "expected " + std::string(what) + ", got " + std::to_string(fields.size()) + " field(s)");
    t.rows.push_back({line_no, std::move(fields)});
  }
  if (t.rows.empty())
    fail(path, int(lines.size()), 0, std::string("expected data lines of ") + what + ", found none");
  return t;
}

std::string describe(const TextTable& t, const std::string& path) {
  return t.header.empty() ? std::filesystem::path(path).filename().string() : t.header;
}

}  // namespace

Record read_two_column(const std::string& path, double to_si, UnevenStep uneven) {
  require_positive(to_si, "acceleration unit factor");
  std::vector<std::string> lines;
  const TextTable t = read_table(path, 2, lines, "2 columns (time [s], acceleration)");
  const std::size_t n = t.rows.size();
  if (n < 2) fail(path, t.rows[0].line, 0, "expected at least 2 data rows to know the time step, found 1");
  std::vector<double> time(n), acc(n);
  for (std::size_t k = 0; k < n; ++k) {
    time[k] = *text::parse_number(t.rows[k].fields[0].text);
    acc[k] = *text::parse_number(t.rows[k].fields[1].text) * to_si;
  }
  for (std::size_t k = 1; k < n; ++k)
    if (!(time[k] > time[k - 1]))
      fail(path, t.rows[k].line, t.rows[k].fields[0].column,
           "expected times increasing, got " + format_number(time[k]) + " after " + format_number(time[k - 1]));

  // Uniform when every step is the median step, and every time sits on the mean grid,
  // within the print round-off of the time column. The median finds the line of a
  // dropped sample; the grid check catches a slow drift of the step.
  double resolution = 0;
  for (const auto& row : t.rows) resolution = std::max(resolution, printed_resolution(row.fields[0].text));
  std::vector<double> steps(n - 1);
  for (std::size_t k = 1; k < n; ++k) steps[k - 1] = time[k] - time[k - 1];
  std::nth_element(steps.begin(), steps.begin() + long(steps.size() / 2), steps.end());
  const double median_step = steps[steps.size() / 2];
  const double dt = (time[n - 1] - time[0]) / double(n - 1);
  const double tol = grid_tolerance(resolution, dt);
  std::size_t off = 0;
  for (std::size_t k = 1; k < n && !off; ++k)
    if (std::abs(time[k] - time[k - 1] - median_step) > 2 * tol) off = k;
  for (std::size_t k = 1; k < n && !off; ++k)
    if (std::abs(time[k] - (time[0] + dt * double(k))) > tol) off = k;

  Record r;
  r.description = describe(t, path);
  r.acceleration.after_end = TimeSeries::AfterEnd::zero;
  r.acceleration.t0 = time[0];
  if (!off) {
    r.acceleration.dt = dt;
    r.acceleration.values = std::move(acc);
  } else if (uneven == UnevenStep::reject) {
    fail(path, t.rows[off].line, t.rows[off].fields[0].column,
         "expected a uniform time step of " + format_number(median_step) + " s, got a step of " +
             format_number(time[off] - time[off - 1]) + " s to " + format_number(time[off]) +
             " s (resample the record, or ask the reader to)");
  } else {
    double min_step = time[1] - time[0];
    for (std::size_t k = 2; k < n; ++k) min_step = std::min(min_step, time[k] - time[k - 1]);
    // Checked in double first: a tiny step would overflow the cast.
    const double steps = std::ceil((time[n - 1] - time[0]) / min_step - 1e-9);
    const auto m = steps > 100.0 * double(n) ? 100 * n + 1 : static_cast<std::size_t>(steps);
    if (m > 100 * n)
      fail(path, t.rows[off].line, t.rows[off].fields[0].column,
           "expected steps of similar size to resample, the smallest (" + format_number(min_step) +
               " s) would make " + std::to_string(m + 1) + " samples from " + std::to_string(n) + " rows");
    const double step = (time[n - 1] - time[0]) / double(m);
    std::vector<double> grid(m + 1);
    for (std::size_t k = 0; k <= m; ++k) grid[k] = time[0] + step * double(k);
    r.acceleration.dt = step;
    r.acceleration.values = interpolate(time, acc, grid, Interpolation::linear);
    r.description += " (resampled from " + std::to_string(n) + " unevenly spaced rows)";
  }
  r.npts = r.acceleration.values.size();
  r.dt = r.acceleration.dt;
  return r;
}

Record read_single_column(const std::string& path, double dt, double to_si) {
  require_positive(dt, "dt");
  require_positive(to_si, "acceleration unit factor");
  std::vector<std::string> lines;
  const TextTable t = read_table(path, 1, lines, "1 column (acceleration)");
  Record r;
  r.description = describe(t, path);
  r.acceleration.t0 = 0;
  r.acceleration.dt = dt;
  r.acceleration.after_end = TimeSeries::AfterEnd::zero;
  r.acceleration.values.reserve(t.rows.size());
  for (const auto& row : t.rows) r.acceleration.values.push_back(*text::parse_number(row.fields[0].text) * to_si);
  r.npts = r.acceleration.values.size();
  r.dt = dt;
  return r;
}

}  // namespace mdem::records
