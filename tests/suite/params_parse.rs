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
