//! What every fuzz target checks of one input: valid parameters, which come back from
//! their `planet.toml` unchanged, or one line of the table's message; never a panic.
//! (tests/suite/params_parse.rs replays the corpus through the same check.)

use little_planet::{ParamError, Params};

/// Runs `parse` on `data` (when it is text) over the default parameters and checks it.
pub fn holds(data: &[u8], parse: impl Fn(&mut Params, &str) -> Result<(), ParamError>) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut p = Params::default();
    match parse(&mut p, text).and_then(|()| p.validate()) {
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
}
