// dusk sun: the sun's position at a place and local time (NREL SPA), and the day's sunrise, solar
// noon, sunset, twilights and golden hours, for planning time-lapses.
//
// Events are those of the given local date at --tz (see astro::localCrossing). Golden hour: the
// sun between -4° and +6° of elevation (the photographers' convention, e.g. PhotoPills); the
// twilights begin/end at -6° (civil), -12° (nautical) and -18° (astronomical), sunrise and sunset
// are the upper limb on the horizon with the given refraction (-0.8333°).
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <regex>

#include "commands.h"
#include "dusk/astro/spa.h"
#include "dusk/error.h"

namespace dusk::cli {

void addSunCommand(CLI::App& app, SunOptions& o) {
  CLI::App* cmd = app.add_subcommand("sun", "solar position (NREL SPA), sunrise, solar noon, sunset, twilights and golden hours");
  cmd->add_option("--lat", o.latitude, "latitude in degrees, north positive")->required()->check(number(-90.0, 90.0));
  cmd->add_option("--lon", o.longitude, "longitude in degrees, east positive")->required()->check(number(-180.0, 180.0));
  cmd->add_option("--elevation", o.elevation, "observer elevation above sea level in metres (default 0)")
      ->check(number(-6500000.0, 1e7));
  cmd->add_option("--date", o.date, "local date, YYYY-MM-DD (years -2000..6000)")->required();
  cmd->add_option("--time", o.time, "local time of the position, HH:MM[:SS] (default 12:00:00)");
  cmd->add_option("--tz", o.tz, "UTC offset of the local date and times, ±HH:MM or Z (default +00:00)");
  cmd->add_option("--pressure", o.pressure, "air pressure in mbar, for refraction (default 1013.25)")->check(number(0.0, 5000.0));
  cmd->add_option("--temperature", o.temperature, "air temperature in °C, for refraction (default 12)")->check(number(-272.99, 6000.0));
  cmd->add_option("--delta-t", o.delta_t, "ΔT = TT - UT in seconds (default: Espenak & Meeus 2006 for the date)")
      ->check(number(-8000.0, 8000.0));
}

namespace {

struct Clock {
  int h = 12, m = 0;
  double s = 0;
};

astro::LocalDate parseDate(const std::string& text) {
  static const std::regex kDate(R"((-?\d{1,4})-(\d{2})-(\d{2}))");
  std::smatch m;
  if (!std::regex_match(text, m, kDate)) throw usageError(fmt::format("--date {}: expected YYYY-MM-DD, e.g. 2026-06-21", text));
  astro::LocalDate d;
  d.year = std::stoi(m[1].str());
  d.month = std::stoi(m[2].str());
  d.day = std::stoi(m[3].str());
  if (d.year < -2000 || d.year > 6000) throw usageError(fmt::format("--date {}: the year must be within -2000..6000", text));
  const bool leap = (d.year % 4 == 0 && d.year % 100 != 0) || d.year % 400 == 0;
  const int days[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (d.month < 1 || d.month > 12 || d.day < 1 || d.day > days[d.month - 1]) {
    throw usageError(fmt::format("--date {}: no such day", text));
  }
  return d;
}

Clock parseTime(const std::string& text) {
  static const std::regex kTime(R"((\d{1,2}):(\d{2})(?::(\d{2}(?:\.\d+)?))?)");
  std::smatch m;
  if (!std::regex_match(text, m, kTime)) throw usageError(fmt::format("--time {}: expected HH:MM or HH:MM:SS, e.g. 18:30:00", text));
  Clock c{std::stoi(m[1].str()), std::stoi(m[2].str()), m[3].matched ? std::stod(m[3].str()) : 0.0};
  if (c.h > 23 || c.m > 59 || c.s >= 60.0) throw usageError(fmt::format("--time {}: hours 0-23, minutes and seconds 0-59", text));
  return c;
}

double parseOffset(const std::string& text) {
  if (text == "Z" || text == "z") return 0.0;
  static const std::regex kTz(R"(([+-])(\d{2})(?::?(\d{2}))?)");
  std::smatch m;
  if (!std::regex_match(text, m, kTz)) throw usageError(fmt::format("--tz {}: expected ±HH:MM (e.g. -07:00, +05:30) or Z", text));
  const double hours = std::stoi(m[2].str()) + (m[3].matched ? std::stoi(m[3].str()) / 60.0 : 0.0);
  if (hours > 18.0 || (m[3].matched && std::stoi(m[3].str()) > 59)) throw usageError(fmt::format("--tz {}: offsets run from -18:00 to +18:00", text));
  return m[1].str() == "-" ? -hours : hours;
}

std::string offsetText(double hours) {
  const int minutes = static_cast<int>(std::lround(std::fabs(hours) * 60.0));
  return fmt::format("{}{:02}:{:02}", hours < 0 ? '-' : '+', minutes / 60, minutes % 60);
}

std::string dateText(const astro::LocalDate& d) { return d.year < 0 ? fmt::format("-{:04}-{:02}-{:02}", -d.year, d.month, d.day)
                                                                     : fmt::format("{:04}-{:02}-{:02}", d.year, d.month, d.day); }

// Local hours -> "HH:MM:SS", rounded to the second.
std::string clockText(double hours) {
  const long s = std::lround(hours * 3600.0);
  return fmt::format("{:02}:{:02}:{:02}", s / 3600 % 24, s / 60 % 60, s % 60);
}

}  // namespace

int runSun(const GlobalOptions& global, const SunOptions& o) {
  astro::LocalDate date = parseDate(o.date);
  date.utc_offset_hours = parseOffset(o.tz);
  const Clock clock = parseTime(o.time);
  astro::Observer obs;
  obs.latitude_deg = o.latitude;
  obs.longitude_deg = o.longitude;
  obs.elevation_m = o.elevation;
  obs.pressure_mbar = o.pressure;
  obs.temperature_c = o.temperature;
  const bool dt_given = o.delta_t.has_value();
  const double dt = dt_given ? *o.delta_t : astro::deltaT(date.year, date.month);

  // The solar position at local hours of the date.
  auto at = [&](double hours) {
    return astro::solarPosition(astro::julianDay(date.year, date.month, date.day + (hours - date.utc_offset_hours) / 24.0), dt, obs);
  };
  const double local_hours = clock.h + clock.m / 60.0 + clock.s / 3600.0;
  const astro::SolarPosition p = at(local_hours);

  struct Event {
    const char* key;
    const char* label;
    std::optional<double> hours;
  };
  auto cross = [&](double elevation, astro::Crossing which) { return astro::localCrossing(date, dt, obs, elevation, which); };
  const double rise = astro::sunriseElevation(obs);
  using astro::Crossing;
  std::vector<Event> events = {
      {"astronomical_dawn", "astronomical twilight begins", cross(-18, Crossing::kRising)},
      {"nautical_dawn", "nautical twilight begins", cross(-12, Crossing::kRising)},
      {"civil_dawn", "civil twilight begins", cross(-6, Crossing::kRising)},
      {"golden_hour_morning_start", "golden hour begins", cross(-4, Crossing::kRising)},
      {"sunrise", "sunrise", cross(rise, Crossing::kRising)},
      {"golden_hour_morning_end", "golden hour ends", cross(6, Crossing::kRising)},
      {"solar_noon", "solar noon", astro::localTransit(date, dt, obs)},
      {"golden_hour_evening_start", "golden hour begins", cross(6, Crossing::kSetting)},
      {"sunset", "sunset", cross(rise, Crossing::kSetting)},
      {"golden_hour_evening_end", "golden hour ends", cross(-4, Crossing::kSetting)},
      {"civil_dusk", "civil twilight ends", cross(-6, Crossing::kSetting)},
      {"nautical_dusk", "nautical twilight ends", cross(-12, Crossing::kSetting)},
      {"astronomical_dusk", "astronomical twilight ends", cross(-18, Crossing::kSetting)},
  };
  const std::string day = dateText(date), tz = offsetText(date.utc_offset_hours);
  auto iso = [&](double hours) { return fmt::format("{}T{}{}", day, clockText(hours), tz); };
  std::optional<double> noon_elevation;
  auto hoursOf = [&](std::string_view key) {
    return std::find_if(events.begin(), events.end(), [&](const Event& e) { return e.key == key; })->hours;
  };
  const std::optional<double> noon = hoursOf("solar_noon"), sunrise = hoursOf("sunrise"), sunset = hoursOf("sunset");
  if (noon) {
    noon_elevation = at(*noon).elevation_deg;
  }
  std::optional<double> day_length;
  if (sunrise && sunset && *sunset > *sunrise) day_length = *sunset - *sunrise;
  // Without a sunrise or a sunset the sun stays up (or down) all day: say which.
  const char* all_day = p.elevation_deg > 0 && noon_elevation && *noon_elevation > 0 ? "up" : "down";

  if (global.json) {
    nlohmann::ordered_json j;
    j["latitude"] = o.latitude;
    j["longitude"] = o.longitude;
    j["elevation_m"] = o.elevation;
    j["date"] = day;
    j["utc_offset"] = tz;
    j["time"] = iso(local_hours);
    j["julian_day"] = p.jd;
    j["delta_t_s"] = dt;
    j["delta_t_source"] = dt_given ? "given" : "Espenak & Meeus 2006";
    j["pressure_mbar"] = o.pressure;
    j["temperature_c"] = o.temperature;
    j["zenith_deg"] = p.zenith_deg;
    j["azimuth_deg"] = p.azimuth_deg;
    j["elevation_deg"] = p.elevation_deg;
    j["elevation_geometric_deg"] = p.elevation_geometric_deg;
    j["right_ascension_deg"] = p.alpha_topo_deg;
    j["declination_deg"] = p.delta_topo_deg;
    j["hour_angle_deg"] = p.hour_angle_topo_deg;
    j["equation_of_time_min"] = p.equation_of_time_min;
    j["distance_au"] = p.r_au;
    for (const Event& e : events) j[e.key] = e.hours ? nlohmann::ordered_json(iso(*e.hours)) : nlohmann::ordered_json(nullptr);
    j["solar_noon_elevation_deg"] = noon_elevation ? nlohmann::ordered_json(*noon_elevation) : nlohmann::ordered_json(nullptr);
    j["day_length_h"] = day_length ? nlohmann::ordered_json(*day_length) : nlohmann::ordered_json(nullptr);
    std::fputs((j.dump(2) + "\n").c_str(), stdout);
    return 0;
  }
  std::string out;
  out += fmt::format("{:.6f}°, {:.6f}°, {} m, {} (UTC{}), ΔT {:.1f} s ({})\n", o.latitude, o.longitude, o.elevation, day, tz, dt,
                     dt_given ? "given" : "Espenak & Meeus 2006");
  out += fmt::format("sun at {}: elevation {:.4f}° (refracted; geometric {:.4f}°), azimuth {:.4f}° (from north, eastward), zenith {:.4f}°\n",
                     clockText(local_hours), p.elevation_deg, p.elevation_geometric_deg, p.azimuth_deg, p.zenith_deg);
  out += fmt::format("  right ascension {:.4f}°, declination {:.4f}°, equation of time {:.2f} min, distance {:.6f} AU\n", p.alpha_topo_deg,
                     p.delta_topo_deg, p.equation_of_time_min, p.r_au);
  for (const Event& e : events) {
    std::string value = e.hours ? clockText(*e.hours) : fmt::format("none (the sun stays {})", all_day);
    if (e.hours && std::string(e.key) == "solar_noon" && noon_elevation) value += fmt::format("  (elevation {:.2f}°)", *noon_elevation);
    out += fmt::format("  {:<30}{}\n", e.label, value);
  }
  if (day_length) out += fmt::format("  {:<30}{}\n", "day length", clockText(*day_length));
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace dusk::cli
