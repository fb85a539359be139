//! The two bindings over one model: Python (src/python) and JavaScript (src/web) refuse
//! the same bad calls (tests/data/bad_calls.json) with the same message, the core's,
//! naming the argument or parameter at fault.

use crate::common::{Tool, need, temp_dir};
use std::path::Path;
use std::process::Command;

fn run(cmd: &mut Command) -> Vec<Option<String>> {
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
    let from_python = run(Command::new(python)
        .env("PYTHONPATH", package)
        .arg(root.join("tests/tools/bad_calls.py"))
        .arg(&table)
        .arg(&out));
    let from_js = run(Command::new("node")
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
