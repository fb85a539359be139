//! `--set KEY=VALUE` (`Params::set_assignment`), checked by `little_planet_fuzz::holds`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    little_planet_fuzz::holds(data, |p, text| p.set_assignment(text));
});
