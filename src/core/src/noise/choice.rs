//! Which kernel variant (`simd::variant`) the simplex kernels run on this host: chosen by a
//! short calibration the first time a family runs on an instruction set, or named by
//! `LITTLE_PLANET_KERNEL` (`pair-table`, `pair-computed`, `single-table`,
//! `single-computed`). Every variant gives the same bits, so the choice changes speed only.
//!
//! The calibration times each variant on [`CALIBRATION_SAMPLES`] samples of the family's
//! kernel, [`CALIBRATION_ROUNDS`] rounds interleaved (so that a disturbance hits every
//! variant alike), and keeps the fastest best round: once per process and instruction
//! set, in a few milliseconds (`planet bench` prints the rounds' times). Where two variants are within [`CALIBRATION_TIE`] of each
//! other it keeps the earlier one of `Variant::ALL` (pair before single, table before
//! computed), so that a noisy measurement does not flip between equals.

#[cfg(not(target_arch = "wasm32"))]
use super::map;
use crate::simd::{Isa, LaneFn, Variant, dispatch_variant, isa};
use std::sync::OnceLock;
#[cfg(not(target_arch = "wasm32"))]
use std::time::Instant;

/// The kernels a variant is chosen for; their costs differ (4D has five corners of
/// four-component gradients, 3D four of three).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `snoise3` and its gradient: the ground.
    Simplex3,
    /// `snoise4` and its gradient: the water and the clouds.
    Simplex4,
}

impl Family {
    pub const ALL: [Family; 2] = [Family::Simplex3, Family::Simplex4];

    pub fn name(self) -> &'static str {
        match self {
            Family::Simplex3 => "snoise3",
            Family::Simplex4 => "snoise4",
        }
    }
}

/// Samples a calibration round evaluates: 2^11, so that a round is long against the timer
/// and short against a time slice.
pub const CALIBRATION_SAMPLES: usize = 1 << 11;
/// Rounds per variant; the best is kept.
pub const CALIBRATION_ROUNDS: usize = 5;
/// Relative difference under which an earlier variant is kept.
pub const CALIBRATION_TIE: f64 = 0.03;

/// How a variant was chosen for one family on one instruction set.
#[derive(Clone, Debug)]
pub struct Choice {
    pub variant: Variant,
    /// Nanoseconds per sample of each of `Variant::ALL`, as calibrated (empty where
    /// `LITTLE_PLANET_KERNEL` named the variant).
    pub ns_per_sample: Vec<f64>,
    /// Whether `LITTLE_PLANET_KERNEL` named it.
    pub forced: bool,
}

thread_local! {
    static OVERRIDE: std::cell::Cell<Option<Variant>> = const { std::cell::Cell::new(None) };
}

/// Runs `f` with this thread's simplex kernels on `variant` (for tests and benchmarks:
/// work that rayon spreads to other threads uses the chosen one).
pub fn with_variant<T>(variant: Variant, f: impl FnOnce() -> T) -> T {
    let before = OVERRIDE.with(|o| o.replace(Some(variant)));
    let out = f();
    OVERRIDE.with(|o| o.set(before));
    out
}

/// `LITTLE_PLANET_KERNEL`'s variant, or why it is ignored.
pub fn forced() -> Option<Result<Variant, String>> {
    static FORCED: OnceLock<Option<Result<Variant, String>>> = OnceLock::new();
    FORCED
        .get_or_init(|| {
            std::env::var("LITTLE_PLANET_KERNEL").ok().map(|v| {
                v.parse().map_err(|allowed| {
                    format!("LITTLE_PLANET_KERNEL={v:?} is ignored: it must be {allowed}")
                })
            })
        })
        .clone()
}

/// The choice for `family` on `isa` (which the CPU must have), calibrated on first use.
pub fn choice(isa: Isa, family: Family) -> &'static Choice {
    const ISAS: usize = Isa::ALL.len();
    static CHOICES: [[OnceLock<Choice>; 2]; ISAS] =
        [const { [const { OnceLock::new() }; 2] }; ISAS];
    let i = isa.index();
    let f = match family {
        Family::Simplex3 => 0,
        Family::Simplex4 => 1,
    };
    CHOICES[i][f].get_or_init(|| match forced() {
        Some(Ok(variant)) => Choice {
            variant,
            ns_per_sample: Vec::new(),
            forced: true,
        },
        _ => calibrate(isa, family),
    })
}

/// The variant `family` runs on this thread now.
pub fn chosen(family: Family) -> Variant {
    OVERRIDE
        .with(|o| o.get())
        .unwrap_or_else(|| choice(isa(), family).variant)
}

/// Runs `f`, whose kernels are of `family`, on [`isa`] as the [`chosen`] variant.
#[inline]
pub(crate) fn run_chosen<F: LaneFn>(family: Family, f: F) -> F::Output {
    dispatch_variant(isa(), chosen(family), f)
}

/// WebAssembly has no clock without the host's (`Instant` panics there): the default.
#[cfg(target_arch = "wasm32")]
fn calibrate(_: Isa, _: Family) -> Choice {
    Choice {
        variant: Variant::DEFAULT,
        ns_per_sample: Vec::new(),
        forced: false,
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn calibrate(isa: Isa, family: Family) -> Choice {
    let n = CALIBRATION_SAMPLES;
    let [x, y, z, w] = [11, 12, 13, 14].map(|s| map::sample_coords(n, s, 30.0));
    let mut out = vec![0.0f32; n];
    let mut best = [f64::INFINITY; 4];
    for round in 0..=CALIBRATION_ROUNDS {
        for (k, &v) in Variant::ALL.iter().enumerate() {
            let t = Instant::now();
            match family {
                Family::Simplex3 => map::snoise3_on(isa, v, [&x, &y, &z], &mut out),
                Family::Simplex4 => map::snoise4_on(isa, v, [&x, &y, &z, &w], &mut out),
            }
            std::hint::black_box(&mut out);
            // Round 0 warms the caches and the table; it is not counted.
            if round > 0 {
                best[k] = best[k].min(t.elapsed().as_secs_f64());
            }
        }
    }
    let mut pick = 0;
    for k in 1..best.len() {
        if best[k] < best[pick] * (1.0 - CALIBRATION_TIE) {
            pick = k;
        }
    }
    Choice {
        variant: Variant::ALL[pick],
        ns_per_sample: best.iter().map(|s| s * 1e9 / n as f64).collect(),
        forced: false,
    }
}
