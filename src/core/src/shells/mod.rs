//! The planet's shells, displaced on the CPU as `MODEL.md` states: each shell is a
//! field (a pure function of the parameters giving displacement, gradient and colour at a
//! base point, one file each), evaluated over a base sphere in parallel chunks
//! (`displace`) and given its normals by [`build()`], the one place each shell's normal
//! rule is written.

mod animate;
mod atmosphere;
mod build;
mod clouds;
pub mod craters;
pub(crate) mod field;
pub mod gas;
mod ground;
pub mod lights;
mod looping;
pub mod rings;
mod sun;
mod water;

use crate::params::Params;

pub use animate::Animator;
pub use build::{ShellBuffers, build, build_into};
pub use clouds::CloudField;
pub use field::{RadialField, Sample, exact_normal};
pub use field::{Samples, displace_ground, sample_points};
pub use ground::BAND_ALTITUDE;
pub use ground::{Biome, GroundField, OCTAVE_WEIGHTS, OCTAVES, palette};
pub use looping::TimeInputs;
pub use water::WaterField;

/// The planet radius `R` of the original.
pub const PLANET_RADIUS: f32 = 300.0;
/// The cloud shell's base radius, `R + 50`.
pub const CLOUD_RADIUS: f32 = PLANET_RADIUS + 50.0;
/// The noise-space offset a seed adds to a shell's noise input: 0 for seed 0 (the
/// original), otherwise each component a multiple of 1/64 in [0, 100), from a SplitMix64
/// hash of the seed and the shell's number. Offsets stay small so the f32 noise keeps its
/// precision (the reference tolerance grows with |coordinate|).
pub(crate) fn seed_offset<const N: usize>(seed: u32, shell: u64) -> [f32; N] {
    if seed == 0 {
        return [0.0; N];
    }
    let mut rng = SplitMix((seed as u64) << 8 | shell);
    std::array::from_fn(|_| (rng.next() % 6400) as f32 / 64.0)
}

/// The axial tilt (`axial_tilt`): a rotation about +X that leans the north pole (+Y)
/// towards +Z (the original camera, so that the rings open towards it), applied to every shell but the sun after it is built. `None` at 0, where
/// the meshes are the untilted ones, bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tilt {
    pub cos: f32,
    pub sin: f32,
}

impl Tilt {
    pub fn of(params: &Params) -> Option<Tilt> {
        (params.axial_tilt != 0.0).then(|| {
            let (s, c) = (params.axial_tilt as f64).to_radians().sin_cos();
            Tilt {
                cos: c as f32,
                sin: s as f32,
            }
        })
    }

    /// The tilted point or vector: `(x, c y - s z, s y + c z)`.
    #[inline]
    pub fn apply(self, v: [f32; 3]) -> [f32; 3] {
        let (c, s) = (self.cos, self.sin);
        [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]]
    }

    /// The untilted point or vector (the inverse of [`Tilt::apply`]).
    #[inline]
    pub fn undo(self, v: [f32; 3]) -> [f32; 3] {
        let (c, s) = (self.cos, self.sin);
        [v[0], c * v[1] + s * v[2], c * v[2] - s * v[1]]
    }
}

/// SplitMix64: the seed offsets' and the crater catalogue's generator.
pub(crate) struct SplitMix(pub(crate) u64);

impl SplitMix {
    pub(crate) fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 bits.
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}
