//! `--set KEY=VALUE`: any text gives valid parameters, which round-trip through
//! `planet.toml`, or one line of the table's message; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use little_planet::Params;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut p = Params::default();
    match p.set_assignment(text).and_then(|()| p.validate()) {
        Ok(()) => {
            let mut q = Params::default();
            q.apply_toml(&p.to_toml_string(), "planet.toml").unwrap();
            assert_eq!(p, q, "planet.toml does not give the parameters back");
        }
        Err(e) => assert!(
            !e.to_string().contains('\n'),
            "a message of more than one line: {e}"
        ),
    }
});
