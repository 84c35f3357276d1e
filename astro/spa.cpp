// NREL's Solar Position Algorithm; see spa.h. I. Reda, A. Andreas, "Solar Position Algorithm for
// Solar Radiation Applications", NREL/TP-560-34302 (2004, revised 2008); ΔT: F. Espenak, J. Meeus,
// "Five Millennium Canon of Solar Eclipses" (NASA/TP-2006-214141), polynomial expressions.
#include "dusk/astro/spa.h"

#include <array>
#include <cmath>
#include <numbers>

namespace dusk::astro {

namespace {

struct EarthTerm {
  double a, b, c;
};
struct NutationTerm {
  std::array<int, 5> y;
  double a, b, c, d;
};

#include "spa_terms.inc"

static_assert(std::size(kL0) == 64 && std::size(kL1) == 34 && std::size(kL2) == 20 && std::size(kL3) == 7 && std::size(kL4) == 3 &&
              std::size(kL5) == 1);
static_assert(std::size(kB0) == 5 && std::size(kB1) == 2);
static_assert(std::size(kR0) == 40 && std::size(kR1) == 10 && std::size(kR2) == 6 && std::size(kR3) == 2 && std::size(kR4) == 1);
static_assert(std::size(kNutation) == 63);

constexpr double kPi = std::numbers::pi;
constexpr double kSunRadiusDeg = 0.26667;
constexpr double kEarthRadiusM = 6378140.0;

double rad(double deg) { return deg * kPi / 180.0; }
double deg(double rad) { return rad * 180.0 / kPi; }
// Into [0, 360).
double limit360(double d) {
  d = std::fmod(d, 360.0);
  return d < 0 ? d + 360.0 : d;
}
// Into [-180, 180].
double limit180pm(double d) {
  d = limit360(d);
  return d > 180.0 ? d - 360.0 : d;
}
double limit01(double v) { return v - std::floor(v); }

template <size_t N>
double termSum(const EarthTerm (&terms)[N], double jme) {
  double sum = 0;
  for (const EarthTerm& t : terms) sum += t.a * std::cos(t.b + t.c * jme);
  return sum;
}

// Σ_i S_i · JME^i / 1e8, the report's equations 10-11.
double series(std::initializer_list<double> sums, double jme) {
  double result = 0, p = 1;
  for (double s : sums) {
    result += s * p;
    p *= jme;
  }
  return result / 1e8;
}

double poly3(double a, double b, double c, double d, double x) { return ((a * x + b) * x + c) * x + d; }

// The geocentric part of the algorithm (steps 3.1-3.8): everything that does not depend on the
// observer but the sidereal time.
struct Geocentric {
  double jd, jde, jc, jce, jme;
  double l, b, r, dpsi, deps, epsilon, lambda, nu, alpha, delta;
};

Geocentric geocentric(double jd, double delta_t) {
  Geocentric g{};
  g.jd = jd;
  g.jc = (jd - 2451545.0) / 36525.0;
  g.jde = jd + delta_t / 86400.0;
  g.jce = (g.jde - 2451545.0) / 36525.0;
  g.jme = g.jce / 10.0;
  const double jme = g.jme, jce = g.jce;
  g.l = limit360(deg(series({termSum(kL0, jme), termSum(kL1, jme), termSum(kL2, jme), termSum(kL3, jme), termSum(kL4, jme), termSum(kL5, jme)}, jme)));
  g.b = deg(series({termSum(kB0, jme), termSum(kB1, jme)}, jme));
  g.r = series({termSum(kR0, jme), termSum(kR1, jme), termSum(kR2, jme), termSum(kR3, jme), termSum(kR4, jme)}, jme);
  const double theta = limit360(g.l + 180.0);
  const double beta = -g.b;
  // Nutation (3.4): mean elongation of the moon, mean anomalies of sun and moon, the moon's
  // argument of latitude and the longitude of its ascending node.
  const std::array<double, 5> x = {
      poly3(1.0 / 189474.0, -0.0019142, 445267.11148, 297.85036, jce),
      poly3(-1.0 / 300000.0, -0.0001603, 35999.05034, 357.52772, jce),
      poly3(1.0 / 56250.0, 0.0086972, 477198.867398, 134.96298, jce),
      poly3(1.0 / 327270.0, -0.0036825, 483202.017538, 93.27191, jce),
      poly3(1.0 / 450000.0, 0.0020708, -1934.136261, 125.04452, jce),
  };
  double dpsi = 0, deps = 0;
  for (const NutationTerm& t : kNutation) {
    double arg = 0;
    for (int j = 0; j < 5; ++j) arg += x[j] * t.y[j];
    arg = rad(arg);
    dpsi += (t.a + t.b * jce) * std::sin(arg);
    deps += (t.c + t.d * jce) * std::cos(arg);
  }
  g.dpsi = dpsi / 36000000.0;
  g.deps = deps / 36000000.0;
  // True obliquity of the ecliptic (3.5), U = JME / 10, ε0 in arc seconds.
  const double u = jme / 10.0;
  constexpr std::array<double, 11> kEps = {84381.448, -4680.93, -1.55, 1999.25, -51.38, -249.67, -39.05, 7.12, 27.87, 5.79, 2.45};
  double eps0 = 0;
  for (size_t i = kEps.size(); i-- > 0;) eps0 = eps0 * u + kEps[i];
  g.epsilon = eps0 / 3600.0 + g.deps;
  // Aberration (3.6), apparent sun longitude (3.7), sidereal time at Greenwich (3.8).
  const double dtau = -20.4898 / (3600.0 * g.r);
  g.lambda = theta + g.dpsi + dtau;
  const double nu0 = limit360(280.46061837 + 360.98564736629 * (jd - 2451545.0) + g.jc * g.jc * (0.000387933 - g.jc / 38710000.0));
  g.nu = nu0 + g.dpsi * std::cos(rad(g.epsilon));
  // Geocentric right ascension and declination (3.9, 3.10).
  const double lam = rad(g.lambda), eps = rad(g.epsilon), bet = rad(beta);
  g.alpha = limit360(deg(std::atan2(std::sin(lam) * std::cos(eps) - std::tan(bet) * std::sin(eps), std::cos(lam))));
  g.delta = deg(std::asin(std::sin(bet) * std::cos(eps) + std::cos(bet) * std::sin(eps) * std::sin(lam)));
  return g;
}

// The sun's mean longitude (A.1, equation A.2) and the equation of time in minutes.
double equationOfTime(const Geocentric& g) {
  const double jme = g.jme;
  const double m = limit360(280.4664567 + 360007.6982779 * jme + 0.03032028 * jme * jme + std::pow(jme, 3) / 49931.0 -
                            std::pow(jme, 4) / 15300.0 - std::pow(jme, 5) / 2000000.0);
  double e = 4.0 * (m - 0.0057183 - g.alpha + g.dpsi * std::cos(rad(g.epsilon)));
  if (e < -20.0) e += 1440.0;
  if (e > 20.0) e -= 1440.0;
  return e;
}

}  // namespace

double julianDay(int year, int month, double day) {
  double y = year, m = month;
  if (month < 3) {
    y -= 1;
    m += 12;
  }
  double jd = std::floor(365.25 * (y + 4716.0)) + std::floor(30.6001 * (m + 1.0)) + day - 1524.5;
  if (jd > 2299160.0) {
    const double a = std::floor(y / 100.0);
    jd += 2.0 - a + std::floor(a / 4.0);
  }
  return jd;
}

double julianDayFromUnix(double unix_seconds) { return 2440587.5 + unix_seconds / 86400.0; }

double deltaT(double y) {
  auto horner = [](std::initializer_list<double> c, double t) {
    double r = 0;
    for (auto it = std::rbegin(c); it != std::rend(c); ++it) r = r * t + *it;
    return r;
  };
  const double u_long = (y - 1820.0) / 100.0;
  const double long_term = -20.0 + 32.0 * u_long * u_long;
  if (y < -500) return long_term;
  if (y < 500) return horner({10583.6, -1014.41, 33.78311, -5.952053, -0.1798452, 0.022174192, 0.0090316521}, y / 100.0);
  if (y < 1600) return horner({1574.2, -556.01, 71.23472, 0.319781, -0.8503463, -0.005050998, 0.0083572073}, (y - 1000.0) / 100.0);
  if (y < 1700) return horner({120.0, -0.9808, -0.01532, 1.0 / 7129.0}, y - 1600.0);
  if (y < 1800) return horner({8.83, 0.1603, -0.0059285, 0.00013336, -1.0 / 1174000.0}, y - 1700.0);
  if (y < 1860) {
    return horner({13.72, -0.332447, 0.0068612, 0.0041116, -0.00037436, 0.0000121272, -0.0000001699, 0.000000000875}, y - 1800.0);
  }
  if (y < 1900) return horner({7.62, 0.5737, -0.251754, 0.01680668, -0.0004473624, 1.0 / 233174.0}, y - 1860.0);
  if (y < 1920) return horner({-2.79, 1.494119, -0.0598939, 0.0061966, -0.000197}, y - 1900.0);
  if (y < 1941) return horner({21.20, 0.84493, -0.076100, 0.0020936}, y - 1920.0);
  if (y < 1961) return horner({29.07, 0.407, -1.0 / 233.0, 1.0 / 2547.0}, y - 1950.0);
  if (y < 1986) return horner({45.45, 1.067, -1.0 / 260.0, -1.0 / 718.0}, y - 1975.0);
  if (y < 2005) return horner({63.86, 0.3345, -0.060374, 0.0017275, 0.000651814, 0.00002373599}, y - 2000.0);
  if (y < 2050) return horner({62.92, 0.32217, 0.005589}, y - 2000.0);
  if (y < 2150) return long_term - 0.5628 * (2150.0 - y);
  return long_term;
}

double deltaT(int year, int month) { return deltaT(year + (month - 0.5) / 12.0); }

SolarPosition solarPosition(double jd, double delta_t, const Observer& o) {
  const Geocentric g = geocentric(jd, delta_t);
  SolarPosition p;
  p.jd = g.jd;
  p.jde = g.jde;
  p.l_deg = g.l;
  p.b_deg = g.b;
  p.r_au = g.r;
  p.dpsi_deg = g.dpsi;
  p.deps_deg = g.deps;
  p.epsilon_deg = g.epsilon;
  p.lambda_deg = g.lambda;
  p.nu_deg = g.nu;
  p.alpha_deg = g.alpha;
  p.delta_deg = g.delta;
  // Observer local hour angle (3.11) and topocentric parallax (3.12, 3.13).
  p.hour_angle_deg = limit360(g.nu + o.longitude_deg - g.alpha);
  const double xi = rad(8.794 / (3600.0 * g.r));
  const double phi = rad(o.latitude_deg);
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double x = std::cos(u) + o.elevation_m / kEarthRadiusM * std::cos(phi);
  const double y = 0.99664719 * std::sin(u) + o.elevation_m / kEarthRadiusM * std::sin(phi);
  const double h = rad(p.hour_angle_deg), delta = rad(g.delta);
  const double denom = std::cos(delta) - x * std::sin(xi) * std::cos(h);
  const double dalpha = std::atan2(-x * std::sin(xi) * std::sin(h), denom);
  const double delta_topo = std::atan2((std::sin(delta) - y * std::sin(xi)) * std::cos(dalpha), denom);
  p.alpha_topo_deg = g.alpha + deg(dalpha);
  p.delta_topo_deg = deg(delta_topo);
  p.hour_angle_topo_deg = p.hour_angle_deg - deg(dalpha);
  // Topocentric elevation, refraction (3.14), zenith and azimuth (3.15).
  const double ht = rad(p.hour_angle_topo_deg);
  const double e0 = deg(std::asin(std::sin(phi) * std::sin(delta_topo) + std::cos(phi) * std::cos(delta_topo) * std::cos(ht)));
  p.elevation_geometric_deg = e0;
  if (e0 >= -(kSunRadiusDeg + o.refraction_at_horizon_deg)) {
    p.refraction_deg = (o.pressure_mbar / 1010.0) * (283.0 / (273.0 + o.temperature_c)) * 1.02 /
                       (60.0 * std::tan(rad(e0 + 10.3 / (e0 + 5.11))));
  }
  p.elevation_deg = e0 + p.refraction_deg;
  p.zenith_deg = 90.0 - p.elevation_deg;
  const double gamma = deg(std::atan2(std::sin(ht), std::cos(ht) * std::sin(phi) - std::tan(delta_topo) * std::cos(phi)));
  p.azimuth_deg = limit360(gamma + 180.0);
  p.equation_of_time_min = equationOfTime(g);
  return p;
}

double sunriseElevation(const Observer& o) { return -(kSunRadiusDeg + o.refraction_at_horizon_deg); }

namespace {

// Appendix A.2 for one elevation: the sidereal time at 0h UT, the sun's α and δ at 0h TT of the
// day before, the day and the day after, interpolated to the event times.
struct RtsDay {
  double nu = 0;
  std::array<double, 3> alpha{}, delta{};
};

RtsDay rtsDay(double jd0, double delta_t) {
  RtsDay d;
  d.nu = geocentric(jd0, delta_t).nu;
  for (int i = 0; i < 3; ++i) {
    const Geocentric g = geocentric(jd0 + i - 1, 0.0);
    d.alpha[i] = g.alpha;
    d.delta[i] = g.delta;
  }
  return d;
}

struct Interpolated {
  double hour_angle;  // H'_i, -180..180
  double elevation;   // h_i
  double delta;       // δ'_i
};

Interpolated interpolate(const RtsDay& d, double m, double delta_t, const Observer& o) {
  auto step = [](double v) { return std::fabs(v) >= 2.0 ? limit01(v) : v; };
  const double a = step(d.alpha[1] - d.alpha[0]), b = step(d.alpha[2] - d.alpha[1]);
  const double ap = step(d.delta[1] - d.delta[0]), bp = step(d.delta[2] - d.delta[1]);
  const double n = m + delta_t / 86400.0;
  const double alpha = d.alpha[1] + n * (a + b + (b - a) * n) / 2.0;
  const double delta = d.delta[1] + n * (ap + bp + (bp - ap) * n) / 2.0;
  const double nu = d.nu + 360.985647 * m;
  Interpolated r;
  r.hour_angle = limit180pm(nu + o.longitude_deg - alpha);
  const double phi = rad(o.latitude_deg);
  r.elevation = deg(std::asin(std::sin(phi) * std::sin(rad(delta)) + std::cos(phi) * std::cos(rad(delta)) * std::cos(rad(r.hour_angle))));
  r.delta = delta;
  return r;
}

double transitM0(const RtsDay& d, const Observer& o) { return (d.alpha[1] - o.longitude_deg - d.nu) / 360.0; }

}  // namespace

double solarTransit(double jd0, double delta_t, const Observer& o) {
  const RtsDay d = rtsDay(jd0, delta_t);
  const double m = limit01(transitM0(d, o));
  return m - interpolate(d, m, delta_t, o).hour_angle / 360.0;
}

DayEvent solarCrossing(double jd0, double delta_t, const Observer& o, double h0) {
  const RtsDay d = rtsDay(jd0, delta_t);
  const double phi = rad(o.latitude_deg), delta1 = rad(d.delta[1]);
  const double arg = (std::sin(rad(h0)) - std::sin(phi) * std::sin(delta1)) / (std::cos(phi) * std::cos(delta1));
  DayEvent ev;
  if (!(std::fabs(arg) <= 1.0)) return ev;
  const double h0_deg = deg(std::acos(arg));  // 0..180
  const double m0 = transitM0(d, o);
  auto refine = [&](double m) {
    const Interpolated r = interpolate(d, m, delta_t, o);
    return m + (r.elevation - h0) / (360.0 * std::cos(rad(r.delta)) * std::cos(phi) * std::sin(rad(r.hour_angle)));
  };
  ev.rising = refine(limit01(m0 - h0_deg / 360.0));
  ev.setting = refine(limit01(m0 + h0_deg / 360.0));
  return ev;
}

namespace {

// Local hours of an event at UT day jd0 + fraction when it falls on the local date, else nullopt.
std::optional<double> onLocalDate(const LocalDate& date, double jd0, std::optional<double> fraction) {
  if (!fraction) return std::nullopt;
  const double local_jd = jd0 + *fraction + date.utc_offset_hours / 24.0;
  const double midnight = julianDay(date.year, date.month, date.day);  // local midnight, as a JD number
  const double hours = (local_jd - midnight) * 24.0;
  if (hours < 0.0 || hours >= 24.0) return std::nullopt;
  return hours;
}

template <typename F>
std::optional<double> firstOnLocalDate(const LocalDate& date, F fractionOfUtDay) {
  const double jd0 = julianDay(date.year, date.month, date.day);
  for (int k : {0, -1, 1}) {
    if (auto h = onLocalDate(date, jd0 + k, fractionOfUtDay(jd0 + k))) return h;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> localCrossing(const LocalDate& date, double delta_t, const Observer& o, double elevation_deg, Crossing which) {
  return firstOnLocalDate(date, [&](double jd0) {
    const DayEvent ev = solarCrossing(jd0, delta_t, o, elevation_deg);
    return which == Crossing::kRising ? ev.rising : ev.setting;
  });
}

std::optional<double> localTransit(const LocalDate& date, double delta_t, const Observer& o) {
  return firstOnLocalDate(date, [&](double jd0) { return std::optional<double>(solarTransit(jd0, delta_t, o)); });
}

}  // namespace dusk::astro
