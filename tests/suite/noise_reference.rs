//! The noise against the reference values of the original GLSL (`tests/data/`, a copy of
//! the project's reference files with their README), row by row and bit for bit, as
//! README.md claims; and the analytic gradients against central differences.

#![allow(clippy::field_reassign_with_default)]

use little_planet::noise::{
    cnoise3, cnoise4, snoise3, snoise3_grad, snoise3_webgl, snoise4, snoise4_grad,
};
use std::path::PathBuf;

fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// Rows of a reference CSV, each coordinate parsed to f32 as the README asks.
fn rows(name: &str) -> Vec<Vec<f32>> {
    let text = std::fs::read_to_string(reference_dir().join(name)).unwrap();
    let rows: Vec<Vec<f32>> = text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse::<f32>().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 2000, "{name}: expected 2000 rows");
    rows
}

fn simplex_tol(p: &[f32]) -> f32 {
    1e-6 * (1.0 + p.iter().fold(0.0f32, |m, v| m.max(v.abs())))
}

/// Checks `f` against every row of `name`, bit for bit (which is within every tolerance
/// the reference README states, and more).
fn check(name: &str, dims: usize, f: impl Fn(&[f32]) -> f32) {
    for (i, r) in rows(name).iter().enumerate() {
        let (p, want) = (&r[..dims], r[dims]);
        let got = f(p);
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{name} row {}: {p:?} gave {got}, file {want}",
            i + 2
        );
    }
}

#[test]
fn snoise3_webgl_matches_every_row() {
    check("noise_snoise3.csv", 3, |p| {
        snoise3_webgl([p[0], p[1], p[2]])
    });
}

/// Mean of `f` over points `1e-4` away from `p` in six directions that leave the tie set:
/// the continuous value at `p`.
fn limit_around(f: impl Fn([f32; 3]) -> f32, p: [f32; 3]) -> f32 {
    let dirs = [
        [1.0, -1.0, 0.0],
        [-1.0, 1.0, 0.0],
        [0.0, 1.0, -1.0],
        [0.0, -1.0, 1.0],
        [1.0, 0.0, -1.0],
        [-1.0, 0.0, 1.0],
    ];
    let e = 1e-4f32;
    dirs.iter()
        .map(|d| f([p[0] + e * d[0], p[1] + e * d[1], p[2] + e * d[2]]))
        .sum::<f32>()
        / 6.0
}

/// `snoise3` is the original with its tie defect fixed. Off the tie set it equals the file
/// bit for bit. The tie set rows of the file are exactly its exact-integer rows; there the
/// fixed function gives the continuous value (the limit of its values just off the tie),
/// which the file's (the original's) does not. The reference README says that value is 0:
/// that holds at the integer points that are vertices of the simplex lattice (coordinate
/// sum divisible by 3, where `x0 = 0`), and the test checks it there; at the other integer
/// points `x0 = (1/3, 1/3, 1/3)` or `(2/3, 2/3, 2/3)` lies on a cell's diagonal, where two
/// corners' kernels still reach it, so the continuous value is not 0.
#[test]
fn snoise3_matches_off_the_tie_and_is_continuous_on_it() {
    let (mut lattice, mut vertices) = (0, 0);
    for (i, r) in rows("noise_snoise3.csv").iter().enumerate() {
        let p = [r[0], r[1], r[2]];
        let got = snoise3(p);
        let tol = simplex_tol(&p);
        if p.iter().all(|c| c.fract() == 0.0) {
            lattice += 1;
            let limit = limit_around(snoise3, p);
            assert!(
                (got - limit).abs() < 5e-3,
                "row {}: {p:?} gave {got}, limit {limit}",
                i + 2
            );
            // The original jumps there.
            assert!(
                (r[3] - limit).abs() > 5e-3,
                "row {}: the file is continuous at {p:?}",
                i + 2
            );
            if (p[0] + p[1] + p[2]).rem_euclid(3.0) == 0.0 {
                vertices += 1;
                assert!(
                    got.abs() <= tol,
                    "row {}: lattice vertex {p:?} gave {got}",
                    i + 2
                );
            }
        } else {
            assert_eq!(
                got.to_bits(),
                r[3].to_bits(),
                "row {}: {p:?} gave {got}, file {}",
                i + 2,
                r[3]
            );
        }
    }
    assert!((72..=79).contains(&lattice), "{lattice} exact-integer rows");
    assert!(
        vertices > 10,
        "only {vertices} simplex lattice vertices among the rows"
    );
}

/// On the main diagonal (all of it in the tie set) the fixed function is continuous.
#[test]
fn snoise3_is_continuous_on_the_diagonal() {
    for k in 0..200 {
        let t = -7.3 + 0.0731 * k as f32;
        let p = [t, t, t];
        let v = snoise3(p);
        assert!((v - limit_around(snoise3, p)).abs() < 5e-3, "jump at {p:?}");
    }
    // The original jumps there: at the origin it is -0.412, not 0.
    assert!((snoise3_webgl([0.0; 3]) + 0.4121988).abs() < 1e-6);
    assert!(snoise3([0.0; 3]).abs() < 1e-6);
}

#[test]
fn snoise4_matches_every_row() {
    check("noise_snoise4.csv", 4, |p| {
        snoise4([p[0], p[1], p[2], p[3]])
    });
}

#[test]
fn cnoise3_matches_every_row() {
    check("noise_cnoise3.csv", 3, |p| cnoise3([p[0], p[1], p[2]]));
}

#[test]
fn cnoise4_matches_every_row() {
    check("noise_cnoise4.csv", 4, |p| {
        cnoise4([p[0], p[1], p[2], p[3]])
    });
}

#[test]
fn ground_elevation_matches_every_row() {
    // The loop the paper prints and the final shader ran: octave k at s k.
    let mut params = little_planet::Params::default();
    params.octaves = little_planet::Octaves::Listing;
    let ground = little_planet::shells::GroundField::new(&params);
    check("ground_elevation.csv", 3, |p| {
        ground.elevation([p[0], p[1], p[2]])
    });
}

/// The figures' terrain (octave k at s / k, the default) against the reference's three
/// parameter sets, bit for bit.
#[test]
fn figures_elevation_matches_every_row() {
    let text =
        std::fs::read_to_string(reference_dir().join("ground_elevation_figures.csv")).unwrap();
    let mut sets = std::collections::BTreeSet::new();
    let mut n = 0;
    for (i, line) in text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .enumerate()
    {
        let r: Vec<f32> = line.split(',').map(|v| v.trim().parse().unwrap()).collect();
        let mut params = little_planet::Params::default();
        assert_eq!(
            params.octaves,
            little_planet::Octaves::Figures,
            "the default"
        );
        params.altitude = r[3];
        params.surface_intensity = r[4];
        params.noise_offset = r[5];
        sets.insert([r[3], r[4], r[5]].map(f32::to_bits));
        let got = little_planet::shells::GroundField::new(&params).elevation([r[0], r[1], r[2]]);
        assert_eq!(
            got.to_bits(),
            r[6].to_bits(),
            "row {}: {:?} gave {got}, file {}",
            i + 2,
            &r[..6],
            r[6]
        );
        n += 1;
    }
    assert_eq!((n, sets.len()), (6000, 3));
}

/// Central difference of `f` along `axis` with step `h`, in f64 of the f32 values.
fn central<const N: usize>(f: &impl Fn([f32; N]) -> f32, p: [f32; N], axis: usize, h: f32) -> f64 {
    let (mut a, mut b) = (p, p);
    a[axis] += h;
    b[axis] -= h;
    (f(a) as f64 - f(b) as f64) / (a[axis] as f64 - b[axis] as f64)
}

fn test_points<const N: usize>(count: usize, scale: f32) -> Vec<[f32; N]> {
    // A small deterministic LCG: no test dependency needed for random points.
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0) * scale
    };
    (0..count).map(|_| [(); N].map(|_| next())).collect()
}

/// The simplex containing `p`: the skewed cell and the order of the offset's components.
/// The noise is smooth inside a simplex but jumps by up to about 3e-3 across its faces
/// (the kernels reach 0.6 in squared distance, past the simplex: reference README,
/// pitfall 3), so a difference quotient is only meaningful inside one.
fn simplex_of<const N: usize>(p: [f32; N]) -> ([i64; N], Vec<bool>) {
    let (f, g) = if N == 3 {
        (1.0 / 3.0, 1.0 / 6.0)
    } else {
        (0.309_016_994_374_947_5, 0.138_196_601_125_011)
    };
    let s = p.iter().map(|&v| v as f64).sum::<f64>() * f;
    let i = p.map(|v| (v as f64 + s).floor());
    let t = i.iter().sum::<f64>() * g;
    let x0: Vec<f64> = (0..N).map(|k| p[k] as f64 - i[k] + t).collect();
    let mut order = Vec::new();
    for a in 0..N {
        for b in a + 1..N {
            order.push(x0[a] >= x0[b]);
        }
    }
    (i.map(|v| v as i64), order)
}

/// The analytic gradient against central differences taken inside one simplex.
fn check_gradient<const N: usize>(
    f: impl Fn([f32; N]) -> f32,
    g: impl Fn([f32; N]) -> (f32, [f32; N]),
) {
    // Coordinates within +-4 keep the f32 rounding of the noise (about |grad| * ulp(4) =
    // 1.5e-6) small against the step: it adds at most ~4e-4 to a difference quotient.
    let points = test_points::<N>(4000, 4.0);
    let h = 2e-3f32;
    let mut skipped = 0;
    for &p in &points {
        let (v, grad) = g(p);
        assert_eq!(
            v.to_bits(),
            f(p).to_bits(),
            "the gradient's value differs from the noise at {p:?}"
        );
        for a in 0..N {
            let (mut lo, mut hi) = (p, p);
            lo[a] -= h;
            hi[a] += h;
            if simplex_of(lo) != simplex_of(p) || simplex_of(hi) != simplex_of(p) {
                skipped += 1;
                continue;
            }
            let d = central(&f, p, a, h);
            let err = (grad[a] as f64 - d).abs();
            assert!(
                err < 1e-3 + 1e-4 * d.abs(),
                "d/dx{a} at {p:?}: analytic {} vs differences {d}",
                grad[a]
            );
        }
    }
    assert!(
        skipped < points.len() * N / 10,
        "{skipped} derivatives skipped at simplex faces"
    );
    eprintln!(
        "{skipped} of {} derivatives skipped at simplex faces",
        points.len() * N
    );
}

#[test]
fn snoise3_gradient_matches_central_differences() {
    check_gradient(snoise3, snoise3_grad);
}

#[test]
fn snoise4_gradient_matches_central_differences() {
    check_gradient(snoise4, snoise4_grad);
}
