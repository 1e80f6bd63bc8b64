#pragma once
// Where the sun stands in the sky for a date, a clock time, a time zone and a place on the
// Earth: apparent topocentric elevation and azimuth (the convention of
// docs/design.md#world-and-sun-direction: azimuth clockwise from north, 0 N, 90 E,
// 180 S, 270 W), through libnova's VSOP87 solar ephemeris (Meeus), with parallax and,
// optionally, atmospheric refraction. Validated
// against NREL's SPA and the NOAA solar calculator in tests/sun/solar_position_test.cpp.

namespace kmr::sun {

/// A civil date and clock time in a time zone (`utc_offset_hours` east of UTC, so
/// Denver in winter is -7 and Tokyo +9; daylight saving is the caller's business).
struct CivilTime {
    int year = 2024;
    int month = 6;                 ///< 1..12
    int day = 21;                  ///< 1..days of the month
    int hour = 10;                 ///< 0..23
    int minute = 0;                ///< 0..59
    double second = 0.0;           ///< [0, 60)
    double utc_offset_hours = 0.0; ///< [-14, 14]
};

/// Where the observer stands and, for refraction, the air around them.
struct Observer {
    double latitude_deg = 0.0;  ///< [-90, 90], north positive
    double longitude_deg = 0.0; ///< [-180, 180], east positive
    double height_m = 0.0;      ///< above sea level, for parallax
    double pressure_mbar = 1010.0;
    double temperature_c = 10.0;
    bool refraction = true; ///< lift the sun by the atmosphere's refraction
};

/// The sun's apparent position for an observer.
struct SolarPosition {
    double elevation_deg = 0.0; ///< above the horizon (refraction-corrected when asked)
    double azimuth_deg = 0.0;   ///< clockwise from north, [0, 360)
    double julian_day = 0.0;    ///< UT Julian day of the instant
    double zenith_deg() const { return 90.0 - elevation_deg; }
};

/// The sun's position at `time` for `observer`. Throws kmr::InputError naming the field
/// for a date or time out of range (month 13, 31 April, minute 60), a latitude outside
/// [-90, 90], a longitude outside [-180, 180] or a UTC offset outside [-14, 14].
SolarPosition solar_position(const CivilTime& time, const Observer& observer);

/// `time` with its clock set to `hours` after local midnight ([0, 24), minutes and
/// seconds from the fraction): what a time-of-day slider moves.
CivilTime at_time_of_day(CivilTime time, double hours);

/// Hours after local midnight of `time`'s clock.
double time_of_day_hours(const CivilTime& time);

} // namespace kmr::sun
