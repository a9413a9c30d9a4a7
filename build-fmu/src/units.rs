//! The unit table: every unit name a variable table may use (`VarMeta::unit`), with its
//! SI base-unit exponents, factor and display units (FMI 2.0 `UnitDefinitions`).
//!
//! FMI 2.0 semantics: a value `v` in unit `u` is `factor * v + offset` in the base units
//! `kg^kg m^m s^s A^A K^K mol^mol cd^cd rad^rad`; a display unit shows
//! `factor * v + offset` for a value `v` in `u` (so `mm` of `m` has factor 1000).
//!
//! A unit name that is missing here is a build error naming the variable, so a new unit
//! forces a new row.

use std::f64::consts::PI;

/// SI base-unit exponents of a unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Base {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

/// A display unit of a unit: shown value = `factor * value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// One row of the unit table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    /// `None`: the unit has no integer-exponent SI form (FMI 2.0 `BaseUnit` exponents are
    /// integers), e.g. `m3/(s.V.Pa0.5)`; the `Unit` is then written without `BaseUnit`.
    pub base: Option<Base>,
    /// Factor to the base units (1 for coherent SI units).
    pub factor: f64,
    pub display: &'static [DisplayUnit],
}

const fn b(kg: i32, m: i32, s: i32, a: i32) -> Base {
    Base {
        kg,
        m,
        s,
        a,
        k: 0,
        mol: 0,
        cd: 0,
        rad: 0,
    }
}

const fn rad(s: i32) -> Base {
    Base {
        rad: 1,
        ..b(0, 0, s, 0)
    }
}

const fn d(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

const fn si(name: &'static str, base: Base, display: &'static [DisplayUnit]) -> UnitDef {
    UnitDef {
        name,
        base: Some(base),
        factor: 1.0,
        display,
    }
}

const fn scaled(name: &'static str, base: Base, factor: f64) -> UnitDef {
    UnitDef {
        name,
        base: Some(base),
        factor,
        display: &[],
    }
}

/// The table. Sorted by topic; names are unique (checked by a test).
pub const UNITS: &[UnitDef] = &[
    // kinematics (SI, with mm display units)
    si("m", b(0, 1, 0, 0), &[d("mm", 1e3)]),
    si("m/s", b(0, 1, -1, 0), &[d("mm/s", 1e3)]),
    si("m/s2", b(0, 1, -2, 0), &[d("mm/s2", 1e3)]),
    si("m/s3", b(0, 1, -3, 0), &[d("mm/s3", 1e3)]),
    si("1/m", b(0, -1, 0, 0), &[d("1/mm", 1e-3)]),
    // kinematics in mm (the paper example's units)
    scaled("mm", b(0, 1, 0, 0), 1e-3),
    scaled("mm/s", b(0, 1, -1, 0), 1e-3),
    scaled("mm/s2", b(0, 1, -2, 0), 1e-3),
    scaled("mm/s3", b(0, 1, -3, 0), 1e-3),
    // geometry
    si("m2", b(0, 2, 0, 0), &[d("mm2", 1e6), d("cm2", 1e4)]),
    si("m3", b(0, 3, 0, 0), &[d("L", 1e3), d("cm3", 1e6)]),
    // time, frequency, angle
    si("s", b(0, 0, 1, 0), &[d("ms", 1e3)]),
    si("1/s", b(0, 0, -1, 0), &[]),
    si("1/s2", b(0, 0, -2, 0), &[]),
    si("Hz", b(0, 0, -1, 0), &[]),
    si("rad", rad(0), &[d("deg", 180.0 / PI)]),
    si("rad/s", rad(-1), &[d("rpm", 60.0 / (2.0 * PI))]),
    // mechanics
    si("kg", b(1, 0, 0, 0), &[]),
    si("N", b(1, 1, -2, 0), &[d("kN", 1e-3)]),
    si("N/m", b(1, 0, -2, 0), &[d("N/mm", 1e-3)]),
    si("N.s/m", b(1, 0, -1, 0), &[]),
    si("kg/m3", b(1, -3, 0, 0), &[]),
    // hydraulics
    si("Pa", b(1, -1, -2, 0), &[d("bar", 1e-5), d("MPa", 1e-6)]),
    si(
        "Pa/s",
        b(1, -1, -3, 0),
        &[d("bar/s", 1e-5), d("MPa/s", 1e-6)],
    ),
    si("Pa.s", b(1, -1, -1, 0), &[]),
    si("m3/s", b(0, 3, -1, 0), &[d("L/min", 6e4)]),
    // leakage coefficients: m5/(N.s) = m3/(s.Pa) = kg-1 m4 s
    si("m5/(N.s)", b(-1, 4, 1, 0), &[]),
    si("m3/(s.Pa)", b(-1, 4, 1, 0), &[]),
    // valve: flow gain per volt and per square root of pressure (half-integer exponents)
    UnitDef {
        name: "m3/(s.V.Pa0.5)",
        base: None,
        factor: 1.0,
        display: &[],
    },
    si("m3/(s.V)", b(-1, 1, 2, 1), &[]),
    // electrics
    si("V", b(1, 2, -3, -1), &[]),
    si("V/s", b(1, 2, -4, -1), &[]),
    si("1/V", b(-1, -2, 3, 1), &[]),
];

/// The row for a unit name, if the table has one.
pub fn lookup(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_unique_and_display_units_unique_per_unit() {
        let mut seen = HashSet::new();
        for u in UNITS {
            assert!(seen.insert(u.name), "unit {} twice", u.name);
            let mut ds = HashSet::new();
            for du in u.display {
                assert!(
                    ds.insert(du.name),
                    "display unit {} twice in {}",
                    du.name,
                    u.name
                );
                assert!(du.factor.is_finite() && du.factor > 0.0);
            }
            assert!(u.factor.is_finite() && u.factor > 0.0);
        }
    }

    #[test]
    fn spot_checks() {
        let v = lookup("V").and_then(|u| u.base);
        assert_eq!(v, Some(b(1, 2, -3, -1)));
        let q = lookup("m3/s").map(|u| u.display[0]);
        assert_eq!(q, Some(d("L/min", 60_000.0)));
        assert_eq!(lookup("mm").map(|u| u.factor), Some(0.001));
        assert!(lookup("furlong").is_none());
    }
}
