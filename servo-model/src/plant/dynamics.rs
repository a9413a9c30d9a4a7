//! The plant's equations, evaluated from precomputed constants ([`PlantCoeffs`]).
//!
//! # Equations by variant (x_s the valve opening, see "Valve" below)
//!
//! **TwoChamber** ([M1], [M2], [M5]), SI, state (x, v, P1, P2, x_s):
//! ```text
//! x'  = v
//! v'  = (A PL - b v - d)/m,                    PL = P1 - P2                      [M1]
//! P1' = (Bv/V1) (-A v - Cm PL + Q1 - w/2),     V1 = V01 + A x                    [M5]
//! P2' = (Bv/V2) ( A v + Cm PL - Q2 + w/2),     V2 = V02 - A x                    [M5]
//! (Q1, Q2) from [M2] at the opening x_s (valve::chamber_flows)
//! ```
//! V1 <= 0 or V2 <= 0 is a stroke-limit error. Note: summing [M5] with V1 = V2 = Ve/2 gives
//! (Ve/(4 Bv)) PL' = -A v - Cm PL - w/2 + Q, i.e. the two-chamber model as specified sees
//! half the lumped model's flow error for the same input w.
//!
//! **Lumped** ([M1], [M3], [M4]), SI, state (x, v, PL, 0, x_s):
//! ```text
//! x'  = v
//! v'  = (A PL - b v - d)/m                                                       [M1]
//! PL' = (4 Bv/Ve) (-A v - Cm PL - w + Q),      Ve = V01 + V02                    [M4]
//! Q   = Kf x_s sqrt((Ps - Pr - sgn(x_s) PL)/2)  (zero-drop rule; Pr >= 0, see valve::load_flow) [M3]
//! ```
//!
//! **StateSpace** ([M6]) in the length unit 1/λ m, λ = `length_scale` (λ = 1000: mm).
//! In SI, x1 = x, x2 = x', x3 = x'' = (A PL - b x2 - d)/m and [M6] reads
//! ```text
//! x3' = -f1 x2 - f2 + f3 g u,
//! f1 = 4 A² Bv/(m Ve) - b²/m²,
//! f2 = (4 A Bv Cm/(m Ve) + b A/m²) PL + 4 A Bv w/(m Ve) - (b/m²) d + d'/m,
//! f3 = 4 A Bv Kf/(m Ve),
//! ```
//! (differentiate [M1], x3' = (A PL' - b x3 - d')/m, insert PL' from [M4] and
//! x3 = (A PL - b x2 - d)/m in the -b x3/m term; this gives the erratum's b²/m² and (b/m²) d).
//! With X_i = λ x_i (the state in units of 1/λ m) multiply by λ:
//! ```text
//! X1' = X2,  X2' = X3,
//! X3' = -f1 X2 - F2 + F3 g u,                                                    [M6] scaled
//! F2  = λ f2 = c_PL PLs + λ (4 A Bv/(m Ve)) w - λ (b/m²) d + λ d'/m,
//! F3  = λ f3,   c_PL = 4 A Bv Cm/(m Ve) + b A/m²,
//! PLs = λ PL = (m X3 + b X2 + λ d)/A,
//! ```
//! f1 and c_PL are unchanged: PL is linear in the states, so its terms scale with them
//! (with d = 0, PLs is the paper preset's "PL = (m x3 + b x2)/A" computed from mm states),
//! while the w, d, d' and u terms carry λ (model.md 4.1). d, d' stay in N, N/s and w in m³/s.
//! The physical load pressure is PL = PLs/λ [Pa]. **Decision** (model.md 4.1): g is the
//! constant g = sqrt((Ps - Pr)/2), which is the paper preset's sqrt(Ps/2) at Pr = 0 and the
//! value of [M3]'s g at PL = 0 otherwise. Exactness of the scaling: X(t) = λ x(t) solves the
//! scaled system whenever x(t) solves the SI one (and RK4, being linear in the state
//! increments, keeps that up to rounding).
//!
//! # Valve
//! u_sat = sat(u, u_max) (model.md 1.2, optional). With `tau_v > 0` the opening is the
//! spool state, tau_v x_s' = u_sat - x_s; with `tau_v = 0` the opening is u_sat itself and
//! x_s' = 0 (the paper's static spool).

use super::valve::{chamber_flows_k, root_drop, saturate};
use super::{PlantInputs, PlantOutputs, PlantParams, PlantState, PlantVariant};
use crate::dual::Real;
use crate::model::ModelError;
use crate::signals::Measurement;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Constants derived from [`PlantParams`] once, so that the right-hand side needs no
/// division except by the chamber volumes (TwoChamber) and no square root except the valve
/// edges' (TwoChamber: 2, Lumped: 1, StateSpace: 0). Cheap to build (five divisions, one
/// square root); `Copy`, so a closed loop can keep one next to its parameters.
/// [`PlantParams::rhs`] builds one per call; a hot loop should build it once with
/// [`PlantParams::coeffs`] and call [`PlantCoeffs::rhs`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlantCoeffs {
    variant: PlantVariant,
    area: f64,
    bv: f64,
    cm: f64,
    kf: f64,
    ps: f64,
    pr: f64,
    v01: f64,
    v02: f64,
    u_max: f64,
    /// Ps - Pr.
    dp_supply: f64,
    /// 1/m, A/m, b/m.
    inv_m: f64,
    a_over_m: f64,
    b_over_m: f64,
    /// 4 Bv/Ve ([M4]).
    c_bv_ve: f64,
    /// 1/tau_v, or 0 for a static spool.
    inv_tau: f64,
    spool_lag: bool,
    /// 1/λ, λ the length scale of the state-space form (1 for the SI variants).
    inv_lam: f64,
    /// [M6] scaled: f1, c_PL, λ 4 A Bv/(m Ve), λ b/m², λ/m, F3 = λ f3, F3 g.
    f1: f64,
    c_pl: f64,
    c_w: f64,
    c_d: f64,
    c_dd: f64,
    f3s: f64,
    c_u: f64,
    /// Folded constants of the hot path: Lumped (4 Bv/Ve) Kf/sqrt 2 and (4 Bv/Ve) A;
    /// StateSpace f1 + c_PL b/A, c_PL m/A and c_PL λ/A - λ b/m².
    c_q: f64,
    c_av: f64,
    k_x2: f64,
    k_x3: f64,
    c_dl: f64,
    /// Constant g of the state-space form, sqrt((Ps - Pr)/2).
    g_ss: f64,
    /// PLs = m/A X3 + b/A X2 + λ/A d.
    m_over_a: f64,
    b_over_a: f64,
    lam_over_a: f64,
}

/// The valve quantities of one right-hand-side evaluation (model.md 1.2): the opening,
/// the spool derivative, and the opening times the variant's flow constant (TwoChamber
/// Kf of [M2], Lumped (4 Bv/Ve) Kf/sqrt 2 of [M3]/[M4], StateSpace F3 g of [M6]). With a
/// static spool they depend on the command only ([`PlantCoeffs::held_valve`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Valve<T = f64> {
    opening: T,
    dxs: T,
    k: T,
}

/// Marks the branch that calls it as unlikely: block layout only, no code. The Lumped
/// branch of the right-hand side is marked so (no preset uses it): the hot loop's code for
/// the two-chamber plant is then laid out without jumps around it (physical preset -17
/// instructions per closed-loop step, paper preset +16, measured with callgrind).
#[cold]
#[inline(always)]
fn unlikely_branch() {}

/// Names of the derivatives, for [`ModelError::NonFinite`].
const NAMES_TWO_CHAMBER: [&str; 5] = ["dx/dt", "dv/dt", "dP1/dt", "dP2/dt", "dx_s/dt"];
const NAMES_LUMPED: [&str; 5] = ["dx/dt", "dv/dt", "dPL/dt", "dstate[3]/dt", "dx_s/dt"];
const NAMES_STATE_SPACE: [&str; 5] = ["dx1/dt", "dx2/dt", "dx3/dt", "dstate[3]/dt", "dx_s/dt"];

impl PlantCoeffs {
    /// Derived constants of `p` (no validation; invalid parameters give non-finite values
    /// that [`PlantCoeffs::rhs`] reports, never a panic).
    pub fn new(p: &PlantParams) -> Self {
        let inv_m = 1.0 / p.m;
        let inv_ve = 1.0 / (p.v01 + p.v02);
        let inv_a = 1.0 / p.area;
        let lam = match p.variant {
            PlantVariant::StateSpace => p.length_scale,
            PlantVariant::TwoChamber | PlantVariant::Lumped => 1.0,
        };
        let spool_lag = p.tau_v > 0.0;
        let dp_supply = p.ps - p.pr;
        let g_ss = root_drop(0.5 * dp_supply);
        let c_bv_ve = 4.0 * p.bv * inv_ve;
        // 4 A Bv/(m Ve), shared by f1, f2 and f3 of [M6].
        let k = p.area * c_bv_ve * inv_m;
        let b_over_m = p.b * inv_m;
        let f3s = lam * k * p.kf;
        let f1 = k * p.area - b_over_m * b_over_m;
        let c_pl = k * p.cm + b_over_m * p.area * inv_m;
        let c_d = lam * b_over_m * inv_m;
        PlantCoeffs {
            variant: p.variant,
            area: p.area,
            bv: p.bv,
            cm: p.cm,
            kf: p.kf,
            ps: p.ps,
            pr: p.pr,
            v01: p.v01,
            v02: p.v02,
            u_max: p.u_max,
            dp_supply,
            inv_m,
            a_over_m: p.area * inv_m,
            b_over_m,
            c_bv_ve,
            inv_tau: if spool_lag { 1.0 / p.tau_v } else { 0.0 },
            spool_lag,
            inv_lam: 1.0 / lam,
            f1,
            c_pl,
            c_w: lam * k,
            c_d,
            c_dd: lam * inv_m,
            f3s,
            c_u: f3s * g_ss,
            c_q: c_bv_ve * p.kf * std::f64::consts::FRAC_1_SQRT_2,
            c_av: c_bv_ve * p.area,
            k_x2: f1 + c_pl * p.b * inv_a,
            k_x3: c_pl * p.m * inv_a,
            c_dl: c_pl * lam * inv_a - c_d,
            g_ss,
            m_over_a: p.m * inv_a,
            b_over_a: p.b * inv_a,
            lam_over_a: lam * inv_a,
        }
    }

    /// The valve opening and the spool derivative (model.md 1.2): with a spool lag the
    /// opening is the state x_s and tau_v x_s' = u_sat - x_s; without, the opening is u_sat
    /// and x_s' = 0.
    #[inline]
    fn opening<T: Real>(&self, x: &SVector<T, 5>, u: T) -> (T, T) {
        let u_sat = saturate(u, self.u_max);
        if self.spool_lag {
            (x[4], (u_sat - x[4]) * T::c(self.inv_tau))
        } else {
            (u_sat, T::c(0.0))
        }
    }

    /// The [`Valve`] quantities at state `x` with command `u`.
    #[inline(always)]
    fn valve<T: Real>(&self, x: &SVector<T, 5>, u: T) -> Valve<T> {
        let (opening, dxs) = self.opening(x, u);
        let k = match self.variant {
            PlantVariant::TwoChamber => T::c(self.kf) * opening, // [M2] Kf u
            PlantVariant::Lumped => T::c(self.c_q) * opening, // [M4] with [M3]: (4 Bv/Ve) (Kf/sqrt 2) u
            PlantVariant::StateSpace => T::c(self.c_u) * opening, // [M6] scaled: F3 g u
        };
        Valve { opening, dxs, k }
    }

    /// The valve quantities of a command held over a step (model.md 3.3), or None with a
    /// spool lag (the opening is then a state and changes within the step).
    #[inline(always)]
    pub(crate) fn held_valve(&self, u: f64) -> Option<Valve> {
        if self.spool_lag {
            None
        } else {
            Some(self.valve(&PlantState::zeros(), u))
        }
    }

    /// [`PlantCoeffs::rhs`] without the finiteness test of the derivative (the stroke limit
    /// is still checked), with the valve quantities given (`held`: from
    /// [`PlantCoeffs::held_valve`] for `inp.u`; None: from the state and `inp.u`). For a
    /// caller that tests what the derivatives flow into (the closed loop's fused RK4 step
    /// tests the new state, which is non-finite whenever a stage derivative is, and
    /// otherwise redoes the step with [`PlantCoeffs::rhs`]).
    #[inline(always)]
    pub(crate) fn rhs_held_unchecked_finite(
        &self,
        t: f64,
        x: &PlantState,
        held: Option<Valve>,
        inp: &PlantInputs,
        dx: &mut PlantState,
    ) -> Result<(), ModelError> {
        self.rhs_held_measured(t, x, held, inp, dx).map(|_| ())
    }

    /// [`PlantCoeffs::rhs_held_unchecked_finite`] that also returns the measurement of `x`
    /// (the values of [`PlantCoeffs::measure`], formed in the variant's branch of the
    /// right-hand side) with its PL finite where that is not implied: StateSpace derives
    /// PL from the states and tests it (`Err` otherwise); for TwoChamber and Lumped PL is
    /// the state P1 - P2 or PL and enters v' ([M1]) with a constant factor, so a non-finite
    /// PL makes the derivative, hence the caller's new state, non-finite.
    #[inline(always)]
    pub(crate) fn rhs_held_measured(
        &self,
        t: f64,
        x: &PlantState,
        held: Option<Valve>,
        inp: &PlantInputs,
        dx: &mut PlantState,
    ) -> Result<Measurement, ModelError> {
        let v = match held {
            Some(v) => v,
            None => self.valve(x, inp.u),
        };
        let mut m = Measurement::default();
        self.rhs_core::<f64, false>(t, x, &v, inp, dx, &mut m)?;
        Ok(m)
    }

    /// λ PL of the state-space form: PLs = (m X3 + b X2 + λ d)/A ([M1] solved for PL).
    #[inline]
    fn pl_scaled<T: Real>(&self, x2: T, x3: T, d: T) -> T {
        T::c(self.m_over_a) * x3 + T::c(self.b_over_a) * x2 + T::c(self.lam_over_a) * d
    }

    /// Right-hand side dx = f(t, x, inputs) of the module documentation's equations.
    /// Errors: V1 or V2 <= 0 (TwoChamber, [`ModelError::StrokeLimit`]); a non-finite
    /// derivative ([`ModelError::NonFinite`], named). No allocation, no panic.
    /// Generic over [`Real`]: with dual numbers it gives the exact directional derivative
    /// of dx along the tangents of `x` and `inp` (the same equations, the same branches).
    #[inline(always)]
    pub fn rhs<T: Real>(
        &self,
        t: f64,
        x: &SVector<T, 5>,
        inp: &PlantInputs<T>,
        dx: &mut SVector<T, 5>,
    ) -> Result<(), ModelError> {
        let v = self.valve(x, inp.u);
        self.rhs_core::<T, true>(t, x, &v, inp, dx, &mut Measurement::default())
    }

    #[inline(always)]
    fn rhs_core<T: Real, const FINITE: bool>(
        &self,
        t: f64,
        x: &SVector<T, 5>,
        v: &Valve<T>,
        inp: &PlantInputs<T>,
        dx: &mut SVector<T, 5>,
        meas: &mut Measurement<T>,
    ) -> Result<(), ModelError> {
        let Valve { opening, dxs, k } = *v;
        let c = T::c;
        let names = match self.variant {
            PlantVariant::TwoChamber => {
                let (pos, vel, p1, p2) = (x[0], x[1], x[2], x[3]);
                // [M5]: chamber volumes; both must stay positive (stroke limit).
                let v1 = c(self.v01) + c(self.area) * pos;
                let v2 = c(self.v02) - c(self.area) * pos;
                if v1.v() <= 0.0 {
                    return Err(ModelError::StrokeLimit {
                        t,
                        chamber: 1,
                        volume: v1.v(),
                    });
                }
                if v2.v() <= 0.0 {
                    return Err(ModelError::StrokeLimit {
                        t,
                        chamber: 2,
                        volume: v2.v(),
                    });
                }
                let pl = p1 - p2;
                // [M2]
                let (q1, q2) = chamber_flows_k(k, opening, p1, p2, self.ps, self.pr);
                // [M5]. Two independent divisions have a shorter dependency chain than
                // one division by V1 V2 followed by two products.
                let shared = c(self.area) * vel + c(self.cm) * pl + c(0.5) * inp.w;
                dx[0] = vel;
                // [M1]
                dx[1] = c(self.a_over_m) * pl - (c(self.b_over_m) * vel + c(self.inv_m) * inp.d);
                dx[2] = c(self.bv) / v1 * (q1 - shared);
                dx[3] = c(self.bv) / v2 * (shared - q2);
                if !FINITE {
                    *meas = self.measurement_si(x, pl); // measure's values
                }
                &NAMES_TWO_CHAMBER
            }
            PlantVariant::Lumped => {
                unlikely_branch(); // (block layout, see the function)
                let (vel, pl) = (x[1], x[2]);
                // [M4] with [M3]: (4 Bv/Ve) Q = (4 Bv/Ve) (Kf/sqrt 2) u sqrt(Ps - Pr - sgn(u) PL)
                // (the same value as valve::load_flow, arranged so that the square root is
                // the only long operation on the state's path).
                let s_pl = if opening.v() >= 0.0 { pl } else { -pl };
                let flow = k * root_drop(c(self.dp_supply) - s_pl); // k = c_q opening
                let losses = c(self.c_av) * vel + c(self.c_bv_ve) * (c(self.cm) * pl + inp.w);
                dx[0] = vel;
                // [M1]
                dx[1] = c(self.a_over_m) * pl - (c(self.b_over_m) * vel + c(self.inv_m) * inp.d);
                dx[2] = flow - losses;
                dx[3] = c(0.0);
                if !FINITE {
                    *meas = self.measurement_si(x, pl); // measure's values
                }
                &NAMES_LUMPED
            }
            PlantVariant::StateSpace => {
                let (x2, x3) = (x[1], x[2]);
                // [M6] scaled (module documentation), g constant, with PLs expanded:
                // X3' = -(f1 + c_PL b/A) X2 - (c_PL m/A) X3
                //       - λ (4 Bv Cm/(m Ve)) d - c_w w - λ d'/m + F3 g u,
                // where λ 4 Bv Cm/(m Ve) = c_PL λ/A - λ b/m² collects the d terms of F2.
                let inputs = k // k = c_u opening (F3 g u)
                    - (c(self.c_dl) * inp.d + c(self.c_w) * inp.w + c(self.c_dd) * inp.d_dot);
                dx[0] = x2;
                dx[1] = x3;
                dx[2] = inputs - (c(self.k_x2) * x2 + c(self.k_x3) * x3);
                dx[3] = c(0.0);
                if !FINITE {
                    let m = self.measurement_ss(x); // measure's values
                    if m.pl.v() * 0.0 != 0.0 {
                        // PL from the states, not finite (model.md 5)
                        return Err(ModelError::NonFinite {
                            t,
                            name: "PL",
                            value: m.pl.v(),
                        });
                    }
                    *meas = m;
                }
                &NAMES_STATE_SPACE
            }
        };
        dx[4] = dxs;
        // One test on the sum in the common case; find the culprit only if it fails (the
        // sum of finite values can overflow, hence the fall-through).
        if FINITE && !(dx[0] + dx[1] + dx[2] + dx[3] + dx[4]).v().is_finite() {
            for (i, name) in names.iter().enumerate() {
                if !dx[i].v().is_finite() {
                    return Err(ModelError::NonFinite {
                        t,
                        name,
                        value: dx[i].v(),
                    });
                }
            }
        }
        Ok(())
    }

    /// F2 = λ f2 of [M6] scaled, at state-space states (X2, X3).
    #[inline]
    fn f2_scaled(&self, x2: f64, x3: f64, inp: &PlantInputs) -> f64 {
        let pls = self.pl_scaled(x2, x3, inp.d);
        self.c_pl * pls + self.c_w * inp.w - self.c_d * inp.d + self.c_dd * inp.d_dot
    }

    /// The [M6] functions (f1, F2 = λ f2, F3 = λ f3) at state `x`, in the variant's state
    /// units, so that x3' = -f1 x2 - F2 + F3 g u. For TwoChamber and Lumped (SI, λ = 1) they
    /// are evaluated at X2 = v, X3 = (A PL - b v - d)/m with the state's PL and
    /// Ve = V01 + V02 (for TwoChamber this is the lumped approximation).
    pub fn state_space_f(&self, x: &PlantState, inp: &PlantInputs) -> [f64; 3] {
        let (x2, x3) = match self.variant {
            PlantVariant::StateSpace => (x[1], x[2]),
            PlantVariant::TwoChamber | PlantVariant::Lumped => {
                let pl = self.load_pressure_si(x);
                (
                    x[1],
                    self.a_over_m * pl - self.b_over_m * x[1] - self.inv_m * inp.d,
                )
            }
        };
        [self.f1, self.f2_scaled(x2, x3, inp), self.f3s]
    }

    /// The constant g of the state-space form, sqrt((Ps - Pr)/2).
    pub fn g_state_space(&self) -> f64 {
        self.g_ss
    }

    /// PL [Pa] of an SI state (TwoChamber: P1 - P2; Lumped: the state).
    #[inline]
    fn load_pressure_si<T: Real>(&self, x: &SVector<T, 5>) -> T {
        match self.variant {
            PlantVariant::TwoChamber => x[2] - x[3],
            PlantVariant::Lumped | PlantVariant::StateSpace => x[2],
        }
    }

    /// Outputs at a state; see [`PlantParams::outputs`].
    /// Generic over [`Real`] (exact directional derivatives with dual numbers).
    pub fn outputs<T: Real>(&self, x: &SVector<T, 5>, inp: &PlantInputs<T>) -> PlantOutputs<T> {
        let c = T::c;
        let (opening, _) = self.opening(x, inp.u);
        let mean = c(0.5 * (self.ps + self.pr));
        match self.variant {
            PlantVariant::TwoChamber => {
                let (p1, p2) = (x[2], x[3]);
                let pl = p1 - p2;
                let (q1, q2) =
                    chamber_flows_k(c(self.kf) * opening, opening, p1, p2, self.ps, self.pr);
                PlantOutputs {
                    x: x[0],
                    v: x[1],
                    a: c(self.a_over_m) * pl - c(self.b_over_m) * x[1] - c(self.inv_m) * inp.d,
                    p1,
                    p2,
                    pl,
                    q1,
                    q2,
                }
            }
            PlantVariant::Lumped => {
                let pl = x[2];
                // valve::load_flow [M3]
                let s_pl = if opening.v() >= 0.0 { pl } else { -pl };
                let q = c(self.kf) * opening * root_drop(c(0.5) * (c(self.dp_supply) - s_pl));
                PlantOutputs {
                    x: x[0],
                    v: x[1],
                    a: c(self.a_over_m) * pl - c(self.b_over_m) * x[1] - c(self.inv_m) * inp.d,
                    p1: mean + c(0.5) * pl,
                    p2: mean - c(0.5) * pl,
                    pl,
                    q1: q,
                    q2: q,
                }
            }
            PlantVariant::StateSpace => {
                let pl = self.pl_scaled(x[1], x[2], inp.d) * c(self.inv_lam);
                let q = c(self.kf) * opening * c(self.g_ss);
                PlantOutputs {
                    x: x[0],
                    v: x[1],
                    a: x[2],
                    p1: mean + c(0.5) * pl,
                    p2: mean - c(0.5) * pl,
                    pl,
                    q1: q,
                    q2: q,
                }
            }
        }
    }

    /// Measurement; see [`PlantParams::measure`].
    #[inline(always)]
    pub fn measure<T: Real>(&self, x: &SVector<T, 5>) -> Measurement<T> {
        match self.variant {
            PlantVariant::TwoChamber | PlantVariant::Lumped => {
                self.measurement_si(x, self.load_pressure_si(x))
            }
            PlantVariant::StateSpace => self.measurement_ss(x),
        }
    }

    /// The measurement of an SI state with load pressure `pl`: x3 = (A PL - b v)/m ([M1]
    /// without the load).
    #[inline(always)]
    fn measurement_si<T: Real>(&self, x: &SVector<T, 5>, pl: T) -> Measurement<T> {
        let c = T::c;
        Measurement {
            x1: x[0],
            x2: x[1],
            x3: c(self.a_over_m) * pl - c(self.b_over_m) * x[1],
            pl,
        }
    }

    /// The measurement of a state-space state: PL = PLs/λ with d = 0.
    #[inline(always)]
    fn measurement_ss<T: Real>(&self, x: &SVector<T, 5>) -> Measurement<T> {
        let c = T::c;
        Measurement {
            x1: x[0],
            x2: x[1],
            x3: x[2],
            pl: self.pl_scaled(x[1], x[2], c(0.0)) * c(self.inv_lam),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    /// The right-hand side with the held command's valve quantities is `rhs`, bit for bit:
    /// every variant, both command signs, saturation, with and without a spool lag.
    #[test]
    fn held_valve_rhs_matches_rhs() {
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
            let k = p.coeffs();
            assert_eq!(k.held_valve(1.0).is_none(), p.tau_v > 0.0);
            let x = p.initial_state(0.004, -0.02, 4.1e6, 2.6e6)
                + PlantState::new(0.0, 0.0, 0.0, 0.0, 0.3);
            for u in [1.7, -0.4, 0.0, 25.0, -25.0] {
                let inp = PlantInputs {
                    u,
                    d: 12.0,
                    d_dot: 0.5,
                    w: 2.5e-7,
                };
                let (mut a, mut b) = (PlantState::zeros(), PlantState::zeros());
                k.rhs(0.1, &x, &inp, &mut a).unwrap();
                k.rhs_held_unchecked_finite(0.1, &x, k.held_valve(u), &inp, &mut b)
                    .unwrap();
                assert_eq!(
                    a.map(f64::to_bits),
                    b.map(f64::to_bits),
                    "{:?} u {u}",
                    p.variant
                );
                // with the measurement: the same derivative, measure's values
                let mut c = PlantState::zeros();
                let m = k
                    .rhs_held_measured(0.1, &x, k.held_valve(u), &inp, &mut c)
                    .unwrap();
                assert_eq!(a.map(f64::to_bits), c.map(f64::to_bits));
                assert_eq!(format!("{m:?}"), format!("{:?}", k.measure(&x)));
            }
        }
    }
}
