//! Property tests of the parameter parser: random TOML documents and `--set` strings never
//! panic it, and every error it gives names the key it is about.

use little_planet::{ParamError, Params};
use proptest::prelude::*;

/// Keys: every real one, near misses, and random names.
fn key() -> impl Strategy<Value = String> {
    let known: Vec<String> = Params::specs().iter().map(|s| s.key.to_string()).collect();
    prop_oneof![
        4 => proptest::sample::select(known),
        1 => "[a-z_]{1,12}",
        1 => proptest::sample::select(vec!["Segments".to_string(), "seg ments".into(), "".into()]),
    ]
}

/// TOML values of every type, including the ones no parameter takes.
fn toml_value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<i64>().prop_map(|v| v.to_string()),
        any::<f64>().prop_map(|v| format!("{v:?}")),
        proptest::sample::select(vec!["inf", "-inf", "nan", "1e40", "-0.0", "3"])
            .prop_map(String::from),
        "[ -~]{0,12}".prop_map(|s| format!("{s:?}")),
        proptest::sample::select(vec![
            "\"#ffeedd\"",
            "\"#fff\"",
            "\"uv\"",
            "\"ico\"",
            "\"flat\"",
            "\"cpu\"",
            "true",
            "[1, 2]",
            "{ a = 1 }",
            "1979-05-27",
        ])
        .prop_map(String::from),
    ]
}

/// Whether `e` is about `key` (or is a TOML syntax error, which names its place).
fn names_key(e: &ParamError, key: &str) -> bool {
    let text = e.to_string();
    matches!(e, ParamError::Toml { .. }) || text.contains(&format!("`{key}`"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn random_toml_documents(entries in proptest::collection::vec((key(), toml_value()), 0..6),
                             table in proptest::option::of(key())) {
        let mut doc = String::new();
        for (k, v) in &entries {
            doc.push_str(&format!("{k:?} = {v}\n"));
        }
        if let Some(t) = &table {
            doc.push_str(&format!("[{t:?}]\nx = 1\n"));
        }
        let mut p = Params::default();
        match p.apply_toml(&doc, "random.toml").and_then(|_| p.validate()) {
            Ok(()) => {}
            Err(e) => {
                let about = |k: &String| names_key(&e, k);
                prop_assert!(
                    entries.iter().any(|(k, _)| about(k)) || table.as_ref().is_some_and(about),
                    "error names no key of the document: {e}\n{doc}"
                );
            }
        }
    }

    #[test]
    fn random_set_strings(k in key(), v in "[ -~]{0,16}") {
        let mut p = Params::default();
        if let Err(e) = p.set(&k, &v).and_then(|_| p.validate()) {
            prop_assert!(names_key(&e, &k), "error does not name `{k}`: {e}");
        }
    }

    #[test]
    fn numbers_out_of_range_name_the_key(i in 0..Params::specs().len(), v in any::<f64>()) {
        let spec = &Params::specs()[i];
        let mut p = Params::default();
        if let Err(e) = p.set(spec.key, &v.to_string()).and_then(|_| p.validate()) {
            prop_assert!(names_key(&e, spec.key), "{e}");
        }
    }
}

#[test]
fn a_table_is_an_unknown_parameter() {
    let e = Params::default()
        .apply_toml("[x]\na = 1\n", "t.toml")
        .unwrap_err();
    assert!(e.to_string().starts_with("unknown parameter `x`"), "{e}");
    let e = Params::default()
        .apply_toml("altitude = [1, 2]\n", "t.toml")
        .unwrap_err();
    assert!(e.to_string().contains("`altitude`"), "{e}");
}

/// Each bound of the table as its text form writes it, and the nearest value beyond it in
/// the parameter's own type (the next `f32`, or the next whole number where there is one).
fn bounds_and_beyond(spec: &little_planet::params::ParamSpec) -> Vec<(String, Option<String>)> {
    use little_planet::params::ParamKind;
    let Some((lo, hi)) = spec.range else {
        return Vec::new();
    };
    [(lo, -1.0), (hi, 1.0)]
        .into_iter()
        .map(|(bound, outward)| {
            let beyond = match spec.kind {
                ParamKind::Number => {
                    let b = bound as f32;
                    Some(
                        if outward > 0.0 {
                            b.next_up()
                        } else {
                            b.next_down()
                        }
                        .to_string(),
                    )
                }
                _ => {
                    let next = bound + outward;
                    (0.0..=u32::MAX as f64)
                        .contains(&next)
                        .then(|| (next as u32).to_string())
                }
            };
            (bound.to_string(), beyond)
        })
        .collect()
}

/// A value equal to a bound of the table passes, by `--set` and by TOML; the nearest
/// value beyond it is refused with the table's message (`surface_intensity = 0.1` was
/// refused: the bound was compared in f64 with the value rounded to f32).
#[test]
fn every_bound_of_every_parameter_is_accepted_as_written() {
    let mut checked = 0;
    for spec in Params::specs() {
        for (bound, beyond) in bounds_and_beyond(spec) {
            let mut p = Params::default();
            p.set(spec.key, &bound).unwrap();
            p.validate()
                .unwrap_or_else(|e| panic!("{} = {bound}: {e}", spec.key));
            let mut q = Params::default();
            q.apply_toml(&format!("{} = {bound}\n", spec.key), "bounds.toml")
                .and_then(|_| q.validate())
                .unwrap_or_else(|e| panic!("TOML {} = {bound}: {e}", spec.key));
            assert_eq!(p, q, "{}", spec.key);
            checked += 1;
            let Some(beyond) = beyond else { continue };
            let mut p = Params::default();
            p.set(spec.key, &beyond).unwrap();
            let e = p.validate().expect_err(&format!("{} = {beyond}", spec.key));
            assert_eq!(
                e.to_string(),
                format!(
                    "parameter `{}` = `{}` is not allowed: expected {}",
                    spec.key,
                    p.value_text(spec.key),
                    spec.range_text()
                )
            );
        }
    }
    assert!(checked >= 30, "{checked} bounds");
}

// The fuzz targets' own checks (src/fuzz/src/lib.rs), so that the replay is the fuzzing's.
#[path = "../../src/fuzz/src/lib.rs"]
mod fuzz_checks;

/// The fuzzers' corpus (tests/data/fuzz, grown by `bash src/fuzz/run.sh`), replayed through
/// the parsers as the fuzz targets run them.
#[test]
fn the_fuzz_corpus_replays_through_the_parsers() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/fuzz");
    type Parse = fn(&mut Params, &str) -> Result<(), ParamError>;
    let targets: [(&str, Parse); 2] = [
        ("toml_config", |p, t| p.apply_toml(t, "fuzz.toml")),
        ("set_assignment", |p, t| p.set_assignment(t)),
    ];
    let inputs_of = |target: &str| -> Vec<std::path::PathBuf> {
        let inputs: Vec<_> = std::fs::read_dir(root.join(target))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert!(inputs.len() >= 10, "{target}: {} inputs", inputs.len());
        inputs
    };
    for input in inputs_of("link_fragment") {
        fuzz_checks::link_holds(&std::fs::read(&input).unwrap());
    }
    for (target, parse) in targets {
        for input in inputs_of(target) {
            fuzz_checks::holds(&std::fs::read(&input).unwrap(), parse);
        }
    }
}
