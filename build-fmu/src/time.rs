//! Reproducible timestamps: one epoch (seconds since 1970-01-01T00:00:00Z) per build,
//! taken from `SOURCE_DATE_EPOCH`, else from the last git commit, else a fixed value.
//! It feeds `generationDateAndTime` and the zip entries' modification times.

use std::path::Path;
use std::process::Command;

/// Fallback epoch when neither `SOURCE_DATE_EPOCH` nor git is available:
/// 1980-01-01T00:00:00Z, the earliest time a zip archive can store.
pub const FALLBACK_EPOCH: i64 = 315_532_800;

/// Where the build epoch came from (printed by the CLI).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EpochSource {
    SourceDateEpoch,
    GitCommit,
    Fallback,
}

/// The build epoch: `SOURCE_DATE_EPOCH` if set (must be an integer, else an error),
/// else `git log -1 --format=%ct` run in `repo`, else [`FALLBACK_EPOCH`].
pub fn build_epoch(repo: &Path) -> Result<(i64, EpochSource), String> {
    if let Ok(s) = std::env::var("SOURCE_DATE_EPOCH") {
        let s = s.trim();
        return s
            .parse::<i64>()
            .map(|e| (e, EpochSource::SourceDateEpoch))
            .map_err(|_| format!("SOURCE_DATE_EPOCH={s:?} is not an integer number of seconds"));
    }
    let git = Command::new("git")
        .arg("-C")
        .arg(repo)
        .args(["log", "-1", "--format=%ct"])
        .output();
    if let Ok(out) = git {
        if out.status.success() {
            if let Ok(e) = String::from_utf8_lossy(&out.stdout).trim().parse::<i64>() {
                return Ok((e, EpochSource::GitCommit));
            }
        }
    }
    Ok((FALLBACK_EPOCH, EpochSource::Fallback))
}

/// A UTC calendar date and time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Civil {
    pub year: i64,
    pub month: u8,
    pub day: u8,
    pub hour: u8,
    pub minute: u8,
    pub second: u8,
}

/// Year, month (1-12), day (1-31) of the proleptic Gregorian calendar for a day count
/// relative to 1970-01-01 (Howard Hinnant's `civil_from_days` algorithm, written out).
pub fn civil_from_days(days: i64) -> (i64, u8, u8) {
    // Shift the epoch to 0000-03-01 so that leap days fall at the end of a year.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097); // day of era, 0..=146096
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365; // 0..=399
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100); // day of (March-based) year, 0..=365
    let mp = (5 * doy + 2) / 153; // March-based month, 0..=11
    let day = (doy - (153 * mp + 2) / 5 + 1) as u8;
    let month = if mp < 10 { mp + 3 } else { mp - 9 } as u8;
    let year = yoe + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

/// Splits seconds since the Unix epoch into a UTC calendar date and time.
pub fn civil_from_epoch(epoch: i64) -> Civil {
    let days = epoch.div_euclid(86_400);
    let secs = epoch.rem_euclid(86_400);
    let (year, month, day) = civil_from_days(days);
    Civil {
        year,
        month,
        day,
        hour: (secs / 3600) as u8,
        minute: (secs % 3600 / 60) as u8,
        second: (secs % 60) as u8,
    }
}

/// `xs:dateTime` in UTC: `YYYY-MM-DDTHH:MM:SSZ`. Errors for years outside 0..=9999.
pub fn xs_date_time(epoch: i64) -> Result<String, String> {
    let c = civil_from_epoch(epoch);
    if !(0..=9999).contains(&c.year) {
        return Err(format!("epoch {epoch} s is outside the years 0000..9999"));
    }
    Ok(format!(
        "{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z",
        c.year, c.month, c.day, c.hour, c.minute, c.second
    ))
}

/// The zip (MS-DOS) timestamp for an epoch, clamped to the range a zip can store
/// (1980-01-01 .. 2107-12-31); seconds are stored with 2 s resolution.
pub fn zip_date_time(epoch: i64) -> zip::DateTime {
    const MAX: i64 = 4_354_819_198; // 2107-12-31T23:59:58Z
    let c = civil_from_epoch(epoch.clamp(FALLBACK_EPOCH, MAX));
    zip::DateTime::from_date_and_time(c.year as u16, c.month, c.day, c.hour, c.minute, c.second)
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_dates() {
        assert_eq!(xs_date_time(0).as_deref(), Ok("1970-01-01T00:00:00Z"));
        assert_eq!(
            xs_date_time(FALLBACK_EPOCH).as_deref(),
            Ok("1980-01-01T00:00:00Z")
        );
        assert_eq!(
            xs_date_time(951_782_400).as_deref(),
            Ok("2000-02-29T00:00:00Z")
        );
        assert_eq!(
            xs_date_time(1_709_251_199).as_deref(),
            Ok("2024-02-29T23:59:59Z")
        );
        assert_eq!(
            xs_date_time(4_102_444_800).as_deref(),
            Ok("2100-01-01T00:00:00Z")
        );
        assert_eq!(xs_date_time(-1).as_deref(), Ok("1969-12-31T23:59:59Z"));
    }

    #[test]
    fn civil_round_trip_against_day_by_day_walk() {
        // Walk day by day from 1970-01-01 for ~400 years and compare with the formula.
        let (mut y, mut m, mut d) = (1970i64, 1u8, 1u8);
        for days in 0..146_097 {
            assert_eq!(civil_from_days(days), (y, m, d), "day {days}");
            let leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
            let len = match m {
                1 | 3 | 5 | 7 | 8 | 10 | 12 => 31,
                4 | 6 | 9 | 11 => 30,
                _ if leap => 29,
                _ => 28,
            };
            d += 1;
            if d > len {
                d = 1;
                m += 1;
                if m > 12 {
                    m = 1;
                    y += 1;
                }
            }
        }
    }

    #[test]
    fn zip_time_is_clamped() {
        let t = zip_date_time(0);
        assert_eq!((t.year(), t.month(), t.day()), (1980, 1, 1));
        let t = zip_date_time(1_709_251_199);
        assert_eq!((t.year(), t.month(), t.day(), t.hour()), (2024, 2, 29, 23));
    }
}
