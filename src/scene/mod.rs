//! The original's scene around the shells: the light, the camera and the clock. Plain
//! constants and plain data, read by the shells, the exporters, the renderer and the
//! viewer alike (`MODEL.md`, "Scene").

mod orbit;

pub use orbit::OrbitCamera;

/// The original's light position `L`: a white point light, and the sun sphere's centre.
pub const LIGHT_POSITION: [f32; 3] = [10000.0, 5000.0, 5000.0];

/// The light's position for `params`: [`LIGHT_POSITION`] turned `sun_azimuth` degrees about
/// +Y (from +X towards -Z); at 0 the original's, bit for bit.
pub fn light_position(params: &crate::Params) -> [f32; 3] {
    if params.sun_azimuth == 0.0 {
        return LIGHT_POSITION;
    }
    let (s, c) = (params.sun_azimuth as f64).to_radians().sin_cos();
    let [x, y, z] = LIGHT_POSITION.map(f64::from);
    [(c * x + s * z) as f32, y as f32, (c * z - s * x) as f32]
}

/// The original's camera position, looking at the origin.
pub const CAMERA_POSITION: [f32; 3] = [0.0, 0.0, 1000.0];
/// The original camera's distance from the origin.
pub(crate) const CAMERA_DISTANCE: f32 = CAMERA_POSITION[2];
/// The original's vertical field of view, in degrees.
pub const CAMERA_FOV_Y_DEG: f32 = 75.0;
/// The original's near and far planes.
pub(crate) const CAMERA_NEAR: f32 = 1.0;
pub(crate) const CAMERA_FAR: f32 = 100000.0;

/// The orbit camera's distance range: from twice the near plane to half the far plane, so
/// the planet is never clipped (OrbitControls' zoom stops there; `--distance` allows the
/// same).
pub const MIN_DISTANCE: f32 = CAMERA_NEAR * 2.0;
pub const MAX_DISTANCE: f32 = CAMERA_FAR / 2.0;
/// The orbit camera's elevation limit, degrees (OrbitControls keeps the camera off the
/// poles); `--pitch` allows the same.
pub const MAX_PITCH_DEG: f32 = 89.9;

/// The largest image side accepted anywhere (renders, the `.blend`'s render size).
pub const MAX_IMAGE_SIDE: u32 = 8192;

/// How fast the original's time `tau` runs: 4 per second of wall time (its render loop
/// added 0.0625 at 64 frames a second).
pub const TAU_PER_SECOND: f32 = 4.0;
