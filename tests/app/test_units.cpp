// parse_quantity: every accepted unit to SI, and the messages for values that are not quantities.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "app/units.hpp"

namespace mdem::app {
namespace {

// The table's factors are exact or one rounding away (mul/div of exact decimals), so 1e-12
// relative is far above any rounding and far below any wrong prefix.
void expect_si(const std::string& text, Dimension d, double si) {
  SCOPED_TRACE(text);
  EXPECT_LE(std::abs(parse_quantity(text, d) - si), 1e-12 * std::abs(si));
}

std::string error_of(const std::string& text, Dimension d) {
  try {
    parse_quantity(text, d);
  } catch (const UnitError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Units, Dimensionless) {
  expect_si("0.2", Dimension::dimensionless, 0.2);
  expect_si("-3", Dimension::dimensionless, -3);
  expect_si("+4e2", Dimension::dimensionless, 400);
  expect_si("5 %", Dimension::dimensionless, 0.05);
  expect_si("2.5‰", Dimension::dimensionless, 0.0025);
}

TEST(Units, Length) {
  expect_si("1.0 m", Dimension::length, 1.0);
  expect_si("100 cm", Dimension::length, 1.0);
  expect_si("25 mm", Dimension::length, 0.025);
  expect_si("10mm", Dimension::length, 0.01);
  expect_si("  10 mm  ", Dimension::length, 0.01);
  expect_si("40 um", Dimension::length, 40e-6);
  expect_si("40 µm", Dimension::length, 40e-6);
  expect_si("1.5 km", Dimension::length, 1500);
  expect_si("-2 m", Dimension::length, -2);
}

TEST(Units, Time) {
  expect_si("0.2 s", Dimension::time, 0.2);
  expect_si("5 ms", Dimension::time, 0.005);
  expect_si("0.5 ms", Dimension::time, 0.0005);
  expect_si("20 us", Dimension::time, 20e-6);
  expect_si("20 µs", Dimension::time, 20e-6);
  expect_si("2 min", Dimension::time, 120);
}

TEST(Units, MassAndDensities) {
  expect_si("1.5 kg", Dimension::mass, 1.5);
  expect_si("2400 kg/m3", Dimension::density, 2400);
  expect_si("2400 kg/m^3", Dimension::density, 2400);
  expect_si("2400 kg/m³", Dimension::density, 2400);
  expect_si("2.4 g/cm3", Dimension::density, 2400);
  expect_si("240 kg/m2", Dimension::area_density, 240);
  expect_si("240 kg/m²", Dimension::area_density, 240);
}

TEST(Units, Pressure) {
  expect_si("33 GPa", Dimension::pressure, 33e9);
  expect_si("30 MPa", Dimension::pressure, 30e6);
  expect_si("2.9 MPa", Dimension::pressure, 2.9e6);
  expect_si("100 kPa", Dimension::pressure, 1e5);
  expect_si("7 Pa", Dimension::pressure, 7);
  expect_si("7 N/m2", Dimension::pressure, 7);
  expect_si("7 kN/m^2", Dimension::pressure, 7e3);
  expect_si("30 N/mm2", Dimension::pressure, 30e6);
  expect_si("30 N/mm²", Dimension::pressure, 30e6);
  // 1 psi = 0.45359237 kg · 9.80665 m/s² / (0.0254 m)², exactly by definition.
  expect_si("1 psi", Dimension::pressure, 0.45359237 * 9.80665 / (0.0254 * 0.0254));
  expect_si("4 ksi", Dimension::pressure, 4000 * 0.45359237 * 9.80665 / (0.0254 * 0.0254));
}

TEST(Units, ForceAndStiffness) {
  expect_si("12 N", Dimension::force, 12);
  expect_si("12 kN", Dimension::force, 12e3);
  expect_si("1.2 MN", Dimension::force, 1.2e6);
  expect_si("1e9 N/m", Dimension::stiffness, 1e9);
  expect_si("3 kN/m", Dimension::stiffness, 3e3);
  expect_si("3 MN/m", Dimension::stiffness, 3e6);
  expect_si("3 GN/m", Dimension::stiffness, 3e9);
  expect_si("3 N/mm", Dimension::stiffness, 3e3);
  expect_si("3 kN/mm", Dimension::stiffness, 3e6);
}

TEST(Units, AccelerationAndVelocity) {
  expect_si("980 gal", Dimension::acceleration, 9.8);
  expect_si("980 Gal", Dimension::acceleration, 9.8);
  expect_si("0.5 g", Dimension::acceleration, 0.5 * 9.80665);
  expect_si("9.81 m/s2", Dimension::acceleration, 9.81);
  expect_si("9.81 m/s^2", Dimension::acceleration, 9.81);
  expect_si("9.81 m/s²", Dimension::acceleration, 9.81);
  expect_si("981 cm/s2", Dimension::acceleration, 9.81);
  expect_si("9810 mm/s2", Dimension::acceleration, 9.81);
  expect_si("0.5 m/s", Dimension::velocity, 0.5);
  expect_si("50 cm/s", Dimension::velocity, 0.5);
  expect_si("500 mm/s", Dimension::velocity, 0.5);
  expect_si("3.7 km/s", Dimension::velocity, 3700);
}

TEST(Units, FrequencyAndAngle) {
  expect_si("2 Hz", Dimension::frequency, 2);
  expect_si("1.5 kHz", Dimension::frequency, 1500);
  expect_si("30 deg", Dimension::angle, std::numbers::pi / 6);
  expect_si("30°", Dimension::angle, std::numbers::pi / 6);
  expect_si("0.3 rad", Dimension::angle, 0.3);
}

TEST(Units, EveryDimensionHasUnitsAndAName) {
  for (int i = 0; i <= int(Dimension::area_density); ++i) {
    const auto d = Dimension(i);
    EXPECT_FALSE(units_of(d).empty()) << i;
    EXPECT_FALSE(dimension_name(d).empty()) << i;
  }
}

TEST(Units, DimensionedNumberWithoutUnitIsRejected) {
  EXPECT_EQ(error_of("25", Dimension::length), "expected a length with a unit, e.g. `25 mm`, got \"25\"");
  EXPECT_EQ(error_of("0.2", Dimension::time), "expected a time with a unit, e.g. `0.2 s`, got \"0.2\"");
  EXPECT_EQ(error_of("980", Dimension::acceleration),
            "expected an acceleration with a unit, e.g. `9.81 m/s2`, got \"980\"");
}

TEST(Units, WrongDimensionNamesWhatWasExpected) {
  EXPECT_EQ(error_of("33 GPa", Dimension::length),
            "expected a length (m, cm, mm, um, km), got \"33 GPa\", which is a pressure");
  EXPECT_EQ(error_of("0.5 g", Dimension::time),
            "expected a time (s, ms, us, min, h), got \"0.5 g\", which is an acceleration");
  EXPECT_EQ(error_of("5 mm", Dimension::dimensionless), "expected a plain number, got \"5 mm\", which is a length");
  EXPECT_EQ(error_of("2 Hz", Dimension::angle), "expected an angle (rad, deg), got \"2 Hz\", which is a frequency");
}

TEST(Units, UnknownUnitSuggestsTheRightCase) {
  EXPECT_EQ(error_of("30 mpa", Dimension::pressure),
            "expected a pressure (Pa, kPa, MPa, GPa, N/m2, kN/m2, N/mm2, psi, ksi), got \"30 mpa\": "
            "unknown unit `mpa`; did you mean `MPa`?");
  EXPECT_EQ(error_of("3 furlong", Dimension::length),
            "expected a length (m, cm, mm, um, km), got \"3 furlong\": unknown unit `furlong`");
  EXPECT_EQ(error_of("2 hz", Dimension::frequency),
            "expected a frequency (Hz, kHz), got \"2 hz\": unknown unit `hz`; did you mean `Hz`?");
}

TEST(Units, NotANumber) {
  EXPECT_EQ(error_of("mm", Dimension::length), "expected a length like `25 mm`, got \"mm\"");
  EXPECT_EQ(error_of("", Dimension::length), "expected a length like `25 mm`, got \"\"");
  EXPECT_EQ(error_of("abc", Dimension::dimensionless), "expected a plain number, got \"abc\"");
  EXPECT_EQ(error_of("nan", Dimension::dimensionless), "expected a plain number, got \"nan\"");
  EXPECT_EQ(error_of("inf m", Dimension::length), "expected a length like `25 mm`, got \"inf m\"");
  EXPECT_EQ(error_of("1e999 m", Dimension::length), "expected a length like `25 mm`, got \"1e999 m\"");
  EXPECT_EQ(error_of("+-1 m", Dimension::length), "expected a length like `25 mm`, got \"+-1 m\"");
}

}  // namespace
}  // namespace mdem::app
