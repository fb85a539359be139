//! A page's link (`little_planet::link::read`), checked by `little_planet_fuzz::link_holds`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    little_planet_fuzz::link_holds(data);
});
