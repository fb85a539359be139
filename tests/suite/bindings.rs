//! The two bindings over one model: Python (src/python) and JavaScript (src/web) refuse
//! the same bad calls (tests/data/bad_calls.json) with the same message, the core's,
//! naming the argument or parameter at fault.

use crate::common::{Tool, need, temp_dir};
use std::path::Path;
use std::process::Command;

/// The JSON a tool prints; fails the test when it fails.
fn run<T: serde::de::DeserializeOwned>(cmd: &mut Command) -> T {
    let o = cmd.output().unwrap();
    assert!(
        o.status.success(),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn python_and_javascript_refuse_the_same_calls_with_the_same_messages() {
    let (Some(package), Some(python), Some(web)) = (
        need(Tool::PythonPackage),
        need(Tool::PythonNumpy),
        need(Tool::WebCore),
    ) else {
        return;
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let table = root.join("tests/data/bad_calls.json");
    let out = temp_dir("bad-calls");
    let from_python: Vec<Option<String>> = run(Command::new(python)
        .env("PYTHONPATH", package)
        .arg(root.join("tests/tools/bad_calls.py"))
        .arg(&table)
        .arg(&out));
    let from_js: Vec<Option<String>> = run(Command::new("node")
        .arg(root.join("tests/tools/bad_calls.mjs"))
        .arg(&web)
        .arg(&table));
    let calls: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&table).unwrap()).unwrap();
    let calls = calls["calls"].as_array().unwrap();
    assert_eq!(from_python.len(), calls.len());
    assert_eq!(from_js.len(), calls.len());
    for ((call, py), js) in calls.iter().zip(&from_python).zip(&from_js) {
        let (Some(py), Some(js)) = (py, js) else {
            panic!("{call}: not refused (Python {py:?}, JavaScript {js:?})");
        };
        assert_eq!(py, js, "{call}: Python and JavaScript differ");
        let names = call["names"].as_str().unwrap();
        assert!(py.contains(&format!("`{names}`")), "{call}: {py}");
        assert!(!py.contains('\n'), "{call}: one line: {py}");
    }
    assert!(
        std::fs::read_dir(&out).map_or(true, |mut d| d.next().is_none()),
        "a refused export wrote nothing"
    );
}

/// The text of `## heading`'s section of a Markdown file, up to the next `## `.
fn section<'a>(text: &'a str, heading: &str) -> &'a str {
    let start = text
        .find(&format!("\n## {heading}\n"))
        .unwrap_or_else(|| panic!("no section {heading}"));
    let rest = &text[start + heading.len() + 4..];
    &rest[..rest.find("\n## ").unwrap_or(rest.len())]
}

/// Each built module has exactly the calls `little_planet::calls` describes for it (Python's
/// `__all__`, the npm module's exports), and README's and ARCHITECTURE's words on the
/// bindings name every one of them.
#[test]
fn the_modules_and_the_docs_have_the_models_calls() {
    use little_planet::calls;
    let (Some(package), Some(python), Some(web)) = (
        need(Tool::PythonPackage),
        need(Tool::PythonNumpy),
        need(Tool::WebCore),
    ) else {
        return;
    };
    let mut py_calls: Vec<String> = run(Command::new(python).env("PYTHONPATH", package).args([
        "-c",
        "import json, little_planet as lp; \
         print(json.dumps([n for n in lp.__all__ if n not in ('Params', '__version__')]))",
    ]));
    let mut js_calls: Vec<String> = run(Command::new("node").args([
        "--input-type=module",
        "-e",
        &format!(
            "const lp = await import({:?}); \
             console.log(JSON.stringify(Object.keys(lp).filter((k) => typeof lp[k] === 'function')))",
            web.join("index.js").display().to_string()
        ),
    ]));
    let mut want_py: Vec<String> = calls::python_calls().map(|c| c.python_name()).collect();
    let mut want_js: Vec<String> = calls::javascript_calls()
        .map(|c| c.javascript_name())
        .collect();
    for v in [&mut py_calls, &mut js_calls, &mut want_py, &mut want_js] {
        v.sort();
    }
    assert_eq!(
        py_calls, want_py,
        "the Python module's calls are the model's"
    );
    assert_eq!(
        js_calls, want_js,
        "the JavaScript module's calls are the model's"
    );

    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let architecture = std::fs::read_to_string(root.join("ARCHITECTURE.md")).unwrap();
    let from_python = section(&readme, "From Python");
    for call in &want_py {
        assert!(
            from_python.contains(&format!("lp.{call}")),
            "README's From Python does not name lp.{call}"
        );
    }
    let in_browser = section(&readme, "In the browser");
    let js_bullet = architecture
        .split("\n- ")
        .find(|b| b.starts_with("**Something JavaScript needs**"))
        .expect("ARCHITECTURE's JavaScript bullet");
    for call in &want_js {
        let named = format!("`{call}`");
        let called = format!("{call}(");
        assert!(
            in_browser.contains(&named) || in_browser.contains(&called),
            "README's In the browser does not name {call}"
        );
        assert!(
            js_bullet.contains(&named),
            "ARCHITECTURE's JavaScript bullet does not name {call}"
        );
    }
}
