//! The time-only signals of a step (phases, w(t), reference, constraints) and their
//! two-slot memo ([`super::ClosedLoop`]'s RK4 asks for t, t + h/2 twice and t + h).

use crate::controller::{Constraints, PhaseStep, Phases, Reference};

use crate::presets::Preset;
use serde::{Deserialize, Serialize};

/// Time-dependent signals at one instant: the phases, the flow error w(t), and (once
/// `full`) the reference and constraints computed from the phases.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub(super) struct TimeSample {
    pub(super) t: f64,
    pub(super) ph: Phases,
    /// Valid when `full` (functions of `ph` alone: the fused step, which needs only their
    /// parts, leaves them out).
    pub(super) r: Reference,
    pub(super) c: Constraints,
    pub(super) w: f64,
    /// `r` and `c` belong to `ph` (not serialised: a restored sample computes them again,
    /// with the same values).
    #[serde(skip)]
    pub(super) full: bool,
}

impl TimeSample {
    /// The phases and w(t) at t (r and c not yet).
    #[inline(always)]
    pub(super) fn set(&mut self, t: f64, ph: Phases, p: &Preset) {
        self.t = t;
        self.ph = ph;
        self.w = p.w_amp * (ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2)
        self.full = false;
    }

    /// [`TimeSample::set`] with the phases at t computed in place (no copy through a
    /// temporary).
    #[inline(always)]
    pub(super) fn set_at(&mut self, t: f64, p: &Preset) {
        self.ph = p.controller.phases(t);
        self.t = t;
        self.w = p.w_amp * (self.ph.s1 + 2.0); // model.md 4.1/4.2: w(t) = w_amp (sin t + 2)
        self.full = false;
    }

    /// The reference and constraints from the phases, if not yet computed.
    #[inline]
    pub(super) fn fill(&mut self, p: &Preset) {
        if !self.full {
            self.fill_from_phases(p);
        }
    }

    #[inline(never)]
    pub(super) fn fill_from_phases(&mut self, p: &Preset) {
        let ph = self.ph;
        self.r = p.controller.reference_from(&ph);
        p.controller.constraints_into(&ph, &mut self.c); // in place: no 312-byte copy
        self.full = true;
    }
}

/// A two-slot memo of [`TimeSample`]s: RK4 asks for t, t + h/2 (twice) and t + h, and the
/// next step starts where this one ended, so two slots remove most transcendental calls.
/// The midpoint t + h/2 is computed from the phases at t advanced by h/2 (angle addition),
/// so that a step needs new transcendental calls only at t + h (and the atan of [M7]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub(super) struct TimeCache {
    pub(super) slots: [TimeSample; 2],
    pub(super) valid: [bool; 2],
    pub(super) next: usize,
    /// The phases of the half step h/2 (rebuilt when h changes).
    #[serde(skip)]
    pub(super) half: Option<PhaseStep>,
}

impl TimeCache {
    /// The slot holding t, if any: RK4's last stage t + h and the step's end t0 + (k+1) h
    /// differ by an ulp or so: treat them as one instant (1e-15 relative is far below any
    /// effect on the loop).
    #[inline(always)]
    pub(super) fn find(&self, t: f64) -> Option<usize> {
        let tol = 4.0 * f64::EPSILON * t.abs().max(1.0);
        let hit = |k: usize| self.valid[k] & ((self.slots[k].t - t).abs() <= tol);
        if hit(0) {
            Some(0)
        } else if hit(1) {
            Some(1)
        } else {
            None
        }
    }

    /// Inserts the phases at t (and w(t)) into the older slot and returns its index.
    #[inline]
    pub(super) fn insert(&mut self, t: f64, ph: Phases, p: &Preset) -> usize {
        let k = self.take_slot();
        self.slots[k].set(t, ph, p);
        k
    }

    /// [`TimeCache::insert`] of the phases at t, computed in the slot.
    #[inline(always)]
    pub(super) fn insert_at(&mut self, t: f64, p: &Preset) -> usize {
        let k = self.take_slot();
        self.slots[k].set_at(t, p);
        k
    }

    /// The older slot's index, marked valid and the newer one (its sample is set next).
    #[inline(always)]
    pub(super) fn take_slot(&mut self) -> usize {
        // `& 1`: a deserialized state cannot point outside the two slots
        let k = self.next & 1;
        self.valid[k] = true;
        self.next = 1 - k;
        k
    }

    /// The slot of t (found, or made with the phases at t), with its phases and w(t) only.
    #[inline(always)]
    pub(super) fn get_phases(&mut self, t: f64, p: &Preset) -> usize {
        match self.find(t) {
            Some(k) => k,
            None => self.insert_at(t, p),
        }
    }

    /// The full sample in slot `k` (the reference and constraints computed if not yet).
    #[inline]
    pub(super) fn full(&mut self, k: usize, p: &Preset) -> &TimeSample {
        let s = &mut self.slots[k & 1];
        s.fill(p);
        s
    }

    /// The full sample at t.
    #[inline]
    pub(super) fn get(&mut self, t: f64, p: &Preset) -> &TimeSample {
        let k = self.get_phases(t, p);
        self.full(k, p)
    }

    /// Inserts the sample at the midpoint `t0 + half` of a step from `t0` and returns its
    /// slot: from the phases at t0 (which the step's first stage has just looked up)
    /// advanced by `half`, whatever the cache holds near t0 + half (the fused step computes
    /// the midpoint so, without a lookup).
    #[inline(always)]
    pub(super) fn insert_mid(&mut self, t0: f64, half: f64, p: &Preset) -> usize {
        let t = t0 + half;
        let ph = match self.find(t0) {
            Some(k) => {
                let st = self.half_step(half, p);
                self.slots[k].ph.advanced(&st)
            }
            None => p.controller.phases(t),
        };
        self.insert(t, ph, p)
    }

    /// The phases of the half step `half` (kept while `half` stays the same).
    #[inline(always)]
    pub(super) fn half_step(&mut self, half: f64, p: &Preset) -> PhaseStep {
        match self.half {
            Some(st) if st.dt == half => st,
            _ => {
                let st = p.controller.phase_step(half);
                self.half = Some(st);
                st
            }
        }
    }
}
