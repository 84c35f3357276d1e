// NREL SPA: the report's worked example (NREL/TP-560-34302, table A5.1 and the intermediate values
// it lists), sunrise/sunset against the report's tester and independent published cases, ΔT.
#include <gtest/gtest.h>

#include <cmath>

#include "dusk/astro/spa.h"

namespace dusk::astro {
namespace {

// 2003-10-17 12:30:30 local time, UTC-7; Golden, Colorado.
Observer reportObserver() {
  Observer o;
  o.latitude_deg = 39.742476;
  o.longitude_deg = -105.1786;
  o.elevation_m = 1830.14;
  o.pressure_mbar = 820;
  o.temperature_c = 11;
  o.refraction_at_horizon_deg = 0.5667;
  return o;
}
double reportJd() { return julianDay(2003, 10, 17.0 + (19.0 + 30.0 / 60.0 + 30.0 / 3600.0) / 24.0); }

TEST(Spa, ReportExampleIntermediateValues) {
  const SolarPosition p = solarPosition(reportJd(), 67.0, reportObserver());
  EXPECT_NEAR(p.jd, 2452930.312847, 1e-6);
  EXPECT_NEAR(p.l_deg, 24.0182616917, 1e-6);
  EXPECT_NEAR(p.b_deg, -0.0001011219, 1e-9);
  EXPECT_NEAR(p.r_au, 0.9965422974, 1e-9);
  EXPECT_NEAR(p.dpsi_deg, -0.00399840, 1e-8);
  EXPECT_NEAR(p.deps_deg, 0.00166657, 1e-8);
  EXPECT_NEAR(p.epsilon_deg, 23.440465, 1e-6);
  EXPECT_NEAR(p.lambda_deg, 204.0085519281, 1e-6);
  EXPECT_NEAR(p.nu_deg, 318.511910, 1e-5);
  EXPECT_NEAR(p.alpha_deg, 202.227408, 1e-6);
  EXPECT_NEAR(p.delta_deg, -9.31434, 1e-5);
  EXPECT_NEAR(p.hour_angle_deg, 11.105902, 1e-5);
  EXPECT_NEAR(p.alpha_topo_deg, 202.22704, 1e-5);
  EXPECT_NEAR(p.delta_topo_deg, -9.316179, 1e-6);
  EXPECT_NEAR(p.hour_angle_topo_deg, 11.10627, 1e-5);
  EXPECT_NEAR(p.elevation_geometric_deg, 39.872046, 1e-6);
  EXPECT_NEAR(p.refraction_deg, 0.016332, 1e-6);
}

TEST(Spa, ReportExampleZenithAndAzimuth) {
  // The issue asks for 0.001°; the implementation reproduces the report to its printed digits.
  const SolarPosition p = solarPosition(reportJd(), 67.0, reportObserver());
  EXPECT_NEAR(p.zenith_deg, 50.111622, 1e-6);
  EXPECT_NEAR(p.azimuth_deg, 194.340241, 1e-6);
  EXPECT_NEAR(p.elevation_deg, 39.888378, 1e-6);
  EXPECT_NEAR(p.equation_of_time_min, 14.641503, 1e-4);
}

double localHours(double ut_fraction, double tz_hours) {
  double h = 24.0 * (ut_fraction + tz_hours / 24.0);
  return h - 24.0 * std::floor(h / 24.0);
}

TEST(Spa, ReportExampleSunriseSunset) {
  const double jd0 = julianDay(2003, 10, 17.0);
  const Observer o = reportObserver();
  const DayEvent ev = solarCrossing(jd0, 67.0, o, sunriseElevation(o));
  ASSERT_TRUE(ev.rising && ev.setting);
  // The report's tester prints 06:12:43 and 17:20:19 local time (truncated to the second).
  EXPECT_NEAR(localHours(*ev.rising, -7) * 3600.0, 6 * 3600 + 12 * 60 + 43.5, 0.5);
  EXPECT_NEAR(localHours(*ev.setting, -7) * 3600.0, 17 * 3600 + 20 * 60 + 19.5, 0.5);
  // Transit: the sun crosses the meridian, so the local hour angle is zero there.
  const double transit = solarTransit(jd0, 67.0, o);
  const SolarPosition at = solarPosition(jd0 + transit, 67.0, o);
  EXPECT_NEAR(std::remainder(at.hour_angle_topo_deg, 360.0), 0.0, 0.01);
  EXPECT_NEAR(localHours(transit, -7), 11.0 + 46.0 / 60.0, 2.0 / 60.0);  // about 11:46 MST
}

struct RiseSetCase {
  int year, month, day;
  double lat, lon;
  int rise_h, rise_m, rise_s, set_h, set_m, set_s;  // UTC
};

TEST(Spa, SunriseSunsetPublishedCasesUtc) {
  // Independent reference values (UTC, ΔT 64 s, sea level) used by pvlib's SPA tests.
  const RiseSetCase cases[] = {
      {1996, 7, 5, -35.0, 0.0, 7, 8, 15, 17, 1, 4},
      {2004, 12, 4, -35.0, 0.0, 4, 38, 57, 19, 2, 2},
      {1994, 1, 2, 35.0, 0.0, 7, 8, 12, 16, 59, 55},
  };
  for (const RiseSetCase& c : cases) {
    Observer o;
    o.latitude_deg = c.lat;
    o.longitude_deg = c.lon;
    const DayEvent ev = solarCrossing(julianDay(c.year, c.month, c.day), 64.0, o, sunriseElevation(o));
    ASSERT_TRUE(ev.rising && ev.setting);
    EXPECT_NEAR(*ev.rising * 86400.0, c.rise_h * 3600 + c.rise_m * 60 + c.rise_s, 1.0) << c.year;
    EXPECT_NEAR(*ev.setting * 86400.0, c.set_h * 3600 + c.set_m * 60 + c.set_s, 1.0) << c.year;
  }
}

TEST(Spa, CrossingsAreWhereTheSunIs) {
  // At each computed twilight instant the sun's geometric elevation is the one asked for.
  Observer o;
  o.latitude_deg = 48.2;
  o.longitude_deg = 16.37;
  for (int month = 1; month <= 12; ++month) {
    const double jd0 = julianDay(2026, month, 15.0);
    for (double h0 : {-18.0, -12.0, -6.0, -4.0, 6.0}) {
      const DayEvent ev = solarCrossing(jd0, 69.0, o, h0);
      for (std::optional<double> t : {ev.rising, ev.setting}) {
        if (!t) continue;
        EXPECT_NEAR(solarPosition(jd0 + *t, 69.0, o).elevation_geometric_deg, h0, 0.02) << month << " " << h0;
      }
    }
  }
}

TEST(Spa, PolarDayAndNightHaveNoSunrise) {
  Observer o;
  o.latitude_deg = 78.2;  // Svalbard
  o.longitude_deg = 15.6;
  const DayEvent summer = solarCrossing(julianDay(2026, 6, 21.0), 69.0, o, sunriseElevation(o));
  EXPECT_FALSE(summer.rising || summer.setting);
  const DayEvent winter = solarCrossing(julianDay(2026, 12, 21.0), 69.0, o, sunriseElevation(o));
  EXPECT_FALSE(winter.rising || winter.setting);
  EXPECT_GT(solarPosition(julianDay(2026, 6, 21.5), 69.0, o).elevation_deg, 0.0);
  EXPECT_LT(solarPosition(julianDay(2026, 12, 21.5), 69.0, o).elevation_deg, 0.0);
}

TEST(Spa, UnixTimeAndCalendarAgree) {
  // 2003-10-17T19:30:30Z
  EXPECT_NEAR(julianDayFromUnix(1066419030.0), reportJd(), 1e-9);
  EXPECT_DOUBLE_EQ(julianDay(2000, 1, 1.5), 2451545.0);
  EXPECT_DOUBLE_EQ(julianDay(1582, 10, 15.0), 2299160.5);  // first Gregorian day
  EXPECT_DOUBLE_EQ(julianDay(1582, 10, 4.0), 2299159.5);   // the Julian day before it
}

TEST(Spa, DeltaTEspenakMeeus) {
  // Values of the same polynomials published with pvlib's tests, y = year + (month - 0.5) / 12.
  const struct {
    int year, month;
    double dt, tol;
  } cases[] = {{-499, 1, 17184.831, 1e-3}, {500, 2, 5708.8051, 1e-3}, {1000, 3, 1573.0419, 1e-3}, {1500, 4, 198.01820, 1e-4},
               {1800, 5, 13.596506, 1e-5}, {1900, 6, -2.1171894, 1e-6}, {1950, 7, 29.289261, 1e-5},   {1970, 8, 40.824887, 1e-5},
               {1985, 9, 54.724581, 1e-5}, {1990, 10, 57.426651, 1e-5}, {2000, 11, 64.108015, 1e-5}, {2005, 12, 65.038015, 1e-5},
               {1985, 2, 54.413442486, 1e-6}};
  for (const auto& c : cases) EXPECT_NEAR(deltaT(c.year + (c.month - 0.5) / 12.0), c.dt, c.tol) << c.year;
  // Continuous enough at the range boundaries to be usable (the polynomials meet within 1 s).
  for (double y : {1600.0, 1700.0, 1800.0, 1860.0, 1900.0, 1920.0, 1941.0, 1961.0, 1986.0, 2005.0, 2050.0, 2150.0}) {
    EXPECT_NEAR(deltaT(y - 1e-9), deltaT(y), 1.5) << y;
  }
}

}  // namespace
}  // namespace dusk::astro

namespace dusk::astro {
namespace {

TEST(Spa, LocalDateEventsFallOnThatDate) {
  const Observer o = reportObserver();
  const LocalDate date{2003, 10, 17, -7.0};
  auto rise = localCrossing(date, 67.0, o, sunriseElevation(o), Crossing::kRising);
  auto set = localCrossing(date, 67.0, o, sunriseElevation(o), Crossing::kSetting);
  auto noon = localTransit(date, 67.0, o);
  ASSERT_TRUE(rise && set && noon);
  EXPECT_NEAR(*rise * 3600.0, 6 * 3600 + 12 * 60 + 43.5, 0.5);  // the UT day holds this one
  // The evening of the 17th local is 00:xx UT on the 18th: a little earlier than the tester's
  // 17:20:19, which is the evening of the 16th. Checked against the position itself.
  EXPECT_LT(*set, 17.0 + 20.0 / 60.0);
  EXPECT_GT(*set, 17.0 + 17.0 / 60.0);
  const double midnight = julianDay(2003, 10, 17.0);
  const SolarPosition at_set = solarPosition(midnight + (*set + 7.0) / 24.0, 67.0, o);
  EXPECT_NEAR(at_set.elevation_geometric_deg, sunriseElevation(o), 0.02);
  EXPECT_NEAR(*noon, 11.0 + 46.0 / 60.0, 2.0 / 60.0);
  // East of Greenwich far enough that the morning falls on the previous UT day.
  Observer tokyo;
  tokyo.latitude_deg = 35.68;
  tokyo.longitude_deg = 139.77;
  const LocalDate jst{2026, 6, 21, 9.0};
  auto r = localCrossing(jst, 69.0, tokyo, sunriseElevation(tokyo), Crossing::kRising);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 4.0 + 25.0 / 60.0, 3.0 / 60.0);  // about 04:25 JST at the June solstice
  const SolarPosition at_rise = solarPosition(julianDay(2026, 6, 21.0) + (*r - 9.0) / 24.0, 69.0, tokyo);
  EXPECT_NEAR(at_rise.elevation_geometric_deg, sunriseElevation(tokyo), 0.02);
}

}  // namespace
}  // namespace dusk::astro
