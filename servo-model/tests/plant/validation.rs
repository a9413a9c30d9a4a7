//! Measurement and outputs, start-state layouts, and the parameter checks.

use super::*;

#[test]
fn measurement_uses_pressures_and_no_load_force() {
    let p = physical();
    let x = PlantState::new(0.01, 0.03, 4.2e6, 2.9e6, 0.0);
    let d = 120.0;
    let inp = PlantInputs {
        d,
        ..PlantInputs::default()
    };
    let meas = p.measure(&x);
    let out = p.outputs(&x, &inp);
    let pl = 4.2e6 - 2.9e6;
    assert_eq!(meas.pl, pl);
    assert_eq!(out.pl, pl);
    let x3 = (p.area * pl - p.b * 0.03) / p.m;
    assert!((meas.x3 - x3).abs() <= 1e-12 * x3.abs());
    // The true acceleration includes -d/m; the measured one cannot know d.
    assert!((out.a - (x3 - d / p.m)).abs() <= 1e-12 * x3.abs());
    assert_eq!((meas.x1, meas.x2), (0.01, 0.03));

    // StateSpace: x3 is the state; PL in Pa from (m x3 + b x2)/(λ A).
    let s = paper();
    let xs = s.initial_state(10.0, 5.0, 3.0, 1.0);
    let m = s.measure(&xs);
    assert_eq!(m.x3, xs[2]);
    let pl = (s.m * xs[2] + s.b * xs[1]) / (s.length_scale * s.area);
    assert!((m.pl - pl).abs() <= 1e-12 * pl.abs());
    assert!(
        (m.pl - 2.0).abs() <= 1e-12,
        "initial PL = p1 - p2 = 2 Pa, got {}",
        m.pl
    );
    let o = s.outputs(&xs, &PlantInputs::default());
    assert!((o.pl - 2.0).abs() <= 1e-12);
    assert!((o.p1 - o.p2 - 2.0).abs() <= 1e-12 && (o.p1 + o.p2 - s.ps).abs() <= 1e-12);
}

#[test]
fn initial_state_layouts() {
    let p = physical();
    assert_eq!(
        p.initial_state(0.01, 0.2, 4e6, 3e6),
        PlantState::new(0.01, 0.2, 4e6, 3e6, 0.0)
    );
    let l = with_variant(p, PlantVariant::Lumped);
    assert_eq!(
        l.initial_state(0.01, 0.2, 4e6, 3e6),
        PlantState::new(0.01, 0.2, 1e6, 0.0, 0.0)
    );
    let s = paper();
    let x = s.initial_state(1.0, 2.0, 0.0, 0.0);
    assert_eq!(x, PlantState::new(1.0, 2.0, -s.b * 2.0 / s.m, 0.0, 0.0));
}

// ---------------------------------------------------------------------------------------
// Validation

fn expect_invalid(p: &PlantParams, name: &str, value: f64) {
    let e = p.validate().expect_err("invalid");
    let named = match e {
        ModelError::InvalidParameter {
            name: n, value: v, ..
        } => vec![(n, v)],
        // a relation between parameters names every one of them
        ModelError::InvalidCombination { names, values, .. } => {
            names.iter().copied().zip(values).collect()
        }
        other => panic!("expected InvalidParameter {name} = {value}, got {other:?}"),
    };
    assert!(
        named
            .iter()
            .any(|&(n, v)| n == name && ((v.is_nan() && value.is_nan()) || v == value)),
        "{e}: expected {name} = {value} among {named:?}"
    );
    let msg = e.to_string();
    assert!(msg.contains(name), "message must name {name}: {msg}");
    assert!(
        msg.contains(&format!("{value:e}")),
        "message must give {value:e}: {msg}"
    );
}

/// A relation between two parameters names both, so the one that was set is named: a
/// return pressure above the supply pressure names supply.Pr (not only supply.Ps).
#[test]
fn a_broken_relation_names_every_parameter_in_it() {
    let mut p = physical();
    p.pr = 1e8;
    expect_invalid(&p, "supply.Pr", 1e8);
    expect_invalid(&p, "supply.Ps", p.ps);
    let msg = p.validate().unwrap_err().to_string();
    assert!(
        msg.contains("Pr < Ps") && msg.contains("change any of them"),
        "{msg}"
    );
    let mut p = physical();
    p.v01 = 1e-6;
    expect_invalid(&p, "cylinder.V01", 1e-6);
    expect_invalid(&p, "cylinder.A", p.area);
}

#[test]
fn presets_validate() {
    physical().validate().unwrap();
    paper().validate().unwrap();
    with_variant(physical(), PlantVariant::Lumped)
        .validate()
        .unwrap();
}

#[test]
fn bad_parameters_give_the_named_error() {
    let base = physical();
    type Edit = fn(&mut PlantParams);
    let cases: &[(Edit, &str, f64)] = &[
        (|p| p.m = 0.0, "load.m", 0.0),
        (|p| p.m = f64::INFINITY, "load.m", f64::INFINITY),
        (|p| p.area = -2e-4, "cylinder.A", -2e-4),
        (|p| p.bv = f64::NAN, "oil.Bv", f64::NAN),
        (|p| p.b = -1.0, "load.b", -1.0),
        (|p| p.v01 = 0.0, "cylinder.V01", 0.0),
        (|p| p.v02 = -4e-5, "cylinder.V02", -4e-5),
        (|p| p.ps = 0.0, "supply.Ps", 0.0),
        (|p| p.pr = 8e6, "supply.Ps", 7e6),
        (|p| p.pr = -1.0, "supply.Pr", -1.0),
        (|p| p.cm = -1e-12, "cylinder.Cm", -1e-12),
        (|p| p.kf = f64::NAN, "valve.Kf", f64::NAN),
        (|p| p.u_max = 0.0, "valve.u_max", 0.0),
        (|p| p.u_max = f64::NAN, "valve.u_max", f64::NAN),
        (|p| p.tau_v = -1e-3, "valve.tau", -1e-3),
        (|p| p.tau_v = f64::INFINITY, "valve.tau", f64::INFINITY),
        (|p| p.length_scale = 0.0, "length_scale", 0.0),
        (
            |p| p.stroke = f64::INFINITY,
            "cylinder.stroke",
            f64::INFINITY,
        ),
        (|p| p.stroke = 0.0, "cylinder.stroke", 0.0),
        // A stroke = 2e-4 * 0.25 = 5e-5 > V01 = 4e-5: chamber 1 would reach zero volume.
        (|p| p.stroke = 0.25, "cylinder.stroke", 0.25),
        (
            |p| {
                p.v02 = 1e-5;
                p.stroke = 0.1
            },
            "cylinder.stroke",
            0.1,
        ),
    ];
    for (edit, name, value) in cases {
        let mut p = base;
        edit(&mut p);
        expect_invalid(&p, name, *value);
    }
    // Allowed edge values.
    let mut p = base;
    p.u_max = f64::INFINITY;
    p.tau_v = 0.0;
    p.b = 0.0;
    p.cm = 0.0;
    p.pr = 1e5;
    p.validate().unwrap();
    // An infinite stroke is fine for the lumped and state-space forms only.
    let mut l = with_variant(base, PlantVariant::Lumped);
    l.stroke = f64::INFINITY;
    l.validate().unwrap();
    l.stroke = f64::NAN;
    expect_invalid(&l, "cylinder.stroke", f64::NAN);
    let mut s = paper();
    s.length_scale = f64::NAN;
    expect_invalid(&s, "length_scale", f64::NAN);
}
