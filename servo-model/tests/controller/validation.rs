//! Parameter checks: every refusal names the variable (or the variables of a relation) with its value.

use super::*;
use crate::networks::gaussian;

fn expect_invalid(p: ControllerParams, name: &str, value: f64) {
    let named = match p.validate() {
        Err(ModelError::InvalidParameter {
            name: got,
            value: v,
            ..
        }) => vec![(got, v)],
        // a relation between parameters names every one of them
        Err(ModelError::InvalidCombination { names, values, .. }) => {
            names.iter().copied().zip(values).collect()
        }
        other => panic!("expected InvalidParameter {name}, got {other:?}"),
    };
    assert!(
        named
            .iter()
            .any(|&(n, v)| n == name && (v == value || (v.is_nan() && value.is_nan()))),
        "{name} = {value} not among {named:?}"
    );
    let msg = p.validate().unwrap_err().to_string();
    assert!(msg.contains(name), "{msg}");
}

#[test]
fn bad_parameters_are_named() {
    let base = paper();
    base.validate().unwrap();
    physical().validate().unwrap();
    let mut gaussian_ok = gaussian(paper(), [4, 4, 4], true);
    gaussian_ok.w_norm_max = [1e4, 1e4];
    gaussian_ok.validate().unwrap();

    let set = |f: &dyn Fn(&mut ControllerParams)| {
        let mut p = base;
        f(&mut p);
        p
    };
    expect_invalid(set(&|p| p.gamma[0] = 0.0), "gain.gamma1", 0.0);
    expect_invalid(set(&|p| p.gamma[2] = f64::NAN), "gain.gamma3", f64::NAN);
    expect_invalid(set(&|p| p.delta[1] = 0.0), "gain.delta2", 0.0);
    expect_invalid(set(&|p| p.theta[2] = -1.0), "adapt.Theta3", -1.0);
    expect_invalid(set(&|p| p.sigma[0] = -0.1), "adapt.sigma1", -0.1);
    expect_invalid(set(&|p| p.d[1] = -1.0), "constraint.D2", -1.0);
    // k_a1 = c1 - |a1| - D1 must stay > 0: a large a1 names a1 (the one set), c1 and D1
    let big_a = set(&|p| p.kb_a[0] = 1e3);
    expect_invalid(big_a, "constraint.a1", 1e3);
    expect_invalid(big_a, "constraint.c1", big_a.kb_c[0]);
    // c_2 - |a_2| - D_2 = 60 - 2 - 58.5 < 0: k_a2(t) would reach 0.
    expect_invalid(set(&|p| p.d[1] = 58.5), "constraint.c2", 60.0);
    expect_invalid(set(&|p| p.kb_a[0] = -41.0), "constraint.c1", 40.0);
    expect_invalid(
        set(&|p| p.kb_a[2] = f64::INFINITY),
        "constraint.a3",
        f64::INFINITY,
    );
    expect_invalid(set(&|p| p.wd = f64::NAN), "reference.wd", f64::NAN);
    expect_invalid(
        set(&|p| p.kb_w = f64::INFINITY),
        "constraint.w",
        f64::INFINITY,
    );
    expect_invalid(
        set(&|p| p.ad = f64::INFINITY),
        "reference.Ad",
        f64::INFINITY,
    );
    expect_invalid(set(&|p| p.m_f3 = 0.0), "adapt.mf3", 0.0);
    expect_invalid(set(&|p| p.w0[2] = 2.0), "adapt.W3_start", 2.0);
    expect_invalid(set(&|p| p.u_max = 0.0), "command.u_max", 0.0);
    expect_invalid(set(&|p| p.u_max = f64::NAN), "command.u_max", f64::NAN);
    expect_invalid(set(&|p| p.net.scale[2] = 0.0), "net.Phi3", 0.0);
    expect_invalid(set(&|p| p.net.width = 0.0), "net.width", 0.0);
    expect_invalid(set(&|p| p.net.span = -1.0), "net.span", -1.0);
    expect_invalid(set(&|p| p.net.input_scale[1] = 0.0), "net.scale_x2", 0.0);
    expect_invalid(set(&|p| p.g = GMode::Constant(0.0)), "g", 0.0);
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: -1.0,
                floor: 0.1,
            }
        }),
        "g.Ps",
        -1.0,
    );
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: 7e6,
                floor: 0.0,
            }
        }),
        "g.floor",
        0.0,
    );
    expect_invalid(
        set(&|p| {
            p.g = GMode::Pressure {
                ps: 7e6,
                floor: 1.5,
            }
        }),
        "g.floor",
        1.5,
    );
    expect_invalid(set(&|p| p.w_norm_max[1] = 0.0), "adapt.M2", 0.0);
    // Initial weights outside the projection ball.
    expect_invalid(set(&|p| p.w_norm_max[0] = 50.0), "adapt.W1_start", -100.0);
    // u_max = +inf and w_norm_max = +inf are legal.
    set(&|p| p.u_max = f64::INFINITY).validate().unwrap();
}

#[test]
fn invalid_grid_never_panics() {
    let p = gaussian(paper(), [300, 1, 1], true);
    assert!(p.validate().is_err());
    let w = Weights::zeros(MAX_NODES);
    let m = Measurement::default();
    assert_eq!(p.f_hat(&m, &w), [0.0; 3]);
    let (r, c) = (p.reference(0.0), p.constraints(0.0));
    assert!(matches!(
        p.evaluate(0.0, &r, &c, &m, &w),
        Err(ModelError::InvalidParameter {
            name: "net.grid1*net.grid2*net.grid3",
            ..
        })
    ));
    let mut dw = Weights::zeros(MAX_NODES);
    assert!(p.weight_rhs(0.0, &r, &c, &m, 1.0, &w, &mut dw).is_err());
}
