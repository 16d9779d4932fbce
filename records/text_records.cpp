// Two-column (time, acceleration) and single-column text records.
#include <algorithm>
#include <charconv>
#include <cctype>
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

struct HeaderLine {
  int line;
  std::string text;
};

struct TextTable {
  std::vector<std::string> lines;  // the file: the fields of `rows` view into it
  std::vector<HeaderLine> header;  // lines before the data
  std::vector<DataRow> rows;
  std::size_t columns = 0;         // fields on every data line
  std::string description() const {
    std::string d;
    for (const auto& h : header) d += (d.empty() ? "" : " | ") + h.text;
    return d;
  }
};

// Splits header from data: header lines are those before the first line whose first
// field is a number. Every data line must then have `columns` numeric fields, or, with
// columns = 0, as many as the first data line (at least 2). `what` names the expected
// columns, `hint` is added when the count is wrong.
TextTable read_table(const std::string& path, std::size_t columns, const std::string& what,
                     const std::string& hint = "") {
  TextTable t;
  t.lines = text::read_lines(path);
  const std::vector<std::string>& lines = t.lines;
  t.columns = columns;
  bool in_data = false;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const int line_no = int(li) + 1;
    const std::string_view line = lines[li];
    auto fields = text::split_fields(line);
    if (fields.empty() || fields.front().text.front() == '#') continue;
    if (!in_data && !text::parse_number(fields.front().text)) {
      t.header.push_back({line_no, text::trim(line)});
      continue;
    }
    in_data = true;
    for (const auto& f : fields)
      if (!text::parse_number(f.text)) fail(path, line_no, f.column, std::string("expected a number, got ") + text::quote(f.text));
    if (t.columns == 0) {
      if (fields.size() < 2)
        fail(path, line_no, 0, "expected " + what + ", got " + std::to_string(fields.size()) + " field(s)");
      t.columns = fields.size();
    }
    if (fields.size() != t.columns)
      fail(path, line_no, fields.size() > t.columns ? fields[t.columns].column : 0,
           "expected " + (columns ? what : std::to_string(t.columns) + " columns as on line " +
                                               std::to_string(t.rows.front().line)) +
               ", got " + std::to_string(fields.size()) + " field(s)" + (columns ? hint : ""));
    t.rows.push_back({line_no, std::move(fields)});
  }
  if (t.rows.empty())
    fail(path, int(lines.size()), 0, "expected data lines of " + what + ", found none");
  return t;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The fields of a header line naming columns: split at tabs, commas or semicolons when it
// has them ("time [s], NS [g], EW [g]"), else at spaces ("t NS EW UD").
std::vector<std::string> header_names(const std::string& line) {
  std::vector<std::string> out;
  const bool delimited = line.find_first_of("\t,;") != std::string::npos;
  std::size_t i = 0;
  while (i <= line.size()) {
    const std::size_t e = delimited ? line.find_first_of("\t,;", i) : line.find(' ', i);
    const std::string field = text::trim(line.substr(i, e == std::string::npos ? std::string::npos : e - i));
    if (!field.empty() || delimited) out.push_back(field);
    if (e == std::string::npos) break;
    i = e + 1;
  }
  return out;
}

// The 1-based column the caller chose, checked against the table.
std::size_t chosen_column(const std::string& path, const TextTable& t, const Column& c) {
  const int first = t.rows.front().line;
  if (c.name.empty()) {
    const std::size_t n = c.number == 0 ? 2 : std::size_t(c.number);
    if (c.number == 1 || c.number < 0 || n > t.columns)
      fail(path, first, 0,
           "column: expected a column from 2 to " + std::to_string(t.columns) +
               " (column 1 is time), got " + std::to_string(c.number));
    return n;
  }
  // The last header line with one name per column (units and comments may come before it).
  for (auto h = t.header.rbegin(); h != t.header.rend(); ++h) {
    const auto names = header_names(h->text);
    if (names.size() != t.columns) continue;
    std::size_t found = 0;
    std::string listed;
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string whole = lower(names[k]);
      const std::string word = whole.substr(0, whole.find_first_of(" ([{"));  // "EW" of "EW [g]"
      listed += (k ? ", " : "") + names[k];
      if (whole != lower(c.name) && word != lower(c.name)) continue;
      if (found) fail(path, h->line, 0, "column " + text::quote(c.name) + ": expected one column of that name, got columns " +
                                            std::to_string(found) + " and " + std::to_string(k + 1));
      found = k + 1;
    }
    if (!found)
      fail(path, h->line, 0, "column: expected one of the header's names (" + listed + "), got " + text::quote(c.name));
    if (found == 1) fail(path, h->line, 0, "column " + text::quote(c.name) + ": expected an acceleration column, got column 1 (time)");
    return found;
  }
  fail(path, first, 0,
       "column " + text::quote(c.name) + ": expected a header line naming the " + std::to_string(t.columns) +
           " columns, found none (give the column's number instead)");
}

// The rows interpolated linearly onto t0 + k·step, k = 0 … ⌈(t_last − t0)/step⌉, at most 100×
// the rows; as resampled() does, a last point past the last row takes the after-end value, 0.
std::vector<double> onto_grid(const std::string& path, const DataRow& at_row, const std::vector<double>& time,
                              const std::vector<double>& acc, double step, const std::string& why) {
  const std::size_t n = time.size();
  // Checked in double first: a tiny step would overflow the cast.
  const double steps = std::ceil((time[n - 1] - time[0]) / step - 1e-9);
  if (!(steps <= 100.0 * double(n)))
    fail(path, at_row.line, at_row.fields[0].column,
         "expected steps of similar size to resample, " + why + " (" + format_number(step) + " s) would make " +
             format_number(steps + 1) + " samples from " + std::to_string(n) + " rows");
  const auto m = static_cast<std::size_t>(steps);
  std::vector<double> grid(m + 1);
  for (std::size_t k = 0; k <= m; ++k) grid[k] = time[0] + step * double(k);
  std::vector<double> out = interpolate(time, acc, grid, Interpolation::linear);
  const double slack = 1e-9 * step;  // as the ceil above: a grid point on the last row is inside
  for (std::size_t k = 0; k <= m; ++k)
    if (grid[k] > time[n - 1] + slack) out[k] = 0.0;
  return out;
}

}  // namespace

Record read_time_columns(const std::string& path, double to_si, const TextRecordOptions& options) {
  require_positive(to_si, "acceleration unit factor");
  if (options.resample_dt != 0) require_positive(options.resample_dt, "resample");
  const Column& choice = options.column;
  const bool chosen = choice.number != 0 || !choice.name.empty();
  const TextTable t =
      read_table(path, chosen ? 0 : 2, chosen ? "a time column and one or more acceleration columns" : "2 columns (time [s], acceleration)",
                 "; for a file of several components choose one with `column` (its number, or its name in the header)");
  const std::size_t col = chosen_column(path, t, choice);
  const std::size_t n = t.rows.size();
  if (n < 2) fail(path, t.rows[0].line, 0, "expected at least 2 data rows to know the time step, found 1");
  std::vector<double> time(n), acc(n);
  for (std::size_t k = 0; k < n; ++k) {
    time[k] = *text::parse_number(t.rows[k].fields[0].text);
    acc[k] = *text::parse_number(t.rows[k].fields[col - 1].text) * to_si;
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
  r.description = t.header.empty() ? std::filesystem::path(path).filename().string() : t.description();
  if (chosen) r.description += " (column " + std::to_string(col) + ")";
  r.first_data_line = t.rows.front().line;
  r.acceleration.after_end = TimeSeries::AfterEnd::zero;
  r.acceleration.t0 = time[0];
  if (options.resample_dt > 0) {
    r.acceleration.dt = options.resample_dt;
    r.acceleration.values = onto_grid(path, t.rows[0], time, acc, options.resample_dt, "the step asked for");
    r.description += " (resampled to " + format_number(options.resample_dt) + " s from " + std::to_string(n) + " rows)";
  } else if (!off) {
    r.acceleration.dt = dt;
    r.acceleration.values = std::move(acc);
  } else if (options.uneven == UnevenStep::reject) {
    fail(path, t.rows[off].line, t.rows[off].fields[0].column,
         "expected a uniform time step of " + format_number(median_step) + " s, got a step of " +
             format_number(time[off] - time[off - 1]) + " s to " + format_number(time[off]) +
             " s (resample the record, or let mdem interpolate it with `resample: <time step>`)");
  } else {
    double min_step = time[1] - time[0];
    for (std::size_t k = 2; k < n; ++k) min_step = std::min(min_step, time[k] - time[k - 1]);
    // The smallest step, shortened to divide the record's length, so the last row is a sample.
    const double steps_d = std::ceil((time[n - 1] - time[0]) / min_step - 1e-9);
    const double step = steps_d <= 100.0 * double(n) ? (time[n - 1] - time[0]) / steps_d : min_step;
    r.acceleration.dt = step;
    r.acceleration.values = onto_grid(path, t.rows[off], time, acc, step, "the smallest");
    r.description += " (resampled from " + std::to_string(n) + " unevenly spaced rows)";
  }
  r.npts = r.acceleration.values.size();
  r.dt = r.acceleration.dt;
  return r;
}

Record read_two_column(const std::string& path, double to_si, UnevenStep uneven) {
  TextRecordOptions o;
  o.uneven = uneven;
  return read_time_columns(path, to_si, o);
}

Record read_single_column(const std::string& path, double dt, double to_si) {
  require_positive(dt, "dt");
  require_positive(to_si, "acceleration unit factor");
  const TextTable t = read_table(path, 1, "1 column (acceleration)");
  Record r;
  r.description = t.header.empty() ? std::filesystem::path(path).filename().string() : t.description();
  r.first_data_line = t.rows.front().line;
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
