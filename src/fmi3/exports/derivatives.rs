//! The exact Jacobians: directional and adjoint derivatives, output derivatives, input derivatives.
#![allow(non_snake_case)]

use super::*;

// ===== derivatives ========================================================================

/// One value-reference list of a derivative call: the list, the count of values its
/// variables must hold, that count's argument name, and the room for its element rows.
/// (Room only taken when the list names an array.)
type ElementList<'a, 'e> = (&'a [u32], usize, &'static str, &'e mut Option<Expanded>);

/// The unknowns and knowns of a derivative call as element rows (arrays expanded, each
/// list's total size checked against its seed or sensitivity count).
fn elements2<'a>(
    inst: &mut Instance,
    f: Function,
    u: ElementList<'a, 'a>,
    k: ElementList<'a, 'a>,
) -> Outcome<(&'a [u32], &'a [u32])> {
    let mut one = |(vr, n, label, e): ElementList<'a, 'a>| -> Outcome<&'a [u32]> {
        if !inst.needs_expansion(vr) {
            return Ok(vr);
        }
        let e = e.get_or_insert_with(Expanded::default);
        inst.call(f, |this| this.expand(f, vr, n, label, e))?;
        Ok(e.as_slice())
    };
    let u = one(u)?;
    let k = one(k)?;
    Ok((u, k))
}

/// The four arrays of the directional and adjoint derivatives: unknowns, knowns, seed,
/// sensitivity.
type DerivativeArrays<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a mut [f64]);

/// The C arguments of both Jacobian calls, as the headers name them.
struct JacobianArgs {
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
}

/// The four arrays of the directional and adjoint derivatives; the inputs that overlap
/// `sensitivity` (a seed buffer reused for the result, say) are copied into the
/// component's scratch first.
///
/// # Safety
/// Each pointer of `a` holds (or has room for) its count of elements.
unsafe fn derivative_arrays<'a>(
    comp: &'a mut Component,
    f: Function,
    a: &JacobianArgs,
) -> Outcome<(&'a mut Instance, DerivativeArrays<'a>)> {
    let apart = Span::of(a.sensitivity, a.nSensitivity);
    let (inst, scratch) = (&mut comp.instance, &mut comp.scratch);
    // SAFETY: forwarded contract (this and the three below).
    let u = unsafe {
        array_in_apart(
            inst,
            f,
            "unknowns",
            a.unknowns,
            "nUnknowns",
            a.nUnknowns,
            apart,
            &mut scratch.vr,
        )
    }?;
    // SAFETY: as above.
    let k = unsafe {
        array_in_apart(
            inst,
            f,
            "knowns",
            a.knowns,
            "nKnowns",
            a.nKnowns,
            apart,
            &mut scratch.vr2,
        )
    }?;
    // SAFETY: as above.
    let s = unsafe {
        array_in_apart(
            inst,
            f,
            "seed",
            a.seed,
            "nSeed",
            a.nSeed,
            apart,
            &mut scratch.real,
        )
    }?;
    // SAFETY: as above; no input left in use overlaps `sensitivity`.
    let out = unsafe {
        array_out(
            inst,
            f,
            "sensitivity",
            a.sensitivity,
            "nSensitivity",
            a.nSensitivity,
        )
    }?;
    Ok((inst, (u, k, s, out)))
}

/// Which product of the exact Jacobian J a call asks for.
#[derive(Clone, Copy)]
enum Product {
    /// `sensitivity = J seed` (one seed per known, one sensitivity per unknown).
    Directional,
    /// `sensitivity = seed^T J` (one seed per unknown, one sensitivity per known).
    Adjoint,
}

/// The body of both Jacobian calls: the arrays checked (and copied apart where they
/// overlap), array value references expanded against their counts, then the core's
/// product.
///
/// # Safety
/// `instance` is NULL or a live instance; each array of `a` holds its count of elements.
unsafe fn jacobian(instance: fmi3Instance, product: Product, a: &JacobianArgs) -> fmi3Status {
    let f = match product {
        Product::Directional => Function::GetDirectionalDerivative,
        Product::Adjoint => Function::GetAdjointDerivative,
    };
    guarded!(instance, f, |comp| {
        // SAFETY: forwarded contract.
        let (inst, (u, k, s, out)) = unsafe { derivative_arrays(comp, f, a) }?;
        let (seeds, sens) = ((s.len(), "nSeed"), (out.len(), "nSensitivity"));
        let (per_unknown, per_known) = match product {
            Product::Directional => (sens, seeds),
            Product::Adjoint => (seeds, sens),
        };
        let (mut eu, mut ek) = (None, None);
        let (u, k) = elements2(
            inst,
            f,
            (u, per_unknown.0, per_unknown.1, &mut eu),
            (k, per_known.0, per_known.1, &mut ek),
        )?;
        match product {
            Product::Directional => inst.get_directional_derivative(u, k, s, out),
            Product::Adjoint => inst.get_adjoint_derivative(u, k, s, out),
        }
    })
}

/// The two Jacobian exports (the same C arguments, the body [`jacobian`]).
macro_rules! jacobian_exports {
    ($($(#[$doc:meta])* $name:ident: $product:ident;)*) => {$(
        $(#[$doc])*
        ///
        /// # Safety
        /// `instance` is NULL or a live instance; each array holds its count of elements.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            nUnknowns: usize,
            knowns: *const fmi3ValueReference,
            nKnowns: usize,
            seed: *const fmi3Float64,
            nSeed: usize,
            sensitivity: *mut fmi3Float64,
            nSensitivity: usize,
        ) -> fmi3Status {
            let a = JacobianArgs { unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity };
            // SAFETY: forwarded contract.
            unsafe { jacobian(instance, Product::$product, &a) }
        }
    )*};
}

jacobian_exports! {
    /// `fmi3GetDirectionalDerivative`: `sensitivity = J seed` (nSeed = nKnowns,
    /// nSensitivity = nUnknowns), the exact Jacobian of FMI 2.0's
    /// `fmi2GetDirectionalDerivative`.
    fmi3GetDirectionalDerivative: Directional;
    /// `fmi3GetAdjointDerivative`: `sensitivity = seed^T J` (nSeed = nUnknowns,
    /// nSensitivity = nKnowns), one Jacobian column per known.
    fmi3GetAdjointDerivative: Adjoint;
}

/// `fmi3GetOutputDerivatives` (Co-Simulation): the exact output derivatives of FMI 2.0's
/// `fmi2GetRealOutputDerivatives`.
///
/// # Safety
/// `instance` is NULL or a live instance; `valueReferences` and `orders` hold
/// `nValueReferences` elements, `values` room for `nValues`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = Function::GetRealOutputDerivatives;
    guarded!(instance, f, |comp| {
        let apart = Span::of(values, nValues);
        let (i, scratch) = (&comp.instance, &mut comp.scratch);
        // SAFETY: contract: `valueReferences` holds `nValueReferences` elements (copied
        // first if they overlap `values`).
        let vr = unsafe {
            array_in_apart(
                i,
                f,
                "valueReferences",
                valueReferences,
                "nValueReferences",
                nValueReferences,
                apart,
                &mut scratch.vr,
            )
        }?;
        // SAFETY: contract: `orders` holds `nValueReferences` elements (as above).
        let order = unsafe {
            array_in_apart(
                i,
                f,
                "orders",
                orders,
                "nValueReferences",
                nValueReferences,
                apart,
                &mut scratch.int,
            )
        }?;
        // SAFETY: contract: `values` has room for `nValues` elements; no input left in use
        // overlaps it.
        let out = unsafe { array_out(i, f, "values", values, "nValues", nValues) }?;
        comp.instance.get_real_output_derivatives(vr, order, out)
    })
}
