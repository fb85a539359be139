//! What every fuzz target checks of one input: valid parameters, which come back from
//! their `planet.toml` (or their link) unchanged, or one line of the table's message; never
//! a panic. (tests/suite/params_parse.rs replays the corpus through these same functions.)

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

/// Reads `data` (when it is text) as a page's link (`little_planet::link::read`, with the
/// viewer's keys claimed) and checks it: valid parameters, each refusal one line, and the
/// link written from the parameters reads back to them without a message.
pub fn link_holds(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let f = little_planet::link::read(text, &["shading", "wireframe", "play"]);
    f.params.validate().expect("a link's parameters are valid");
    for e in &f.errors {
        assert!(!e.contains('\n'), "a message of more than one line: {e}");
    }
    let back = little_planet::link::read(&little_planet::link::write(&f.params).join("&"), &[]);
    assert_eq!(
        back.params, f.params,
        "the written link does not give the parameters back"
    );
    assert!(
        back.errors.is_empty(),
        "the written link is refused: {:?}",
        back.errors
    );
}
