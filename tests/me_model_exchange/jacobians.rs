//! The XML against the binary, exact directional derivatives (ME and CS, in Initialization Mode too) against central differences, operand checks, sized archives.

use super::*;

#[test]
fn the_xml_declares_what_the_binary_does() {
    for &e in archives() {
        let inst = Inst::me(e);
        let d = &inst.desc;
        // every state has a derivative variable, listed once, in state order
        let mut seen = std::collections::HashSet::new();
        for s in &d.me.states {
            assert!(seen.insert(s.derivative_vr));
            assert!(var(d, s.derivative_vr).meta.name.starts_with("der("));
        }
        // inactive states say so
        let inactive =
            d.me.states
                .iter()
                .filter(|s| var(d, s.state_vr).meta.description.contains("derivative 0"))
                .count();
        assert!(inactive > 0, "{}", e.model_identifier);
        assert!(d.me.event_indicators.iter().all(|s| !s.is_empty()));
    }
}

// ===== directional derivatives ===========================================================

impl Inst {
    /// fmi2GetDirectionalDerivative: J seed for the unknowns `unknown`.
    fn directional(&self, unknown: &[u32], known: &[u32], seed: &[f64]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknown.len()];
        // SAFETY: the arrays hold the announced counts.
        let s = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknown.as_ptr(),
                unknown.len(),
                known.as_ptr(),
                known.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }
    fn real_vrs(&self, causality: servo_model::variables::Causality) -> Vec<u32> {
        self.desc
            .variables
            .iter()
            .filter(|v| {
                v.var_type == servo_model::variables::VarType::Real && v.meta.causality == causality
            })
            .map(|v| v.vr)
            .collect()
    }
    /// The unknowns of the ME Jacobian: every state derivative, then every Real output.
    fn me_unknowns(&self) -> Vec<u32> {
        let mut u: Vec<u32> = self
            .desc
            .me
            .states
            .iter()
            .map(|s| s.derivative_vr)
            .collect();
        u.extend(self.real_vrs(servo_model::variables::Causality::Output));
        u
    }
    /// TvblfController alone: moves x_meas, v_meas, a_meas halfway towards z1 = z2 = z3 = 0
    /// (x1 - z1, then alpha1, then alpha2 at the new values).
    fn track_reference(&mut self) {
        for (input, target) in [("x_meas", "z1"), ("v_meas", "alpha1"), ("a_meas", "alpha2")] {
            let (i, o) = (self.vr(input), self.vr(target));
            let now = self.reals(&[i, o]);
            let goal = if target == "z1" {
                now[0] - now[1]
            } else {
                now[1]
            };
            assert_eq!(self.set_real(&[i], &[0.5 * (now[0] + goal)]), OK);
        }
    }
    /// The unknowns' values: derivatives, then the outputs (read after the change).
    fn unknown_values(&self) -> Vec<f64> {
        let mut v = self.derivatives();
        v.extend(self.reals(&self.real_vrs(servo_model::variables::Causality::Output)));
        v
    }
}

/// Compares a Jacobian column with the central difference (f(+h) - f(-h))/2h, whose error
/// is O(h^2) from the third derivative (a relative 1e-5 here, plus 1e-7 of the column's
/// size) and the rounding of f, about eps |f|/h (allowed 8 times).
fn assert_column_matches(
    id: &str,
    what: &str,
    ad: &[f64],
    (fp, fm, h): (&[f64], &[f64], f64),
    names: &[String],
) {
    let fd: Vec<f64> = fp
        .iter()
        .zip(fm)
        .map(|(p, m)| (p - m) / (2.0 * h))
        .collect();
    let scale = fd.iter().chain(ad).fold(0.0_f64, |m, v| m.max(v.abs()));
    for k in 0..ad.len() {
        let (a, f) = (ad[k], fd[k]);
        let rounding = 8.0 * f64::EPSILON * fp[k].abs().max(fm[k].abs()) / h;
        let tol = 1e-5 * f.abs().max(a.abs()) + 1e-7 * scale + rounding;
        assert!(
            (a - f).abs() <= tol,
            "{id}, {what}: d {} = {a:e} (dual numbers) vs {f:e} (central difference), tolerance {tol:e}",
            names[k]
        );
    }
}

/// The perturbation of an input for a central difference: 1e-6 of its size (of its
/// magnitude, or the typical size of its unit where it is near 0).
fn input_step(unit: Option<&str>, v0: f64) -> f64 {
    let typical = match unit {
        Some("Pa") => 1e6,
        Some("m3/s") => 1e-4,
        Some("m") => 1e-2,
        _ => 1.0,
    };
    1e-6 * v0.abs().max(typical)
}

/// The exact Jacobian (fmi2GetDirectionalDerivative, dual numbers) against central
/// differences of fmi2GetDerivatives and fmi2GetReal, at three points along an explicit
/// Euler trajectory of each FMU in Model Exchange: every state derivative and every Real
/// output with respect to each active state and each Real input (one column per call, as
/// a solver asks for them); a combined seed gives the combination of the columns.
#[test]
fn directional_derivatives_match_central_differences_along_a_trajectory() {
    use servo_model::variables::Causality;
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let unknown = inst.me_unknowns();
        let names: Vec<String> = unknown
            .iter()
            .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
            .collect();
        let inputs = inst.real_vrs(Causality::Input);
        let mut t = 0.0;
        for _point in 0..3 {
            // 0.04 s of explicit Euler; the controller alone has no plant: its measurement
            // inputs are moved halfway to where its errors vanish every 1e-3 s, so that it
            // stays inside its barriers
            for _ in 0..40 {
                let (t1, stop) = inst.euler(t, 1e-4, 10);
                assert!(!stop, "{}: {:?}", inst.id(), inst.rec.all().last());
                t = t1;
                if inst.id() == "TvblfController" {
                    inst.track_reference();
                }
            }
            let x = inst.states();
            // the active states: nonzero, or with a nonzero derivative (the inactive slots
            // of the fixed state vector are 0 with derivative 0)
            let d0 = inst.derivatives();
            let active: Vec<usize> = (0..x.len())
                .filter(|&k| x[k] != 0.0 || d0[k] != 0.0)
                .collect();
            assert!(active.len() >= 3, "{}: {active:?}", inst.id());
            for &k in &active {
                let s = &inst.desc.me.states[k];
                let h = 1e-6 * x[k].abs().max(s.nominal);
                let (st, ad) = inst.directional(&unknown, &[s.state_vr], &[1.0]);
                assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
                let mut xp = x.clone();
                xp[k] = x[k] + h;
                assert_eq!(inst.set_states(&xp), OK);
                let fp = inst.unknown_values();
                xp[k] = x[k] - h;
                assert_eq!(inst.set_states(&xp), OK);
                let fm = inst.unknown_values();
                assert_eq!(inst.set_states(&x), OK);
                let what = format!("t = {t:.2} s, column state {k}");
                assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            }
            for &u in &inputs {
                let v0 = inst.reals(&[u])[0];
                let h = input_step(var(&inst.desc, u).meta.unit, v0);
                let (st, ad) = inst.directional(&unknown, &[u], &[1.0]);
                assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
                assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
                let fp = inst.unknown_values();
                assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
                let fm = inst.unknown_values();
                assert_eq!(inst.set_real(&[u], &[v0]), OK);
                let name = var(&inst.desc, u).meta.name;
                let what = format!("t = {t:.2} s, column {name}");
                assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            }
            // linearity: a combined seed gives the combination of the columns
            let ks: Vec<u32> = active
                .iter()
                .take(2)
                .map(|&k| inst.desc.me.states[k].state_vr)
                .collect();
            let (_, a) = inst.directional(&unknown, &ks[..1], &[2.0]);
            let (_, b) = inst.directional(&unknown, &ks[1..2], &[-0.5]);
            let (_, ab) = inst.directional(&unknown, &ks, &[2.0, -0.5]);
            for ((x, y), z) in a.iter().zip(&b).zip(&ab) {
                let tol = 1e-12 * (x.abs() + y.abs());
                assert!((x + y - z).abs() <= tol, "{}: {x} + {y} vs {z}", inst.id());
            }
        }
    }
}

/// Co-Simulation: the Jacobian of the outputs with respect to the inputs at a communication
/// point against central differences of fmi2SetReal/fmi2GetReal (TvblfController feeds
/// its measurements through to u, z, alpha; the plant and the loops have no direct
/// feedthrough: 0, and their outputs do not move with an input either).
#[test]
fn co_simulation_directional_derivatives_are_the_output_jacobian() {
    use servo_model::variables::Causality;
    for &e in archives() {
        let mut inst = Inst::new(e, fmi2CoSimulation);
        inst.init();
        // SAFETY: live instance.
        assert_eq!(
            unsafe { fmi2DoStep(inst.c, 0.0, 0.01, 1) },
            OK,
            "{}",
            inst.id()
        );
        let outputs = inst.real_vrs(Causality::Output);
        let names: Vec<String> = outputs
            .iter()
            .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
            .collect();
        let mut nonzero = 0;
        for &u in &inst.real_vrs(Causality::Input) {
            let v0 = inst.reals(&[u])[0];
            let h = input_step(var(&inst.desc, u).meta.unit, v0);
            let (st, ad) = inst.directional(&outputs, &[u], &[1.0]);
            assert_eq!(st, OK, "{}: {:?}", inst.id(), inst.rec.all().last());
            assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
            let fp = inst.reals(&outputs);
            assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
            let fm = inst.reals(&outputs);
            assert_eq!(inst.set_real(&[u], &[v0]), OK);
            let name = var(&inst.desc, u).meta.name;
            let what = format!("CS, column {name}");
            assert_column_matches(inst.id(), &what, &ad, (&fp, &fm, h), &names);
            nonzero += ad.iter().filter(|v| **v != 0.0).count();
        }
        let feedthrough = inst.id() == "TvblfController";
        assert_eq!(nonzero > 0, feedthrough, "{}", inst.id());
    }
}

/// The value references the operand checks use: an output, a Real parameter, the first
/// state and its derivative.
struct Operands {
    out: u32,
    par: u32,
    state: u32,
    der: u32,
}

fn operands(inst: &Inst) -> Operands {
    use servo_model::variables::{Causality, VarType};
    Operands {
        out: inst.real_vrs(Causality::Output)[0],
        par: inst
            .desc
            .variables
            .iter()
            .find(|v| v.meta.causality == Causality::Parameter && v.var_type == VarType::Real)
            .unwrap()
            .vr,
        state: inst.desc.me.states[0].state_vr,
        der: inst.desc.me.states[0].derivative_vr,
    }
}

/// Unknowns and knowns of the wrong kind, an unknown value reference and a NaN seed are
/// refused naming the function and the operand.
fn bad_operands_are_refused(inst: &mut Inst, ops: &Operands) {
    let Operands {
        out,
        par,
        state,
        der,
    } = *ops;
    // (unknowns, knowns, seeds, what the message must contain)
    type Case<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a str);
    let cases: [Case; 5] = [
        (&[out], &[par], &[1.0], "vKnown_ref[0]"),
        (&[par], &[state], &[1.0], "vUnknown_ref[0]"),
        (
            &[der],
            &[999_999],
            &[1.0],
            "vKnown_ref[0] = 999999 is not a value reference",
        ),
        (&[der], &[state], &[f64::NAN], "dvKnown[0] = NaN"),
        (&[state], &[state], &[1.0], "vUnknown_ref[0]"),
    ];
    for (unknown, known, seed, msg) in cases {
        inst.rec.clear();
        let (st, _) = inst.directional(unknown, known, seed);
        assert_eq!(st, ERROR, "{}: {msg}", inst.id());
        assert!(
            inst.rec.contains("fmi2GetDirectionalDerivative") && inst.rec.contains(msg),
            "{}: {msg}: {:?}",
            inst.id(),
            inst.rec.all()
        );
    }
}

/// NULL arrays with counts > 0: refused, naming the argument (nothing is read or written
/// through them).
fn null_operands_are_refused(inst: &Inst, ops: &Operands) {
    let c = inst.c;
    let mut v = [0.0];
    let one = [1.0];
    // SAFETY: the NULL arrays are announced with counts > 0 on purpose; the others are
    // live and hold one element.
    let nulls = unsafe {
        [
            (
                fmi2GetDirectionalDerivative(
                    c,
                    null(),
                    1,
                    &ops.state,
                    1,
                    one.as_ptr(),
                    v.as_mut_ptr(),
                ),
                "vUnknown_ref",
            ),
            (
                fmi2GetDirectionalDerivative(
                    c,
                    &ops.der,
                    1,
                    null(),
                    1,
                    one.as_ptr(),
                    v.as_mut_ptr(),
                ),
                "vKnown_ref",
            ),
            (
                fmi2GetDirectionalDerivative(c, &ops.der, 1, &ops.state, 1, null(), v.as_mut_ptr()),
                "dvKnown",
            ),
            (
                fmi2GetDirectionalDerivative(
                    c,
                    &ops.der,
                    1,
                    &ops.state,
                    1,
                    one.as_ptr(),
                    null_mut(),
                ),
                "dvUnknown",
            ),
        ]
    };
    for (st, arg) in nulls {
        assert_eq!(st, ERROR, "{}: NULL {arg}", inst.id());
        assert!(
            inst.rec.contains(&format!("argument {arg} is")),
            "{arg}: {:?}",
            inst.rec.all()
        );
    }
}

/// After fmi2Reset and a new initialization the directional derivative works again.
fn directional_derivative_works_after_reset(inst: &mut Inst, ops: &Operands) {
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2Reset(inst.c) }, OK);
    inst.init();
    inst.enter_ctm();
    let (st, v) = inst.directional(&[ops.der], &[ops.state], &[1.0]);
    assert_eq!(st, OK, "{}", inst.id());
    assert!(v[0].is_finite());
}

/// Co-Simulation: a state is not a known.
fn co_simulation_refuses_a_state_as_known(e: &'static ModelEntry, ops: &Operands) {
    let mut cs = Inst::new(e, fmi2CoSimulation);
    cs.init();
    let (st, _) = cs.directional(&[ops.out], &[ops.state], &[1.0]);
    assert_eq!(st, ERROR);
    assert!(
        cs.rec.contains("the states are not knowns"),
        "{:?}",
        cs.rec.all()
    );
}

/// Bad operands of fmi2GetDirectionalDerivative: errors naming the argument, the value
/// reference and the variable; after fmi2Reset the instance works again.
#[test]
fn directional_derivative_operands_are_checked() {
    for &e in archives() {
        let mut inst = Inst::me(e);
        inst.init();
        inst.enter_ctm();
        let ops = operands(&inst);
        bad_operands_are_refused(&mut inst, &ops);
        null_operands_are_refused(&inst, &ops);
        directional_derivative_works_after_reset(&mut inst, &ops);
        co_simulation_refuses_a_state_as_known(e, &ops);
    }
}

// ===== archives sized for a network grid =================================================

/// The default archives of the models with networks list the plant's states and three
/// weights; one built for the 3 x 3 x 1 Gaussian grid lists 27 weights and integrates
/// them; a configuration with more nodes than the archive's state vector holds is refused
/// when initialization ends (and the full-grid FMI 3.0 token still lists every slot).
#[test]
fn sized_archives_list_the_states_of_their_grid() {
    for e in MODELS.iter().filter(|e| e.has_grid()) {
        let plant = if e.model_identifier == "TvblfController" {
            0
        } else {
            5
        };
        let inst = Inst::me(e.sized(servo_model::fmus::DEFAULT_GRID).unwrap());
        assert_eq!(inst.nx(), plant + 3);
        let g = inst.vr("net.grid1");
        // SAFETY: live instance, one value.
        assert_eq!(unsafe { fmi2SetInteger(inst.c, &g, 1, &3) }, OK);
        let b = inst.vr("net.gaussian");
        // SAFETY: live instance, one value.
        assert_eq!(unsafe { fmi2SetBoolean(inst.c, &b, 1, &1) }, OK);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            assert_eq!(fmi2ExitInitializationMode(inst.c), ERROR);
        }
        assert!(
            inst.rec.contains("the networks have 3 nodes")
                && inst.rec.contains("holds 1 per network"),
            "{:?}",
            inst.rec.all()
        );

        let sized = e.sized([3, 3, 1]).unwrap();
        let mut inst = Inst::me(sized);
        assert_eq!(inst.nx(), plant + 27);
        assert_eq!(inst.id(), format!("{}_3x3x1", e.model_identifier));
        inst.init();
        inst.enter_ctm();
        let x0 = inst.states();
        assert_eq!(x0.len(), plant + 27);
        let (t, _) = inst.euler(0.0, 1e-5, 200);
        assert!(t > 0.0);
        let x = inst.states();
        // the Gaussian nodes adapt: more than one weight per network moves
        let moved = (0..27).filter(|&k| x[plant + k] != x0[plant + k]).count();
        assert!(moved > 3, "{}: {moved} weights moved", inst.id());

        let mut full = Inst::me(e);
        full.init();
        let mut x = vec![0.0; plant + 768];
        // SAFETY: room for the values.
        let s = unsafe { fmi2GetContinuousStates(full.c, x.as_mut_ptr(), x.len()) };
        assert_eq!(s, OK, "{:?}", full.rec.all());
    }
}

// ===== Jacobian of the initial unknowns ====================================================

/// In Initialization Mode (FMI 2.0 section 2.1.9) fmi2GetDirectionalDerivative gives the
/// Jacobian of the initial unknowns (the Real outputs; in Model Exchange also the states,
/// whose start values do not follow the inputs, and their derivatives) with respect to the
/// Real inputs, in both interfaces, equal to central differences of the values read in
/// Initialization Mode; a parameter or a state as known is refused with a Discard that
/// leaves the instance usable.
#[test]
fn directional_derivatives_in_initialization_mode_match_central_differences() {
    for &e in archives() {
        for ty in [fmi2ModelExchange, fmi2CoSimulation] {
            let mut inst = Inst::new(e, ty);
            inst.excite();
            // SAFETY: live instance.
            unsafe {
                assert_eq!(fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0), OK);
                assert_eq!(fmi2EnterInitializationMode(inst.c), OK);
            }
            let me = ty == fmi2ModelExchange;
            let mut unknown = inst.real_vrs(servo_model::variables::Causality::Output);
            if me {
                for s in &inst.desc.me.states {
                    unknown.push(s.derivative_vr);
                    unknown.push(s.state_vr);
                }
            }
            let names: Vec<String> = unknown
                .iter()
                .map(|&vr| var(&inst.desc, vr).meta.name.to_string())
                .collect();
            let what = format!("{} ({})", inst.id(), if me { "ME" } else { "CS" });
            for u in inst.real_vrs(servo_model::variables::Causality::Input) {
                let (s, ad) = inst.directional(&unknown, &[u], &[1.0]);
                assert_eq!(s, OK, "{what}: {:?}", inst.rec.all());
                let v0 = inst.reals(&[u])[0];
                let h = input_step(var(&inst.desc, u).meta.unit, v0);
                assert_eq!(inst.set_real(&[u], &[v0 + h]), OK);
                let fp = inst.reals(&unknown);
                assert_eq!(inst.set_real(&[u], &[v0 - h]), OK);
                let fm = inst.reals(&unknown);
                assert_eq!(inst.set_real(&[u], &[v0]), OK);
                let name = &var(&inst.desc, u).meta.name;
                assert_column_matches(&what, name, &ad, (&fp, &fm, h), &names);
            }
            // refused knowns: Discard, still in Initialization Mode
            let p = inst
                .desc
                .variables
                .iter()
                .find(|v| {
                    v.meta.causality == servo_model::variables::Causality::Parameter
                        && v.var_type == servo_model::variables::VarType::Real
                })
                .unwrap()
                .vr;
            let mut refused = vec![p];
            if me {
                refused.push(inst.desc.me.states[0].state_vr);
            }
            for k in refused {
                let (s, _) = inst.directional(&unknown[..1], &[k], &[1.0]);
                assert_eq!(s, fmi2Status::fmi2Discard, "{what}: {:?}", inst.rec.all());
            }
            // SAFETY: live instance: still usable
            let s = unsafe { fmi2ExitInitializationMode(inst.c) };
            assert!(s == OK || s == WARNING, "{what}: {:?}", inst.rec.all());
        }
    }
}

/// The same in FMI 3.0 (section 3.2.3: fmi3GetDirectionalDerivative in Initialization
/// Mode), Model Exchange and Co-Simulation: the Jacobian of the Real outputs with respect to
/// the Real inputs against central differences of fmi3GetFloat64 in Initialization Mode; a
/// parameter as known is a Discard.
#[test]
fn fmi3_directional_derivatives_in_initialization_mode_match_central_differences() {
    use servo_fmu::fmi3::types::*;
    use servo_fmu::fmi3::*;
    use servo_fmu::test_support::fmi3::{instantiate_cs, instantiate_me, Log3};
    use servo_model::variables::{Causality, VarType};
    for e in MODELS {
        let d = (e.describe)();
        let real = |c: Causality| -> Vec<u32> {
            d.variables
                .iter()
                .filter(|v| v.meta.causality == c && v.var_type == VarType::Real)
                .filter(|v| {
                    d.arrays.inner_element(v.vr).is_none() && d.arrays.array(v.vr).is_none()
                })
                .map(|v| v.vr)
                .collect()
        };
        let (inputs, outputs) = (real(Causality::Input), real(Causality::Output));
        let names: Vec<String> = outputs
            .iter()
            .map(|&vr| var(&d, vr).meta.name.to_string())
            .collect();
        for me in [true, false] {
            let log = Log3::default();
            let c = if me {
                instantiate_me(e, &log)
            } else {
                instantiate_cs(e, &log, false, false)
            };
            assert!(!c.is_null());
            let get = |vr: &[u32]| -> Vec<f64> {
                let mut v = vec![f64::NAN; vr.len()];
                // SAFETY: live instance; arrays of the announced sizes.
                let s =
                    unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len()) };
                assert_eq!(s, fmi3Status::fmi3OK, "{:?}", log.all());
                v
            };
            let set = |vr: u32, x: f64| {
                // SAFETY: live instance; one value.
                let s = unsafe { fmi3SetFloat64(c, &vr, 1, &x, 1) };
                assert_eq!(s, fmi3Status::fmi3OK, "{:?}", log.all());
            };
            // SAFETY: live instance.
            let s = unsafe { fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0) };
            assert_eq!(s, fmi3Status::fmi3OK);
            if e.model_identifier == "HydraulicServo" {
                set(inputs[0], 0.05);
                set(inputs[1], 100.0);
            }
            let jd = |known: u32| -> (fmi3Status, Vec<f64>) {
                let mut out = vec![f64::NAN; outputs.len()];
                // SAFETY: live instance; arrays of the announced sizes.
                let s = unsafe {
                    fmi3GetDirectionalDerivative(
                        c,
                        outputs.as_ptr(),
                        outputs.len(),
                        &known,
                        1,
                        &1.0,
                        1,
                        out.as_mut_ptr(),
                        out.len(),
                    )
                };
                (s, out)
            };
            let what = format!(
                "{} FMI 3.0 ({})",
                e.model_identifier,
                if me { "ME" } else { "CS" }
            );
            for &u in &inputs {
                let (s, ad) = jd(u);
                assert_eq!(s, fmi3Status::fmi3OK, "{what}: {:?}", log.all());
                let v0 = get(&[u])[0];
                let h = input_step(var(&d, u).meta.unit, v0);
                set(u, v0 + h);
                let fp = get(&outputs);
                set(u, v0 - h);
                let fm = get(&outputs);
                set(u, v0);
                assert_column_matches(&what, var(&d, u).meta.name, &ad, (&fp, &fm, h), &names);
            }
            let p = real(Causality::Parameter)[0];
            assert_eq!(jd(p).0, fmi3Status::fmi3Discard, "{what}");
            // SAFETY: live instance, still usable; freed once.
            unsafe {
                let s = fmi3ExitInitializationMode(c);
                assert!(
                    s == fmi3Status::fmi3OK || s == fmi3Status::fmi3Warning,
                    "{what}: {:?}",
                    log.all()
                );
                fmi3FreeInstance(c);
            }
        }
    }
}
