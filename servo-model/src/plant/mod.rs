//! The hydraulic servo plant of model.md section 1: valve-controlled double-rod cylinder
//! driving a load mass. Three variants share one state vector layout:
//!
//! | variant        | model.md | state[0] | state[1] | state[2]  | state[3] | state[4]        |
//! |----------------|----------|----------|----------|-----------|----------|-----------------|
//! | `TwoChamber`   | [M1][M2][M5] | x [m] | v [m/s] | P1 [Pa]  | P2 [Pa]  | spool x_s [V]   |
//! | `Lumped`       | [M1][M3][M4] | x     | v       | PL [Pa]   | unused 0 | spool x_s [V]   |
//! | `StateSpace`   | [M6]     | x1       | x2       | x3        | unused 0 | spool x_s [V]   |
//!
//! `StateSpace` is the paper preset's form: states in the unit of length `1/length_scale` m
//! (mm with `length_scale = 1000`), constant g = sqrt(Ps/2).
//! The spool state is used only when `tau_v > 0` (first-order spool lag, model.md 1.2);
//! with `tau_v = 0` its derivative is 0 and the (saturated) command acts directly.
//! `length_scale` applies to `StateSpace` only; TwoChamber and Lumped are always SI.
//!
//! The equations, with the derivation of the scaled state-space form, are documented in
//! [`dynamics`]; the valve laws [M2], [M3] (and the generalisation of [M3] to Pr != 0) in
//! [`valve`].
//!
//! Units of the outputs: `x`, `v`, `a` in state units (SI except StateSpace), pressures
//! always in Pa, flows always in m3/s.

pub mod dynamics;
pub mod valve;

pub use dynamics::PlantCoeffs;

use crate::model::{require, require_all, ModelError, ModelWarning};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Plant state, layout in the module documentation.
pub type PlantState = SVector<f64, 5>;

/// Which set of pressure equations the plant uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PlantVariant {
    /// Two chamber pressures [M5] with the four-edge valve [M2] (physical default).
    TwoChamber,
    /// Lumped load pressure [M4] with the load-flow valve [M3] (the paper's model (2)).
    Lumped,
    /// The third-order state-space form [M6] (paper preset).
    StateSpace,
}

/// Physical parameters of the plant (model.md section 1). SI units unless noted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    pub variant: PlantVariant,
    /// Load mass m [kg].
    pub m: f64,
    /// Piston area A [m2].
    pub area: f64,
    /// Viscous friction coefficient b [N s/m] (the paper's rho).
    pub b: f64,
    /// Effective bulk modulus Bv [Pa].
    pub bv: f64,
    /// Supply pressure Ps [Pa].
    pub ps: f64,
    /// Return (tank) pressure Pr [Pa].
    pub pr: f64,
    /// Dead volume of chamber 1 at x = 0, V01 [m3] (Lumped/StateSpace: V_I1; Ve = V01 + V02).
    pub v01: f64,
    /// Dead volume of chamber 2 at x = 0, V02 [m3].
    pub v02: f64,
    /// Internal leakage coefficient Cm [m5/(N s)].
    pub cm: f64,
    /// Valve flow gain Kf = kf ks [m3/(s V sqrt(Pa))].
    pub kf: f64,
    /// Command saturation |u| <= u_max [V]; `f64::INFINITY` = none.
    pub u_max: f64,
    /// Spool time constant tau_v [s]; 0 = static spool (the paper's).
    pub tau_v: f64,
    /// Half stroke [m]: |x| must stay below it; it must keep V1, V2 > 0 (validated).
    pub stroke: f64,
    /// StateSpace only: states are in units of 1/length_scale m (1000 = mm); multiplies the
    /// w and u terms of [M6]. 1 for SI.
    pub length_scale: f64,
}

/// Inputs of the plant, held over a solver step.
/// (`T`: [`crate::dual::Real`], f64 or dual numbers for derivatives.)
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantInputs<T = f64> {
    /// Valve command u [V] (before saturation).
    pub u: T,
    /// External load force d [N] ([M1]).
    pub d: T,
    /// Time derivative of the load force d' [N/s] (StateSpace f2 only; 0 otherwise).
    pub d_dot: T,
    /// Flow modelling error w [m3/s] ([M4], [M5]).
    pub w: T,
}

/// Algebraic outputs computed from a state and the inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantOutputs<T = f64> {
    /// Position x [m] (StateSpace: state units).
    pub x: T,
    /// Velocity v [m/s] (StateSpace: state units).
    pub v: T,
    /// Acceleration a = (A PL - b v - d)/m [m/s2] ([M1]; StateSpace: x3, state units).
    pub a: T,
    /// Chamber pressures [Pa]. Lumped/StateSpace: P1 = (Ps + Pr + PL)/2, P2 = (Ps + Pr - PL)/2,
    /// the symmetry assumption behind [M3] (see [`valve::load_flow`]).
    pub p1: T,
    pub p2: T,
    /// Load pressure PL = P1 - P2 [Pa] (StateSpace: PL = (m x3 + b x2 + λ d)/(λ A), [M1]).
    pub pl: T,
    /// Valve flows Q1 into chamber 1, Q2 out of chamber 2 [m3/s] ([M2]; Lumped: both the
    /// load flow Q of [M3]; StateSpace: Q = Kf u g with the constant g).
    pub q1: T,
    pub q2: T,
}

/// Edge-trigger memory for warnings, so a condition is reported once when it starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct WarningLatch {
    pub pressure: bool,
    pub volume: bool,
}

/// A chamber volume below this fraction of its dead volume raises a warning.
pub const VOLUME_WARNING_FRACTION: f64 = 0.05;

impl PlantParams {
    /// Checks every parameter (model.md 1): m, A, Bv, V01, V02 > 0; Ps > Pr >= 0; Kf, Cm,
    /// b >= 0; u_max > 0 (may be +inf); tau_v >= 0; length_scale > 0; stroke > 0 (+inf only for
    /// Lumped/StateSpace) and, for TwoChamber, A stroke < V01 and A stroke < V02 so that V1, V2
    /// stay positive over the stroke; everything else finite; NaN is always an error.
    /// The error names the parameter by its FMI variable name (`load.m`, `cylinder.A`, ...:
    /// one name per parameter) and gives its value.
    pub fn validate(&self) -> Result<(), ModelError> {
        let pos = |v: f64| v > 0.0 && v.is_finite();
        let nonneg = |v: f64| v >= 0.0 && v.is_finite();
        require(pos(self.m), "load.m", self.m, "0 < m < inf")?;
        require(pos(self.area), "cylinder.A", self.area, "0 < A < inf")?;
        require(nonneg(self.b), "load.b", self.b, "0 <= b < inf")?;
        require(pos(self.bv), "oil.Bv", self.bv, "0 < Bv < inf")?;
        require(nonneg(self.pr), "supply.Pr", self.pr, "0 <= Pr < inf")?;
        require(self.ps.is_finite(), "supply.Ps", self.ps, "Pr < Ps < inf")?;
        require_all(
            self.ps > self.pr,
            &["supply.Pr", "supply.Ps"],
            [self.pr, self.ps],
            "Pr < Ps",
        )?;
        require(pos(self.v01), "cylinder.V01", self.v01, "0 < V01 < inf")?;
        require(pos(self.v02), "cylinder.V02", self.v02, "0 < V02 < inf")?;
        require(nonneg(self.cm), "cylinder.Cm", self.cm, "0 <= Cm < inf")?;
        require(nonneg(self.kf), "valve.Kf", self.kf, "0 <= Kf < inf")?;
        require(
            self.u_max > 0.0,
            "valve.u_max",
            self.u_max,
            "u_max > 0 (+inf: none)",
        )?;
        require(
            nonneg(self.tau_v),
            "valve.tau",
            self.tau_v,
            "0 <= tau_v < inf",
        )?;
        require(
            pos(self.length_scale),
            "length_scale",
            self.length_scale,
            "0 < length_scale < inf",
        )?;
        match self.variant {
            PlantVariant::TwoChamber => {
                require(
                    pos(self.stroke),
                    "cylinder.stroke",
                    self.stroke,
                    "0 < stroke < inf (two-chamber model)",
                )?;
                require_all(
                    self.v01 - self.area * self.stroke > 0.0,
                    &["cylinder.A", "cylinder.stroke", "cylinder.V01"],
                    [self.area, self.stroke, self.v01],
                    "A stroke < V01 (chamber 1 volume V1 = V01 + A x > 0 for |x| <= stroke, [M5])",
                )?;
                require_all(
                    self.v02 - self.area * self.stroke > 0.0,
                    &["cylinder.A", "cylinder.stroke", "cylinder.V02"],
                    [self.area, self.stroke, self.v02],
                    "A stroke < V02 (chamber 2 volume V2 = V02 - A x > 0 for |x| <= stroke, [M5])",
                )?;
            }
            PlantVariant::Lumped | PlantVariant::StateSpace => {
                require(
                    self.stroke > 0.0,
                    "cylinder.stroke",
                    self.stroke,
                    "stroke > 0 (+inf: none)",
                )?;
            }
        }
        Ok(())
    }

    /// The derived constants the right-hand side uses (build once per parameter change in
    /// hot loops).
    #[inline]
    pub fn coeffs(&self) -> PlantCoeffs {
        PlantCoeffs::new(self)
    }

    /// Initial state from position, velocity (state units) and chamber pressures [Pa]:
    /// TwoChamber (x0, v0, p1, p2); Lumped PL = p1 - p2; StateSpace x3 from [M1] with d = 0 in
    /// state units, X3 = (λ A (p1 - p2) - b v0)/m. The spool starts closed (x_s = 0).
    pub fn initial_state(&self, x0: f64, v0: f64, p1: f64, p2: f64) -> PlantState {
        match self.variant {
            PlantVariant::TwoChamber => PlantState::new(x0, v0, p1, p2, 0.0),
            PlantVariant::Lumped => PlantState::new(x0, v0, p1 - p2, 0.0, 0.0),
            PlantVariant::StateSpace => {
                let x3 = (self.length_scale * self.area * (p1 - p2) - self.b * v0) / self.m;
                PlantState::new(x0, v0, x3, 0.0, 0.0)
            }
        }
    }

    /// Right-hand side dx = f(t, x, inputs) ([M1]-[M6], equations in [`dynamics`]). Errors:
    /// chamber volume <= 0 (StrokeLimit, TwoChamber), non-finite derivative (NonFinite).
    /// No allocation, no panic. Builds [`PlantCoeffs`] on every call; hot loops should use
    /// [`PlantParams::coeffs`] once and [`PlantCoeffs::rhs`].
    #[inline]
    pub fn rhs(
        &self,
        t: f64,
        x: &PlantState,
        inp: &PlantInputs,
        dx: &mut PlantState,
    ) -> Result<(), ModelError> {
        self.coeffs().rhs(t, x, inp, dx)
    }

    /// Outputs at a state (flows with the current inputs' opening: the saturated command, or
    /// the spool state with a spool lag). Pressures in Pa and flows in m3/s for every
    /// variant; StateSpace: PL = (m x3 + b x2 + λ d)/(λ A) ([M1] with the input d).
    pub fn outputs(&self, x: &PlantState, inp: &PlantInputs) -> PlantOutputs {
        self.coeffs().outputs(x, inp)
    }

    /// What the controller measures: x1 = x, x2 = v, x3 = (A PL - b v)/m (pressure sensors,
    /// no knowledge of d; StateSpace: the state x3), PL (Pa). StateSpace: PL =
    /// (m x3 + b x2)/(λ A), exact for d = 0 (the paper preset).
    pub fn measure(&self, x: &PlantState) -> crate::signals::Measurement {
        self.coeffs().measure(x)
    }

    /// The [M6] functions (f1, λ f2, λ f3) at a state, in state units (see
    /// [`PlantCoeffs::state_space_f`]); for comparing network estimates with the truth.
    pub fn state_space_f(&self, x: &PlantState, inp: &PlantInputs) -> [f64; 3] {
        self.coeffs().state_space_f(x, inp)
    }

    /// Edge-triggered validity check after a step: a pressure leaving [Pr, Ps] (model.md
    /// 1.3) or a chamber volume V1 = V01 + A x, V2 = V02 - A x below 5 % of its dead volume
    /// gives one warning when the condition starts; the latch re-arms when it ends. If both
    /// start together the pressure warning comes first and the volume warning on the next
    /// call. Lumped: P1, P2 = (Ps + Pr +- PL)/2. StateSpace: only the volumes are checked
    /// (its constant g makes the pressures no part of the model, model.md 4.1).
    #[inline]
    pub fn check_state(
        &self,
        t: f64,
        x: &PlantState,
        latch: &mut WarningLatch,
    ) -> Option<ModelWarning> {
        if self.check_state_usual(x, latch) {
            return None;
        }
        self.check_state_raised(t, x, latch)
    }

    /// The usual case of [`PlantParams::check_state`]: true (both latches re-armed, no
    /// warning) when no condition holds; false (nothing changed) when the full check must
    /// run.
    #[inline(always)]
    fn check_state_usual(&self, x: &PlantState, latch: &mut WarningLatch) -> bool {
        // the usual case first, without branches: no condition holds (the pressures inside
        // [Pr, Ps], NaN counting as inside as below, the volumes above their thresholds), so
        // both latches re-arm and there is no warning
        let (lo, hi) = (self.pr, self.ps);
        let outside = |p: f64| (p < lo) | (p > hi);
        let pressure = match self.variant {
            PlantVariant::TwoChamber => outside(x[2]) | outside(x[3]),
            PlantVariant::Lumped => {
                let mean = 0.5 * (self.ps + self.pr);
                outside(mean + 0.5 * x[2]) | outside(mean - 0.5 * x[2])
            }
            PlantVariant::StateSpace => false,
        };
        let pos = match self.variant {
            PlantVariant::StateSpace => x[0] / self.length_scale,
            PlantVariant::TwoChamber | PlantVariant::Lumped => x[0],
        };
        let v1 = self.v01 + self.area * pos;
        let v2 = self.v02 - self.area * pos;
        let volume =
            (v1 < VOLUME_WARNING_FRACTION * self.v01) | (v2 < VOLUME_WARNING_FRACTION * self.v02);
        if !(pressure | volume) {
            latch.pressure = false;
            latch.volume = false;
            return true;
        }
        false
    }

    /// [`PlantParams::check_state`] as a step's result: `Ok(None)` is written directly in
    /// the usual case (no copy of a warning-sized temporary), the same value otherwise.
    #[inline(always)]
    pub(crate) fn check_state_result<E>(
        &self,
        t: f64,
        x: &PlantState,
        latch: &mut WarningLatch,
    ) -> Result<Option<ModelWarning>, E> {
        if self.check_state_usual(x, latch) {
            return Ok(None);
        }
        Ok(self.check_state_raised(t, x, latch))
    }

    /// [`PlantParams::check_state`] when a condition holds.
    #[cold]
    #[inline(never)]
    fn check_state_raised(
        &self,
        t: f64,
        x: &PlantState,
        latch: &mut WarningLatch,
    ) -> Option<ModelWarning> {
        let (lo, hi) = (self.pr, self.ps);
        let pressures = match self.variant {
            PlantVariant::TwoChamber => Some((x[2], x[3])),
            PlantVariant::Lumped => {
                let mean = 0.5 * (self.ps + self.pr);
                Some((mean + 0.5 * x[2], mean - 0.5 * x[2]))
            }
            PlantVariant::StateSpace => None,
        };
        let outside = |p: f64| p < lo || p > hi;
        let pressure = pressures.and_then(|(p1, p2)| {
            if outside(p1) {
                Some(("P1", p1))
            } else if outside(p2) {
                Some(("P2", p2))
            } else {
                None
            }
        });
        let pos = match self.variant {
            PlantVariant::StateSpace => x[0] / self.length_scale,
            PlantVariant::TwoChamber | PlantVariant::Lumped => x[0],
        };
        let v1 = self.v01 + self.area * pos;
        let v2 = self.v02 - self.area * pos;
        let volume = if v1 < VOLUME_WARNING_FRACTION * self.v01 {
            Some((1, v1))
        } else if v2 < VOLUME_WARNING_FRACTION * self.v02 {
            Some((2, v2))
        } else {
            None
        };
        if pressure.is_none() {
            latch.pressure = false;
        }
        if volume.is_none() {
            latch.volume = false;
        }
        if let Some((name, value)) = pressure {
            if !latch.pressure {
                latch.pressure = true;
                return Some(ModelWarning::PressureOutOfRange {
                    t,
                    name,
                    value,
                    lo,
                    hi,
                });
            }
        }
        if let Some((chamber, volume)) = volume {
            if !latch.volume {
                latch.volume = true;
                return Some(ModelWarning::VolumeNearZero { t, chamber, volume });
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    /// The branch-free usual case of `check_state` changes nothing the full check would
    /// not: the same warnings and latches over states inside, outside and at the edges of
    /// every condition, NaN included, for the three variants.
    #[test]
    fn check_state_fast_path_matches_the_full_check() {
        let mut cases = vec![presets::physical().plant, presets::paper().plant];
        let mut lumped = presets::physical().plant;
        lumped.variant = PlantVariant::Lumped;
        cases.push(lumped);
        for p in cases {
            let (ps, pr) = (p.ps, p.pr);
            let stroke = p.v01 / p.area;
            let scale = match p.variant {
                PlantVariant::StateSpace => p.length_scale,
                _ => 1.0,
            };
            let pressures = [pr - 1.0, pr, 0.5 * (ps + pr), ps, ps + 1.0, f64::NAN, -ps];
            let positions = [0.0, 0.9 * stroke, 0.96 * stroke, -0.96 * stroke, f64::NAN];
            for (k, &p1) in pressures.iter().enumerate() {
                for &p2 in &pressures {
                    for &x0 in &positions {
                        for latch0 in [(false, false), (true, false), (false, true), (true, true)] {
                            let x = PlantState::from_column_slice(&[x0 * scale, 0.0, p1, p2, 0.0]);
                            let mut a = WarningLatch {
                                pressure: latch0.0,
                                volume: latch0.1,
                            };
                            let mut b = a;
                            let t = k as f64;
                            assert_eq!(
                                p.check_state(t, &x, &mut a),
                                p.check_state_raised(t, &x, &mut b)
                            );
                            assert_eq!((a.pressure, a.volume), (b.pressure, b.volume));
                        }
                    }
                }
            }
        }
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
    }

    /// The outputs do not read the flow error w (the closed loop's sample leaves it at 0
    /// instead of evaluating sin t): every variant, both command signs, with a spool lag.
    #[test]
    fn outputs_do_not_depend_on_the_flow_error() {
        let mut lag = presets::physical().plant;
        lag.tau_v = 3e-3;
        let lumped = PlantParams {
            variant: PlantVariant::Lumped,
            ..presets::physical().plant
        };
        for p in [
            presets::physical().plant,
            presets::paper().plant,
            lumped,
            lag,
        ] {
            let x = p.initial_state(0.004, -0.02, 4.1e6, 2.6e6)
                + PlantState::new(0.0, 0.0, 0.0, 0.0, 0.3);
            for u in [1.7, -0.4] {
                let a = PlantInputs {
                    u,
                    d: 12.0,
                    d_dot: 0.0,
                    w: 0.0,
                };
                let b = PlantInputs { w: 2.5e-6, ..a };
                assert_eq!(p.outputs(&x, &a), p.outputs(&x, &b), "{:?}", p.variant);
            }
        }
    }

    /// [M5] and [M1] written out term by term, independently of `PlantCoeffs`.
    #[test]
    fn two_chamber_rhs_matches_hand_evaluation() {
        let mut p = presets::physical().plant;
        p.pr = 2e5;
        p.v02 = 6e-5;
        let (x, v, p1, p2) = (0.01, -0.04, 4.1e6, 2.2e6);
        let state = PlantState::new(x, v, p1, p2, 0.0);
        for &u in &[1.5, -2.5] {
            let inp = PlantInputs {
                u,
                d: 37.0,
                d_dot: 0.0,
                w: 3e-7,
            };
            let mut dx = PlantState::zeros();
            p.rhs(0.0, &state, &inp, &mut dx).unwrap();
            let (q1, q2) = if u >= 0.0 {
                (p.kf * u * (p.ps - p1).sqrt(), p.kf * u * (p2 - p.pr).sqrt())
            } else {
                (p.kf * u * (p1 - p.pr).sqrt(), p.kf * u * (p.ps - p2).sqrt())
            };
            let pl = p1 - p2;
            let v1 = p.v01 + p.area * x;
            let v2 = p.v02 - p.area * x;
            let dp1 = p.bv / v1 * (-p.area * v - p.cm * pl + q1 - inp.w / 2.0);
            let dp2 = p.bv / v2 * (p.area * v + p.cm * pl - q2 + inp.w / 2.0);
            let acc = (p.area * pl - p.b * v - inp.d) / p.m;
            assert_eq!(dx[0], v);
            assert!(close(dx[1], acc, 1e-13), "{} vs {acc}", dx[1]);
            assert!(close(dx[2], dp1, 1e-12), "{} vs {dp1}", dx[2]);
            assert!(close(dx[3], dp2, 1e-12), "{} vs {dp2}", dx[3]);
            assert_eq!(dx[4], 0.0);
        }
    }

    /// [M4] with [M3] (Pr != 0 form) written out.
    #[test]
    fn lumped_rhs_matches_hand_evaluation() {
        let mut p = presets::physical().plant;
        p.variant = PlantVariant::Lumped;
        p.pr = 3e5;
        let (v, pl) = (0.02, -1.3e6);
        let state = PlantState::new(0.003, v, pl, 0.0, 0.0);
        for &u in &[0.8, -0.8] {
            let inp = PlantInputs {
                u,
                d: -12.0,
                d_dot: 0.0,
                w: -1e-7,
            };
            let mut dx = PlantState::zeros();
            p.rhs(0.0, &state, &inp, &mut dx).unwrap();
            let sgn = if u >= 0.0 { 1.0 } else { -1.0 };
            let q = p.kf * u * ((p.ps - p.pr - sgn * pl) / 2.0).sqrt();
            let ve = p.v01 + p.v02;
            let dpl = 4.0 * p.bv / ve * (-p.area * v - p.cm * pl - inp.w + q);
            assert!(close(dx[2], dpl, 1e-12), "{} vs {dpl}", dx[2]);
            assert!(close(dx[1], (p.area * pl - p.b * v - inp.d) / p.m, 1e-13));
            assert_eq!((dx[0], dx[3], dx[4]), (v, 0.0, 0.0));
        }
    }

    /// [M6] with the erratum, in SI, then scaled by λ as documented in `dynamics`.
    #[test]
    fn state_space_rhs_matches_hand_evaluation() {
        let base = presets::paper().plant;
        let (m, a, b, bv, cm, kf) = (base.m, base.area, base.b, base.bv, base.cm, base.kf);
        let ve = base.v01 + base.v02;
        let (d, d_dot, w, u) = (3.0, -7.0, 2.5, 1.7);
        let f1 = 4.0 * a * a * bv / (m * ve) - b * b / (m * m);
        let f3 = 4.0 * a * bv * kf / (m * ve);
        let g = (base.ps / 2.0).sqrt();
        // SI states
        let (x2, x3) = (0.02, -0.3);
        let pl = (m * x3 + b * x2 + d) / a;
        let f2 =
            4.0 * a * bv * cm * pl / (m * ve) + 4.0 * a * bv * w / (m * ve) + b * a * pl / (m * m)
                - b / (m * m) * d
                + d_dot / m;
        let dx3_si = -f1 * x2 - f2 + f3 * g * u;
        let inp = PlantInputs { u, d, d_dot, w };
        for &lam in &[1.0, 1000.0] {
            let mut p = base;
            p.length_scale = lam;
            let state = PlantState::new(0.1 * lam, x2 * lam, x3 * lam, 0.0, 0.0);
            let mut dx = PlantState::zeros();
            p.rhs(0.0, &state, &inp, &mut dx).unwrap();
            assert!(
                close(dx[2], lam * dx3_si, 1e-11),
                "λ = {lam}: {} vs {}",
                dx[2],
                lam * dx3_si
            );
            assert_eq!((dx[0], dx[1]), (state[1], state[2]));
            let fs = p.state_space_f(&state, &inp);
            assert!(close(fs[0], f1, 1e-13));
            assert!(close(fs[1], lam * f2, 1e-11));
            assert!(close(fs[2], lam * f3, 1e-13));
            assert!(close(p.outputs(&state, &inp).pl, pl, 1e-12));
            assert!(close(p.coeffs().g_state_space(), g, 1e-15));
        }
    }

    #[test]
    fn spool_lag_uses_the_spool_state_as_opening() {
        let mut p = presets::physical().plant;
        p.tau_v = 0.02;
        let mut state = p.initial_state(0.0, 0.0, 3.5e6, 3.5e6);
        state[4] = 2.0;
        let inp = PlantInputs {
            u: 30.0,
            ..PlantInputs::default()
        };
        let mut dx = PlantState::zeros();
        p.rhs(0.0, &state, &inp, &mut dx).unwrap();
        // tau_v x_s' = sat(u) - x_s with u_max = 10.
        assert!(close(dx[4], (10.0 - 2.0) / 0.02, 1e-14));
        let o = p.outputs(&state, &inp);
        assert!(close(o.q1, p.kf * 2.0 * (p.ps / 2.0).sqrt(), 1e-14));
    }
}
