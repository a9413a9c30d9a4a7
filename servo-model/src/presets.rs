//! The named configurations of model.md section 4: paper (4.1), physical (4.2) and its
//! Gaussian variant, and the split pair's defaults (4.3).

use crate::controller::{BasisKind, ControllerParams, GMode, NetworkConfig, ReferenceMode};
use crate::plant::{PlantParams, PlantVariant};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A complete closed-loop configuration: plant, controller, disturbances, initial state and
/// integration settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Preset {
    pub plant: PlantParams,
    pub controller: ControllerParams,
    /// Flow modelling error w(t) = w_amp (sin t + 2) (model.md 4).
    pub w_amp: f64,
    /// Constant external load force d [N] (0 in both presets).
    pub d: f64,
    /// Initial position, velocity (state units) and chamber pressures [Pa].
    pub x0: f64,
    pub v0: f64,
    pub p1_0: f64,
    pub p2_0: f64,
    /// Fixed solver step [s].
    pub step: f64,
    /// Default simulated interval [s].
    pub t_stop: f64,
}

/// The built-in flow error of model.md 4.2, w(t) = w_amp (sin t + 2) [m3/s] (the FMUs'
/// input `Q_error` adds to it). One definition for the Co-Simulation stages and the Model
/// Exchange derivatives of the FMU models.
#[inline]
pub fn builtin_flow_error(w_amp: f64, t: f64) -> f64 {
    w_amp * (crate::math::sin(t) + 2.0)
}

/// The constant-basis network of the paper (one node, Phi_i = scale_i).
pub const fn constant_basis(scale: [f64; 3]) -> NetworkConfig {
    NetworkConfig {
        kind: BasisKind::Constant,
        grid: [1, 1, 1],
        input_scale: [f64::INFINITY; 3],
        span: 1.0,
        width: 1.0,
        normalized: true,
        scale,
    }
}

/// model.md 4.1: the paper's example in mm, mm/s, mm/s^2 on the state-space plant [M6].
pub fn paper() -> Preset {
    let ps = 20.0;
    Preset {
        plant: PlantParams {
            variant: PlantVariant::StateSpace,
            m: 2200.0,
            area: 2e-3,
            b: 500.0,
            bv: 200.0,
            ps,
            pr: 0.0,
            v01: 5e-4,
            v02: 5e-3,
            cm: 2e-5,
            kf: 8e-2,
            u_max: f64::INFINITY,
            tau_v: 0.0,
            stroke: f64::INFINITY,
            length_scale: 1000.0,
        },
        controller: ControllerParams {
            reference: ReferenceMode::Builtin,
            ad: 40.0,
            wd: 0.4 * PI,
            kb_c: [40.0, 60.0, 150.0],
            kb_a: [2.0, 2.0, 4.0],
            kb_w: 5.0,
            d: [0.0; 3],
            gamma: [10.0, 3.0, 6.0],
            delta: [0.8, 0.7, 0.6],
            theta: [3.0, 2.0, 2.0],
            sigma: [2.0, 0.3, 0.5],
            w_norm_max: [f64::INFINITY; 2],
            m_f3: 3.0,
            w0: [-100.0, 20.0, 10.0],
            net: constant_basis([0.2, 0.4, 0.06]),
            u_max: f64::INFINITY,
            g: GMode::Constant((ps / 2.0_f64).sqrt()),
        },
        w_amp: 1.0,
        d: 0.0,
        x0: 0.0,
        v0: 0.0,
        p1_0: 0.0,
        p2_0: 0.0,
        step: 1e-3,
        t_stop: 50.0,
    }
}

/// model.md 4.2: a consistent valve-controlled double-rod cylinder in SI units on the
/// two-chamber plant [M5].
pub fn physical() -> Preset {
    let ps = 7e6;
    let plant = PlantParams {
        variant: PlantVariant::TwoChamber,
        m: 40.0,
        area: 2e-4,
        b: 80.0,
        bv: 2e8,
        ps,
        pr: 0.0,
        v01: 4e-5,
        v02: 4e-5,
        cm: 1e-12,
        kf: 1.2e-8,
        u_max: 10.0,
        tau_v: 0.0,
        stroke: 0.1,
        length_scale: 1.0,
    };
    let f1n = nominal_f1(&plant);
    let f3n = nominal_f3(&plant);
    Preset {
        plant,
        controller: ControllerParams {
            reference: ReferenceMode::Builtin,
            ad: 0.02,
            wd: 0.4 * PI,
            kb_c: [0.025, 0.06, 0.30],
            kb_a: [0.001, 0.002, 0.01],
            kb_w: 5.0,
            d: [0.016, 0.026, 0.10],
            gamma: [20.0, 20.0, 20.0],
            delta: [0.8, 0.7, 0.6],
            theta: [1.0, 1.0, 1e-5],
            sigma: [1e-3; 3],
            w_norm_max: [f64::INFINITY; 2],
            m_f3: 0.3 * f3n,
            w0: [0.8 * f1n, 0.0, 1.25 * f3n],
            net: constant_basis([1.0; 3]),
            u_max: 10.0,
            g: GMode::Pressure { ps, floor: 1e-3 },
        },
        w_amp: 2e-7,
        d: 0.0,
        x0: 0.0,
        v0: 0.0,
        p1_0: ps / 2.0,
        p2_0: ps / 2.0,
        step: 1e-4,
        t_stop: 50.0,
    }
}

/// Nominal f1 of [M6]: 4 A^2 Bv/(m Ve) - b^2/m^2, Ve = V01 + V02.
pub fn nominal_f1(p: &PlantParams) -> f64 {
    let ve = p.v01 + p.v02;
    4.0 * p.area * p.area * p.bv / (p.m * ve) - p.b * p.b / (p.m * p.m)
}

/// Nominal f3 of [M6]: 4 A Bv Kf/(m Ve).
pub fn nominal_f3(p: &PlantParams) -> f64 {
    let ve = p.v01 + p.v02;
    4.0 * p.area * p.bv * p.kf / (p.m * ve)
}

/// Splits `n` into three grid factors as evenly as possible (largest first).
pub fn grid_for(n: usize) -> [usize; 3] {
    let mut best = [n, 1, 1];
    let mut best_spread = n;
    for a in 1..=n {
        if n % a != 0 {
            continue;
        }
        for b in 1..=a {
            if (n / a) % b != 0 {
                continue;
            }
            let c = n / a / b;
            if c > b {
                continue;
            }
            if a - c < best_spread {
                best_spread = a - c;
                best = [a, b, c];
            }
        }
    }
    best
}

/// A Gaussian network of `n` nodes for a preset: input X = (x1, x2, x3) normalised by the
/// state constraints' centres c_i, centres on a grid over [-1, 1]^3, normalised basis, and
/// the preset's basis amplitudes.
pub fn gaussian_network(n: usize, p: &Preset) -> NetworkConfig {
    let grid = grid_for(n);
    let g_max = grid[0].max(2) as f64;
    NetworkConfig {
        kind: BasisKind::Gaussian,
        grid,
        input_scale: p.controller.kb_c,
        span: 1.0,
        width: 2.0 / (g_max - 1.0),
        normalized: true,
        scale: p.controller.net.scale,
    }
}

/// The network of [`physical_gaussian`]: 3 x 3 Gaussian nodes over X = (x1/c_1, x2/c_2)
/// (c_i the state constraints' centres of [M8]; x3 is not an input), centres on
/// {-1, 0, 1}^2, width eta = 1 (the centre spacing), normalised basis (partition of unity),
/// unit amplitudes. docs/gaussian-tuning.md gives the reasoning.
pub fn physical_gaussian_network(p: &Preset) -> NetworkConfig {
    let c = p.controller.kb_c;
    NetworkConfig {
        kind: BasisKind::Gaussian,
        grid: [3, 3, 1],
        input_scale: [c[0], c[1], f64::INFINITY],
        span: 1.0,
        width: 1.0,
        normalized: true,
        scale: [1.0; 3],
    }
}

/// [M14] adaptation gains of [`physical_gaussian`]: Theta2 and Theta3 are 1000 times the
/// constant-basis preset's. With the normalised basis, f_hat_i changes at the rate
/// Theta_i sum_j phi_j^2 (mean sum_j phi_j^2 ~ 0.19 along the physical trajectory), so the
/// common mode of W2 adapts ~190 times faster than the constant basis' W2, fast enough to
/// follow the time-varying flow error w(t) of [M5]/[M6]; W1 keeps Theta1 = 1 (a faster W1
/// makes the tail error worse: W1 and W3 are only identifiable through their ratio in u).
pub const PHYSICAL_GAUSSIAN_THETA: [f64; 3] = [1.0, 1000.0, 1e-2];

/// The physical preset with Gaussian RBF networks (model.md 3.2): [`physical`] with the
/// network [`physical_gaussian_network`] and the gains [`PHYSICAL_GAUSSIAN_THETA`];
/// everything else (plant, gamma, delta, sigma, m_f3, W(0), constraints) is unchanged.
/// Tuned so that it tracks better than the constant basis with the flow error on and off
/// (docs/gaussian-tuning.md).
pub fn physical_gaussian() -> Preset {
    let mut p = physical();
    p.controller.net = physical_gaussian_network(&p);
    p.controller.theta = PHYSICAL_GAUSSIAN_THETA;
    p
}

/// [M8] centre c_3 of the acceleration constraint k_b3 of [`physical_split`] [m/s^2]
/// (physical: 0.30). model.md 4.3.
pub const SPLIT_KB_C3: f64 = 3.0;
/// (20) gain gamma_1 of [`physical_split`] [1/s] (physical: 20). model.md 4.3.
pub const SPLIT_GAMMA1: f64 = 100.0;

/// model.md 4.3: the defaults of the split pair (`HydraulicServo` + `TvblfController` as two
/// FMUs under a co-simulation master): [`physical`] with the acceleration constraint's
/// centre c_3 = [`SPLIT_KB_C3`] (k_a3 ~ 2.9 m/s^2 instead of ~0.2 m/s^2) and gamma_1 =
/// [`SPLIT_GAMMA1`]; plant, flow error, the other gains, networks and adaptation unchanged.
/// Keeps every constraint over 0..50 s with the flow error on under a Jacobi master (one
/// step of loop lag) at every communication step from 1e-4 s to 6e-3 s
/// (`servo-model/examples/split_pair.rs`).
pub fn physical_split() -> Preset {
    let mut p = physical();
    p.controller.kb_c[2] = SPLIT_KB_C3;
    p.controller.gamma[0] = SPLIT_GAMMA1;
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::ClosedLoop;

    #[test]
    fn physical_gaussian_changes_only_the_networks_and_their_gains() {
        let (c, g) = (physical(), physical_gaussian());
        assert_eq!(c.plant, g.plant);
        assert_eq!(
            (c.w_amp, c.d, c.step, c.t_stop),
            (g.w_amp, g.d, g.step, g.t_stop)
        );
        let (cc, gc) = (c.controller, g.controller);
        assert_eq!(cc.net.kind, BasisKind::Constant);
        assert_eq!(gc.net.kind, BasisKind::Gaussian);
        assert_eq!(gc.net.nodes(), 9);
        let mut same = gc;
        same.net = cc.net;
        same.theta = cc.theta;
        assert_eq!(same, cc);
        gc.validate().unwrap();
        // The reference stays inside the grid: |yd|, |yd'| < span in normalised units
        // ([M7]: |yd| <= Ad pi/4 and |yd'| <= |a'| + |a| |b'| <= Ad (wd + pi/4)).
        let q = std::f64::consts::FRAC_PI_4;
        let x1 = cc.ad * q / gc.net.input_scale[0];
        let x2 = cc.ad * (cc.wd + q) / gc.net.input_scale[1];
        assert!(x1 < gc.net.span && x2 < gc.net.span, "{x1} {x2}");
        assert!(gc.net.input_scale[2].is_infinite());
    }

    #[test]
    fn physical_split_changes_only_c3_and_gamma1() {
        let (p, s) = (physical(), physical_split());
        assert_eq!(p.plant, s.plant);
        assert_eq!(
            (p.w_amp, p.d, p.step, p.t_stop),
            (s.w_amp, s.d, s.step, s.t_stop)
        );
        let mut same = s.controller;
        same.kb_c[2] = p.controller.kb_c[2];
        same.gamma[0] = p.controller.gamma[0];
        assert_eq!(same, p.controller);
        assert_ne!(s.controller, p.controller);
        s.controller.validate().unwrap();
    }

    /// RMS z1 over the last 10 s and whether every constraint held over 0..50 s.
    fn tail_rms(p: Preset) -> (f64, bool) {
        let mut cl = ClosedLoop::new(p, 0.0).unwrap();
        let mut s = crate::summary::Summary::new(50.0);
        s.add(&cl.sample());
        let n = (50.0 / p.step).round() as u64;
        for k in 0..n {
            cl.step_to(p.step, (k + 1) as f64 * p.step).unwrap();
            s.add(&cl.sample());
        }
        (s.rms_z1_tail(), s.constraints_held())
    }

    /// The improvement docs/gaussian-tuning.md reports is at least a factor 5 in RMS z1 of
    /// the last 10 s, flow error on and off (1e6 RK4 steps: release builds only).
    #[test]
    #[cfg_attr(debug_assertions, ignore = "long closed-loop run; use --release")]
    fn physical_gaussian_reduces_the_tail_error_by_a_factor_5() {
        for w_amp in [physical().w_amp, 0.0] {
            let mut c = physical();
            c.w_amp = w_amp;
            let mut g = physical_gaussian();
            g.w_amp = w_amp;
            let ((rc, okc), (rg, okg)) = (tail_rms(c), tail_rms(g));
            assert!(okc && okg, "w_amp {w_amp}: constraints");
            assert!(
                5.0 * rg < rc,
                "w_amp {w_amp}: Gaussian {rg:e}, constant {rc:e}"
            );
        }
    }
}
