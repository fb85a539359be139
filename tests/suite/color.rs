//! The colour curves (`src/core/src/color.rs`).

#[test]
fn the_srgb_table_is_the_srgb_curve() {
    use little_planet::color::{srgb_to_linear, srgb_to_linear_exact};
    for i in 0..=100_000 {
        let c = i as f32 / 100_000.0;
        let err = (srgb_to_linear(c) as f64 - srgb_to_linear_exact(c as f64)).abs();
        assert!(err < 1e-7, "sRGB {c}: error {err}");
    }
    assert_eq!(srgb_to_linear(0.0), 0.0);
    assert_eq!(srgb_to_linear(1.0), 1.0);
}
