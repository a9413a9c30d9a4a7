//! Arrays and the structural grid: Configuration Mode at the edges, wrong sizes, Jacobians over arrays, FMU states that carry the grid.

use super::*;

fn set_u64(c: fmi3Instance, vr: &[u32], v: &[u64]) -> fmi3Status {
    // SAFETY: live instance; both arrays hold their lengths.
    unsafe { fmi3SetUInt64(c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len()) }
}

fn get_n(c: fmi3Instance, vr: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    let mut v = vec![f64::NAN; n];
    // SAFETY: live instance; `v` holds n values.
    let s = unsafe { fmi3GetFloat64(c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n) };
    (s, v)
}

/// The value references of the structural parameters net.grid1..3 (the model layer's).
fn grid_vrs(d: &FmuDescriptor) -> Vec<u32> {
    assert_eq!(d.arrays.structural.len(), 3, "{}", d.info.model_identifier);
    d.arrays.structural.clone()
}

/// The grid through Configuration Mode: (g1, g2, g3), then the Gaussian basis on.
fn configure(c: fmi3Instance, d: &FmuDescriptor, grid: [u64; 3]) {
    let g = grid_vrs(d);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &grid), OK);
        assert_eq!(fmi3ExitConfigurationMode(c), OK);
        let gauss = vr_of(d, "net.gaussian");
        assert_eq!(
            fmi3SetBoolean(c, [gauss].as_ptr(), 1, [1u8].as_ptr(), 1),
            OK
        );
    }
}

/// `status` is fmi3Error, and exactly one error was logged since record `from`, containing
/// every one of `parts`.
fn expect_one_error(log: &Log3, status: fmi3Status, from: usize, parts: &[&str]) {
    assert_eq!(status, ERROR);
    let errs = log.errors_since(from);
    assert!(
        errs.len() == 1 && parts.iter().all(|p| errs[0].contains(p)),
        "{parts:?}: {errs:?}"
    );
}

/// The grid's values: net.grid1..3 read as UInt64.
fn get_grid(c: fmi3Instance, g: &[u32]) -> [u64; 3] {
    let mut u = [9u64; 3];
    // SAFETY: live instance; `g` and `u` hold 3 elements.
    unsafe { assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, u.as_mut_ptr(), 3), OK) };
    u
}

/// Outside Configuration Mode (Instantiated, reset after each case): the grid starts at
/// one node per network and is refused as UInt64 (Configuration Mode only) and as Int32
/// (it is a UInt64); a Float64 set as UInt64 names the structural parameters (3 errors).
fn structural_parameters_refused_outside_configuration_mode(
    c: fmi3Instance,
    d: &FmuDescriptor,
    log: &Log3,
) {
    let g = grid_vrs(d);
    assert_eq!(
        get_grid(c, &g),
        [1, 1, 1],
        "the paper's one node per network"
    );
    // SAFETY: live instance; every array holds its count.
    unsafe {
        let from = log.len();
        expect_one_error(
            log,
            set_u64(c, &g[..1], &[2]),
            from,
            &[
                "fmi3SetUInt64:",
                "net.grid1",
                "Configuration Mode only",
                "Instantiated",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
        let from = log.len();
        expect_one_error(
            log,
            fmi3SetInt32(c, g.as_ptr(), 1, [2].as_ptr(), 1),
            from,
            &["fmi3SetInt32:", "net.grid1", "UInt64"],
        );
        assert_eq!(fmi3Reset(c), OK);
        let from = log.len();
        let span = vr_of(d, "net.span");
        expect_one_error(
            log,
            set_u64(c, &[span], &[1]),
            from,
            &[
                "net.span is a Float64 variable",
                "net.grid1, net.grid2, net.grid3",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
    }
}

/// In Configuration Mode (reset after each case): only the structural parameters are
/// settable, each in 1..256 (nothing set otherwise), and their product over 256 is refused
/// when Configuration Mode is left; Reset restores the start values (6 errors).
fn configuration_mode_refuses_other_variables_and_bad_grids(
    c: fmi3Instance,
    d: &FmuDescriptor,
    log: &Log3,
) {
    let g = grid_vrs(d);
    let span = vr_of(d, "net.span");
    // SAFETY: live instance; every array holds its count.
    unsafe {
        // in Configuration Mode only the structural parameters
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        let from = log.len();
        expect_one_error(
            log,
            fmi3SetFloat64(c, [span].as_ptr(), 1, [0.5].as_ptr(), 1),
            from,
            &["net.span", "only the structural parameters"],
        );
        assert_eq!(fmi3Reset(c), OK);
        for (bad, what) in [
            (0u64, "net.grid1"),
            (257, "net.grid1"),
            (u64::MAX, "net.grid1"),
        ] {
            assert_eq!(fmi3EnterConfigurationMode(c), OK);
            let from = log.len();
            expect_one_error(
                log,
                set_u64(c, &g[..1], &[bad]),
                from,
                &[what, "nothing was set"],
            );
            assert_eq!(fmi3Reset(c), OK);
        }
        // each in range, the product not: refused when leaving Configuration Mode
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &[16, 16, 2]), OK);
        let from = log.len();
        expect_one_error(
            log,
            fmi3ExitConfigurationMode(c),
            from,
            &[
                "fmi3ExitConfigurationMode:",
                "net.grid1*net.grid2*net.grid3 = 16*16*2 = 512",
                "1 to 256",
            ],
        );
        assert_eq!(fmi3Reset(c), OK);
    }
    assert_eq!(
        get_grid(c, &g),
        [1, 1, 1],
        "Reset restores the start values"
    );
}

/// Reconfiguration Mode (Configuration Mode from Step Mode) is refused (1 error).
fn reconfiguration_mode_is_refused(c: fmi3Instance, log: &Log3) {
    initialize(c);
    let from = log.len();
    // SAFETY: live instance.
    let st = unsafe { fmi3EnterConfigurationMode(c) };
    expect_one_error(log, st, from, &["Reconfiguration Mode", "StepMode"]);
}

/// Model Exchange at `grid` (`nodes` nodes): 5 + 3 x nodes states, and the array
/// weights.W1 is the state vector's slice after the plant's 5 states.
fn me_state_vector_at_grid(
    e: &'static ModelEntry,
    d: &FmuDescriptor,
    log: &Log3,
    grid: [u64; 3],
    nodes: usize,
) {
    let c = instantiate_me(e, log);
    configure(c, d, grid);
    let mut n = 0;
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), OK);
        assert_eq!(n, 5 + 3 * nodes, "{grid:?}");
        initialize(c);
        let mut x = vec![0.0; n];
        assert_eq!(fmi3GetContinuousStates(c, x.as_mut_ptr(), n), OK);
        let w1 = vr_of(d, "weights.W1[1]");
        let (st, w) = get_n(c, &[w1], nodes);
        assert_eq!(st, OK);
        assert_eq!(
            &x[5..5 + nodes],
            &w[..],
            "the array is the state vector's slice"
        );
    }
    free(c);
}

/// The structural parameters at their edges: settable in Configuration Mode only (and
/// nothing else there), UInt64 only, 1..256 each, their product at most 256 (checked
/// when Configuration Mode is left), Reconfiguration Mode refused; 1 node and 256 nodes
/// give the Model Exchange state vectors 5 + 3 and 5 + 768 of ServoLoop.
#[test]
fn structural_parameters_at_their_edges() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    structural_parameters_refused_outside_configuration_mode(c, &d, &log);
    configuration_mode_refuses_other_variables_and_bad_grids(c, &d, &log);
    reconfiguration_mode_is_refused(c, &log);
    free(c);
    // 1 and 256 nodes in Model Exchange
    for (grid, nodes) in [([1u64, 1, 1], 1usize), ([16, 16, 1], 256)] {
        me_state_vector_at_grid(e, &d, &log, grid, nodes);
    }
    assert_eq!(log.errors_since(0).len(), 9, "{:?}", log.all());
}

/// Reset, then the grid 3 x 3 x 1 again, and (if `init`) initialized.
fn reset_to_grid_3x3x1(c: fmi3Instance, d: &FmuDescriptor, init: bool) {
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi3Reset(c), OK) };
    configure(c, d, [3, 3, 1]);
    if init {
        initialize(c);
    }
}

/// At grid 3 x 3 x 1, initialized: an array reads whole by its value reference, alone or
/// after scalars, in row-major order with nValues the total size.
fn arrays_read_whole_in_order(c: fmi3Instance, d: &FmuDescriptor) {
    let gamma = vr_of(d, "gain.gamma1");
    let w1 = vr_of(d, "weights.W1[1]");
    let x1 = vr_of(d, "x1");
    let (st, v) = get_n(c, &[gamma], 3);
    assert_eq!(st, OK);
    let (_, scalars) = get_n(c, &[x1, gamma], 4);
    assert_eq!(&scalars[1..], &v[..]);
    let (st, all) = get_n(c, &[x1, gamma, w1], 1 + 3 + 9);
    assert_eq!(st, OK);
    assert_eq!(&all[1..4], &v[..]);
}

/// nValues short of an array's size (fixed, then structural) and an inner element's row
/// are refused with messages that give the sizes or the array (3 errors).
fn wrong_sizes_and_inner_elements_are_refused(c: fmi3Instance, d: &FmuDescriptor, log: &Log3) {
    let gamma = vr_of(d, "gain.gamma1");
    let w1 = vr_of(d, "weights.W1[1]");
    let errors = |from: usize| log.errors_since(from);
    let from = log.len();
    assert_eq!(get_n(c, &[gamma], 1).0, ERROR);
    let e0 = errors(from);
    assert!(
        e0[0].contains("nValues = 1")
            && e0[0].contains("hold 3 values")
            && e0[0].contains("gain.gamma has 3 elements"),
        "{e0:?}"
    );
    reset_to_grid_3x3x1(c, d, true);
    let from = log.len();
    assert_eq!(get_n(c, &[w1], 3).0, ERROR);
    let e1 = errors(from);
    assert!(
        e1[0].contains("weights.W1 has 9 elements: net.grid1*net.grid2*net.grid3 = 3*3*1"),
        "{e1:?}"
    );
    reset_to_grid_3x3x1(c, d, true);
    let from = log.len();
    assert_eq!(get_n(c, &[gamma + 1], 1).0, ERROR);
    let e2 = errors(from);
    assert!(
        e2[0].contains("element 2 of the array gain.gamma"),
        "{e2:?}"
    );
}

/// Set: the whole array or nothing; a refused Set (gain.gamma2 < 0) keeps the values
/// set before, which initialization then uses (2 errors).
fn array_set_is_all_or_nothing(c: fmi3Instance, d: &FmuDescriptor, log: &Log3) {
    let gamma = vr_of(d, "gain.gamma1");
    let errors = |from: usize| log.errors_since(from);
    let new = [11.0, 12.0, 13.0];
    // SAFETY: live instance; every array holds its count.
    unsafe {
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        let from = log.len();
        assert_eq!(
            fmi3SetFloat64(c, [gamma].as_ptr(), 1, [1.0, -1.0, 1.0].as_ptr(), 3),
            ERROR
        );
        assert!(
            errors(from)[0].contains("gain.gamma2"),
            "{:?}",
            errors(from)
        );
        reset_to_grid_3x3x1(c, d, false);
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        assert_eq!(
            fmi3SetFloat64(c, [gamma].as_ptr(), 1, [1.0, -1.0, 1.0].as_ptr(), 3),
            ERROR
        );
        reset_to_grid_3x3x1(c, d, false);
        assert_eq!(fmi3SetFloat64(c, [gamma].as_ptr(), 1, new.as_ptr(), 3), OK);
        initialize(c);
    }
    assert_eq!(get_n(c, &[gamma], 3).1, new.to_vec());
}

/// The largest grid (16 x 16 x 1), Co-Simulation: FMI 3.0 (grid set in Configuration
/// Mode) gives FMI 2.0's outputs (grid set as Integers) bit for bit after 50 steps, and
/// all 256 weights of network 1 through the array equal the 2.0 scalars.
fn largest_grid_matches_fmi2(e: &'static ModelEntry, d: &FmuDescriptor, log: &Log3) {
    let w1 = vr_of(d, "weights.W1[1]");
    let c3 = instantiate_cs(e, log, false, false);
    configure(c3, d, [16, 16, 1]);
    initialize(c3);
    let rec = Recorder::default();
    let guid = guid_c(e);
    let cb = callbacks(&rec);
    // SAFETY: valid strings and callbacks.
    let c2 = unsafe { Instantiate::of(e, c"twin", &guid, &cb).call() };
    let g = grid_vrs(d);
    let out = outputs(d);
    // SAFETY: live FMI 2.0 instance; arrays of their lengths.
    unsafe {
        assert_eq!(
            fmi2SetInteger(c2, g.as_ptr(), 3, [16, 16, 1].as_ptr()),
            fmi2Status::fmi2OK
        );
        let gauss = vr_of(d, "net.gaussian");
        assert_eq!(
            fmi2SetBoolean(c2, [gauss].as_ptr(), 1, [fmi2True].as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        let h = 1e-3;
        for k in 0..50 {
            let t = k as f64 * h;
            assert_eq!(do_step(c3, t, h).status, OK, "step {k}");
            assert_eq!(fmi2DoStep(c2, t, h, fmi2True), fmi2Status::fmi2OK);
        }
        let (_, a) = get(c3, &out);
        let mut b = vec![0.0; out.len()];
        fmi2GetReal(c2, out.as_ptr(), out.len(), b.as_mut_ptr());
        assert_eq!(
            a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
        );
        // all 256 weights of network 1 through the array, = the 2.0 scalars
        let (st, w) = get_n(c3, &[w1], 256);
        assert_eq!(st, OK);
        let rows: Vec<u32> = (0..256).map(|k| w1 + k).collect();
        let mut w2 = vec![0.0; 256];
        fmi2GetReal(c2, rows.as_ptr(), 256, w2.as_mut_ptr());
        assert_eq!(w, w2);
        fmi2FreeInstance(c2);
    }
    free(c3);
}

/// Array access: whole arrays by their value reference in row-major order, nValues the
/// total size, inner element rows refused, all-or-nothing Set; a 256-node Co-Simulation
/// instance reproduces an FMI 2.0 instance with the same grid bit for bit.
#[test]
fn array_access_with_wrong_sizes_and_the_largest_grid() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let c = instantiate_cs(e, &log, false, false);
    configure(c, &d, [3, 3, 1]);
    initialize(c);
    arrays_read_whole_in_order(c, &d);
    wrong_sizes_and_inner_elements_are_refused(c, &d, &log);
    reset_to_grid_3x3x1(c, &d, false);
    array_set_is_all_or_nothing(c, &d, &log);
    free(c);
    // the largest grid, CS: 3.0 (Configuration Mode) = 2.0 (grid set as Integers)
    largest_grid_matches_fmi2(e, &d, &log);
    assert_eq!(log.errors_since(0).len(), 5, "{:?}", log.all());
}

/// Jacobians with array knowns and unknowns (Model Exchange, 2 x 1 x 1 nodes): the
/// directional derivative of der(weights.W1) along weights.W1 equals FMI 2.0's over the
/// element rows, and the seed must have the arrays' total size.
#[test]
fn directional_derivatives_of_arrays() {
    let e = entry("TvblfController");
    let d = (e.describe)();
    let log = Log3::default();
    let c3 = instantiate_me(e, &log);
    configure(c3, &d, [2, 1, 1]);
    initialize(c3);
    let w1 = vr_of(&d, "weights.W1[1]");
    let dw1 = vr_of(&d, "der(weights.W1[1])");
    let rec = Recorder::default();
    let guid = guid_c(e);
    let cb = callbacks(&rec);
    let me2 = Instantiate {
        fmu_type: fmi2ModelExchange,
        ..Instantiate::of(e, c"twin", &guid, &cb)
    };
    // SAFETY: valid strings and callbacks; then live instances, arrays of their counts.
    unsafe {
        let c2 = me2.call();
        let g = grid_vrs(&d);
        assert_eq!(
            fmi2SetInteger(c2, g.as_ptr(), 3, [2, 1, 1].as_ptr()),
            fmi2Status::fmi2OK
        );
        let gauss = vr_of(&d, "net.gaussian");
        assert_eq!(
            fmi2SetBoolean(c2, [gauss].as_ptr(), 1, [fmi2True].as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
        let seed = [1.0, 0.5];
        let mut s3 = [0.0; 2];
        assert_eq!(
            fmi3GetDirectionalDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                2,
                s3.as_mut_ptr(),
                2
            ),
            OK
        );
        let mut s2 = [0.0; 2];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c2,
                [dw1, dw1 + 1].as_ptr(),
                2,
                [w1, w1 + 1].as_ptr(),
                2,
                seed.as_ptr(),
                s2.as_mut_ptr()
            ),
            fmi2Status::fmi2OK
        );
        assert_eq!(s3, s2);
        let mut a3 = [0.0; 2];
        assert_eq!(
            fmi3GetAdjointDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                2,
                a3.as_mut_ptr(),
                2
            ),
            OK
        );
        let from = log.len();
        assert_eq!(
            fmi3GetDirectionalDerivative(
                c3,
                [dw1].as_ptr(),
                1,
                [w1].as_ptr(),
                1,
                seed.as_ptr(),
                1,
                s3.as_mut_ptr(),
                2
            ),
            ERROR
        );
        let errs = log.errors_since(from);
        assert!(
            errs[0].contains("nSeed = 1") && errs[0].contains("hold 2 values"),
            "{errs:?}"
        );
        fmi2FreeInstance(c2);
    }
    free(c3);
}

/// An FMU state carries the configuration: restoring an image of a 3 x 3 x 1 instance into
/// an instance of the default grid gives it the 5 + 27 states and the nine-node weights,
/// and both continue bit for bit; an image taken in Configuration Mode restores it.
#[test]
fn fmu_states_carry_the_structural_grid() {
    let e = entry("ServoLoop");
    let d = (e.describe)();
    let log = Log3::default();
    let a = instantiate_me(e, &log);
    configure(a, &d, [3, 3, 1]);
    initialize(a);
    let b = instantiate_me(e, &log);
    initialize(b);
    let w1 = vr_of(&d, "weights.W1[1]");
    // SAFETY: live instances; every array holds its count; states freed once.
    unsafe {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(a, &mut s), OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(a, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(a, s, bytes.as_mut_ptr(), size), OK);
        let mut t: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3DeserializeFMUState(b, bytes.as_ptr(), size, &mut t), OK);
        let mut n = 0;
        assert_eq!(fmi3GetNumberOfContinuousStates(b, &mut n), OK);
        assert_eq!(n, 8);
        assert_eq!(fmi3SetFMUState(b, t), OK);
        assert_eq!(fmi3GetNumberOfContinuousStates(b, &mut n), OK);
        assert_eq!(n, 5 + 27, "the image brought the grid");
        let (st, wa) = get_n(a, &[w1], 9);
        assert_eq!(st, OK);
        assert_eq!(get_n(b, &[w1], 9), (OK, wa));
        let (mut da, mut db) = (vec![0.0; n], vec![1.0; n]);
        assert_eq!(fmi3GetContinuousStateDerivatives(a, da.as_mut_ptr(), n), OK);
        assert_eq!(fmi3GetContinuousStateDerivatives(b, db.as_mut_ptr(), n), OK);
        assert_eq!(da, db);
        assert_eq!(fmi3FreeFMUState(a, &mut s), OK);
        assert_eq!(fmi3FreeFMUState(b, &mut t), OK);
        // Configuration Mode: the image of a configured instance restores the mode and grid
        let c = instantiate_cs(e, &log, false, false);
        let g = grid_vrs(&d);
        assert_eq!(fmi3EnterConfigurationMode(c), OK);
        assert_eq!(set_u64(c, &g, &[2, 2, 2]), OK);
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s), OK);
        assert_eq!(fmi3Reset(c), OK);
        assert_eq!(fmi3SetFMUState(c, s), OK);
        assert_eq!(
            fmi3ExitConfigurationMode(c),
            OK,
            "back in Configuration Mode"
        );
        let mut u = [0u64; 3];
        assert_eq!(fmi3GetUInt64(c, g.as_ptr(), 3, u.as_mut_ptr(), 3), OK);
        assert_eq!(u, [2, 2, 2]);
        assert_eq!(fmi3FreeFMUState(c, &mut s), OK);
        free(c);
    }
    free(a);
    free(b);
    assert!(log.errors_since(0).is_empty(), "{:?}", log.all());
}
