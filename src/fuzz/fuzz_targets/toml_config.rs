//! A `--config` file (`Params::apply_toml`), checked by `little_planet_fuzz::holds`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    little_planet_fuzz::holds(data, |p, text| p.apply_toml(text, "fuzz.toml"));
});
