//! Shared class: the Instantiate arguments both versions have (the instantiation token, FMI
//! 2.0's GUID; the instance name; no logger; the same name twice). FMI 2.0's fmuType,
//! resource URIs and callback structs: `fmi2/instantiate.rs`.

use crate::face::{Face, Logged, Status};
use servo_fmu::test_support::matrix::{ensure, Matrix};

/// Tokens that are not this model's: the GUID changed in every way an importer might.
fn bad_tokens(guid: &str) -> Vec<(&'static str, Vec<u8>)> {
    let g = guid.as_bytes();
    let upper = guid.to_uppercase();
    let mut bad: Vec<(&str, Vec<u8>)> = vec![
        ("empty", vec![]),
        ("braces", b"{}".to_vec()),
        ("truncated", g[..g.len() - 1].to_vec()),
        ("trailing space", [g, b" "].concat()),
        ("without braces", g[1..g.len() - 1].to_vec()),
        ("non-UTF-8", [&g[..5], &[0xff, 0xfe][..], &g[7..]].concat()),
        ("100k bytes", vec![b'{'; 100_000]),
        ("percent", b"%s%n%x".to_vec()),
    ];
    if upper != guid {
        bad.push(("upper case", upper.into_bytes()));
    }
    bad
}

/// No instance, and the last message an error starting with `want` (and, without a name
/// and where the face's logger receives one, for the instance name "?").
fn refused_with(
    r: Result<impl Face, Vec<Logged>>,
    want: &str,
    unnamed: bool,
) -> Result<(), String> {
    let Err(log) = r else {
        return Err("an instance, expected NULL".into());
    };
    let last = log.last().cloned();
    ensure(
        last.as_ref().is_some_and(|l| {
            l.status == Status::Error
                && l.message.starts_with(want)
                && (!unnamed || l.instance.as_deref().map_or(true, |i| i == "?"))
        }),
        || {
            format!(
                "{:?}, expected '{want}...'",
                last.map(|l| (l.status, l.instance))
            )
        },
    )
}

fn tokens<F: Face>(m: &mut Matrix, model: &F::Model) {
    let (id, f) = (F::model_id(model), F::INSTANTIATE_FN);
    for (label, bad) in bad_tokens(&F::token(model)) {
        let r = F::instantiate_raw(model, Some(b"inst"), Some(&bad), true);
        let r = refused_with(r, &format!("{f}: wrong {}", F::TOKEN_NAME), false);
        m.case(f, format!("{id} token {label}"), r);
    }
    let r = F::instantiate_raw(model, Some(b"inst"), None, true);
    let r = refused_with(r, &format!("{f}: argument {} is NULL", F::TOKEN_ARG), false);
    m.case(f, format!("{id} token NULL"), r);
    // wrong token without a logger: NULL, no crash
    let r = F::instantiate_raw(model, Some(b"x"), Some(b"{nope}"), false);
    m.case(
        f,
        format!("{id} wrong token, no logger"),
        ensure(r.is_err(), || "not NULL".into()),
    );
}

/// Instance names: NULL and empty refused, every other one kept as given (an illegal call
/// then logs with it, where the face's logger receives the name).
fn names<F: Face>(m: &mut Matrix, model: &F::Model) {
    let (id, f) = (F::model_id(model), F::INSTANTIATE_FN);
    let token = F::token(model);
    for (label, name, ok) in [
        ("NULL", None, false),
        ("empty", Some(b"".to_vec()), false),
        ("one char", Some(b"a".to_vec()), true),
        ("100k chars", Some(vec![b'n'; 100_000]), true),
        ("non-UTF-8", Some(vec![b'a', 0xff, 0xfe, b'z']), true),
        ("percent", Some(b"%s%n%d%%".to_vec()), true),
        ("hash", Some(b"#r0# ##".to_vec()), true),
        (
            "spaces and unicode",
            Some("a b \u{fc}\u{e9}".as_bytes().to_vec()),
            true,
        ),
    ] {
        let r = F::instantiate_raw(model, name.as_deref(), Some(token.as_bytes()), true);
        let r = if ok {
            let expected = String::from_utf8_lossy(name.as_deref().unwrap()).into_owned();
            r.map_err(|log| format!("{log:?}"))
                .and_then(|k| named_instance_works(k, &expected))
        } else {
            refused_with(
                r,
                &format!("{f}: argument instanceName is NULL or empty"),
                true,
            )
        };
        m.case(f, format!("{id} name {label}"), r);
    }
}

/// An illegal call in Instantiated (DoStep) is logged, for the instance `name`.
fn named_instance_works<F: Face>(mut k: F, name: &str) -> Result<(), String> {
    let from = k.mark();
    let s = k.step_at(0.0, k.step_size());
    let log = k.logged_since(from);
    let want = format!("{}: illegal call", F::STEP_FN);
    ensure(
        s == Status::Error
            && log.last().is_some_and(|l| {
                l.message.starts_with(&want) && l.instance.as_deref().map_or(true, |i| i == name)
            }),
        || format!("{s:?} {log:?}"),
    )?;
    k.recover()
}

/// The same instance name twice: independent instances.
fn twins<F: Face>(m: &mut Matrix, model: &F::Model) {
    let token = F::token(model);
    let twin = || F::instantiate_raw(model, Some(b"twin"), Some(token.as_bytes()), true);
    let r = match (twin(), twin()) {
        (Ok(mut a), Ok(mut b)) => {
            a.initialize();
            b.initialize();
            let s = a.step_at(a.time(), a.step_size());
            drop(b);
            ensure(s <= Status::Warning, || format!("{s:?}")).and_then(|_| a.recover())
        }
        _ => Err("a twin was not instantiated".into()),
    };
    let id = F::model_id(model);
    m.case(F::INSTANTIATE_FN, format!("{id} same name twice"), r);
}

pub fn instantiate_arguments<F: Face>() {
    let mut m = Matrix::default();
    for model in F::models() {
        tokens::<F>(&mut m, &model);
        names::<F>(&mut m, &model);
        twins::<F>(&mut m, &model);
    }
    m.finish_face(
        F::VERSION,
        F::CLASSES,
        "Instantiate arguments (token, instance name, no logger, twins)",
    );
}
