#include "komorebi/sun/solar_position.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <libnova/dynamical_time.h>
#include <libnova/julian_day.h>
#include <libnova/nutation.h>
#include <libnova/parallax.h>
#include <libnova/refraction.h>
#include <libnova/sidereal_time.h>
#include <libnova/solar.h>
#include <string>

namespace kmr::sun {

namespace {

bool leap_year(int y) {
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int days_in_month(int year, int month) {
    static const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return month == 2 && leap_year(year) ? 29 : days[month - 1];
}

void check_range(double value, double lo, double hi, const char* name) {
    if (!std::isfinite(value) || value < lo || value > hi)
        throw InputError(std::string(name) + ": " + std::to_string(value) + " is outside [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "]");
}

void validate(const CivilTime& t, const Observer& o) {
    check_range(t.month, 1, 12, "month");
    check_range(t.day, 1, days_in_month(t.year, t.month), "day");
    check_range(t.hour, 0, 23, "hour");
    check_range(t.minute, 0, 59, "minute");
    if (!(t.second >= 0.0 && t.second < 60.0)) throw InputError("second: must lie in [0, 60)");
    check_range(t.utc_offset_hours, -14, 14, "UTC offset (hours)");
    check_range(o.latitude_deg, -90, 90, "latitude");
    check_range(o.longitude_deg, -180, 180, "longitude");
    if (!std::isfinite(o.height_m) || !std::isfinite(o.pressure_mbar) || !std::isfinite(o.temperature_c))
        throw InputError("observer height, pressure and temperature must be finite");
}

} // namespace

SolarPosition solar_position(const CivilTime& t, const Observer& o) {
    validate(t, o);
    constexpr double kDeg = M_PI / 180.0;
    // The civil clock to a UT Julian day: local midnight's day plus the clock, minus the
    // zone offset (in days, so a negative offset moves into the next UT day by itself).
    ln_date midnight{t.year, t.month, t.day, 0, 0, 0.0};
    const double jd =
        ln_get_julian_day(&midnight) + (t.hour + t.minute / 60.0 + t.second / 3600.0 - t.utc_offset_hours) / 24.0;
    // The ephemeris runs on dynamical time; Earth's rotation (the hour angle) on UT.
    const double jde = ln_get_jde(jd);

    // libnova's VSOP87 Earth, turned into the sun's geocentric position. Its
    // ln_get_solar_equ_coords is not used: its longitudes are referred to the J2000
    // equinox (0.05 deg off in 2003, 0.014 deg more each year) and lack the aberration,
    // so we precess to the equinox of date and correct as SPA (Reda & Andreas) does.
    ln_helio_posn earth{};
    ln_get_solar_geom_coords(jde, &earth); // already the sun seen from the Earth
    ln_nutation nutation{};
    ln_get_nutation(jde, &nutation);
    const double T = (jde - 2451545.0) / 36525.0;
    const double precession = (5029.0966 * T + 1.11113 * T * T) / 3600.0; // in longitude
    const double aberration = -20.4898 / 3600.0 / earth.R;
    const double lambda = (earth.L + precession + nutation.longitude + aberration) * kDeg;
    const double beta = earth.B * kDeg;
    const double epsilon = (nutation.ecliptic + nutation.obliquity) * kDeg; // true obliquity
    ln_equ_posn geocentric{};
    geocentric.ra =
        std::atan2(std::sin(lambda) * std::cos(epsilon) - std::tan(beta) * std::sin(epsilon), std::cos(lambda)) / kDeg;
    geocentric.dec =
        std::asin(std::sin(beta) * std::cos(epsilon) + std::cos(beta) * std::sin(epsilon) * std::sin(lambda)) / kDeg;

    // Topocentric: the observer sits up to 6400 km off the Earth's centre (8.8" parallax).
    ln_lnlat_posn where{o.longitude_deg, o.latitude_deg};
    ln_equ_posn shift{};
    ln_get_parallax(&geocentric, earth.R, &where, o.height_m, jd, &shift);
    const double ra = geocentric.ra + shift.ra, dec = (geocentric.dec + shift.dec) * kDeg;

    // Local hour angle from apparent sidereal time, then the horizon frame.
    const double H = (ln_get_apparent_sidereal_time(jd) * 15.0 + o.longitude_deg - ra) * kDeg;
    const double phi = o.latitude_deg * kDeg;
    const double elevation =
        std::asin(std::clamp(std::sin(phi) * std::sin(dec) + std::cos(phi) * std::cos(dec) * std::cos(H), -1.0, 1.0));
    // Azimuth eastward from north: atan2(-sin H cos d, cos phi sin d - sin phi cos d cos H).
    double azimuth = std::atan2(-std::sin(H) * std::cos(dec),
                                std::cos(phi) * std::sin(dec) - std::sin(phi) * std::cos(dec) * std::cos(H)) /
                     kDeg;
    azimuth = std::fmod(azimuth + 360.0, 360.0);

    SolarPosition p;
    p.julian_day = jd;
    p.elevation_deg = elevation / kDeg;
    p.azimuth_deg = azimuth;
    // Refraction lifts the sun by ~0.5 deg at the horizon; the formula is meaningless well
    // below it, where the sun is down anyway.
    if (o.refraction && p.elevation_deg > -1.0)
        p.elevation_deg += ln_get_refraction_adj(p.elevation_deg, o.pressure_mbar, o.temperature_c);
    return p;
}

CivilTime at_time_of_day(CivilTime time, double hours) {
    hours = std::fmod(hours, 24.0);
    if (hours < 0.0) hours += 24.0;
    const double total_seconds = std::floor(hours * 3600.0 * 1000.0 + 0.5) / 1000.0;
    time.hour = static_cast<int>(total_seconds / 3600.0) % 24;
    time.minute = static_cast<int>(std::fmod(total_seconds, 3600.0) / 60.0);
    time.second = std::fmod(total_seconds, 60.0);
    return time;
}

double time_of_day_hours(const CivilTime& time) {
    return time.hour + time.minute / 60.0 + time.second / 3600.0;
}

} // namespace kmr::sun
