// The real position of the sun: NREL's Solar Position Algorithm (I. Reda, A. Andreas, "Solar
// Position Algorithm for Solar Radiation Applications", NREL/TP-560-34302, 2004, revised 2008),
// implemented from the report: Earth's heliocentric position from the VSOP87 periodic terms,
// nutation, aberration, apparent sidereal time, topocentric parallax and refraction; valid for the
// years -2000..6000 with an uncertainty of ±0.0003°. Plus its appendix A.2 for the times at which
// the sun crosses a given elevation (sunrise, sunset, twilights) and the sun's transit.
//
// Conventions: angles in degrees; longitude positive east of Greenwich; azimuth measured from
// north, eastward (0..360); times as Julian days (UT) or as seconds since the Unix epoch (UTC,
// taken as UT1: |UT1 - UTC| < 0.9 s). ΔT = TT - UT in seconds.
#pragma once

#include <cstdint>
#include <optional>

namespace dusk::astro {

struct Observer {
  double latitude_deg = 0;   // -90..90
  double longitude_deg = 0;  // -180..180, east positive
  double elevation_m = 0;    // above sea level
  double pressure_mbar = 1013.25;
  double temperature_c = 12;
  double refraction_at_horizon_deg = 0.5667;  // atmospheric refraction at sunrise/sunset
};

struct SolarPosition {
  // Intermediate values, as the report's worked example lists them.
  double jd = 0, jde = 0;            // Julian day (UT) and Julian ephemeris day (TT)
  double l_deg = 0, b_deg = 0;       // Earth's heliocentric longitude and latitude
  double r_au = 0;                   // Earth-sun distance
  double dpsi_deg = 0, deps_deg = 0; // nutation in longitude and obliquity
  double epsilon_deg = 0;            // true obliquity of the ecliptic
  double lambda_deg = 0;             // apparent sun longitude
  double nu_deg = 0;                 // apparent sidereal time at Greenwich
  double alpha_deg = 0, delta_deg = 0;             // geocentric right ascension, declination
  double hour_angle_deg = 0;                       // observer local hour angle (geocentric)
  double alpha_topo_deg = 0, delta_topo_deg = 0;   // topocentric right ascension, declination
  double hour_angle_topo_deg = 0;
  double elevation_geometric_deg = 0;  // topocentric, without refraction
  double refraction_deg = 0;
  // Results.
  double elevation_deg = 0;  // topocentric, refraction-corrected
  double zenith_deg = 0;     // 90 - elevation_deg
  double azimuth_deg = 0;    // from north, eastward
  double equation_of_time_min = 0;
};

// Julian day of a proleptic-Gregorian (after 1582-10-15; Julian calendar before) calendar date and
// UT time of day in fractional days.
double julianDay(int year, int month, double day_with_fraction);
// Julian day of a Unix time (seconds since 1970-01-01T00:00:00Z).
double julianDayFromUnix(double unix_seconds);

// ΔT = TT - UT in seconds for a decimal year (y = year + (month - 0.5) / 12): the polynomial
// expressions of Espenak & Meeus (2006, "Five Millennium Canon of Solar Eclipses", after Morrison
// & Stephenson 2004), valid -1999..3000 (the long-term parabola outside).
double deltaT(double decimal_year);
// ΔT for the middle of a month.
double deltaT(int year, int month);

SolarPosition solarPosition(double jd_ut, double delta_t_seconds, const Observer& observer);

// The events of one UT calendar day (the day containing jd_ut's 0h UT), as fractions of that day
// in UT (0..1), from the report's appendix A.2. An event is nullopt when the sun does not cross
// that elevation on that day (polar day or night).
struct DayEvent {
  std::optional<double> rising;   // the sun crosses the elevation going up
  std::optional<double> setting;  // ... going down
};
double solarTransit(double jd_day_0ut, double delta_t_seconds, const Observer& observer);
// elevation_deg: sunriseElevation() for sunrise/sunset, -6 civil, -12 nautical, -18 astronomical
// twilight, or any other elevation (geometric, of the sun's centre).
DayEvent solarCrossing(double jd_day_0ut, double delta_t_seconds, const Observer& observer, double elevation_deg);
// The sun's upper limb on the horizon: -(0.26667° sun radius + the refraction at the horizon), the
// report's h0' = -0.8333° with the default refraction.
double sunriseElevation(const Observer& observer);

}  // namespace dusk::astro

namespace dusk::astro {

// The events of one *local* calendar date at a UTC offset, in local hours (0..24): of the
// crossings computed for the UT days around it, the one that falls on that local date. (The
// report's tester reports the crossing of the UT day instead, which for a western observer's
// evening can be the previous evening's.) nullopt: no such event on that date.
struct LocalDate {
  int year = 2000, month = 1, day = 1;
  double utc_offset_hours = 0;  // local = UTC + offset
};
enum class Crossing { kRising, kSetting };
std::optional<double> localCrossing(const LocalDate& date, double delta_t, const Observer& o, double elevation_deg, Crossing which);
std::optional<double> localTransit(const LocalDate& date, double delta_t, const Observer& o);

}  // namespace dusk::astro
