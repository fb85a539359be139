//! The original's camera and its orbit controls (Three.js `PerspectiveCamera` and
//! `OrbitControls`): plain data, and pure functions of it.

use glam::{Mat4, Vec3};

use super::{
    CAMERA_DISTANCE, CAMERA_FAR as FAR, CAMERA_FOV_Y_DEG as FOV_Y_DEG, CAMERA_NEAR as NEAR,
    MAX_DISTANCE, MAX_PITCH_DEG, MIN_DISTANCE,
};

/// OrbitControls' zoom speed in the original: each wheel step scales the distance by
/// `0.95^ZOOM_SPEED`.
pub(crate) const ZOOM_SPEED: f32 = 0.1;

/// An orbit camera: a target point, a distance from it and two angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Rotation about +Y, degrees; 0 looks along -Z (the original's view).
    pub yaw_deg: f32,
    /// Elevation above the XZ plane, degrees, within ±89.9.
    pub pitch_deg: f32,
    /// Distance from the target.
    pub distance: f32,
    /// The point the camera looks at (moved by panning).
    pub target: Vec3,
}

impl Default for OrbitCamera {
    /// The original's camera: at (0, 0, 1000) looking at the origin.
    fn default() -> Self {
        OrbitCamera {
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            distance: CAMERA_DISTANCE,
            target: Vec3::ZERO,
        }
    }
}

impl OrbitCamera {
    /// The camera position.
    pub(crate) fn eye(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_deg.to_radians(), self.pitch_deg.to_radians());
        self.target
            + self.distance
                * Vec3::new(
                    pitch.cos() * yaw.sin(),
                    pitch.sin(),
                    pitch.cos() * yaw.cos(),
                )
    }

    /// World to clip space for a `width / height` viewport (wgpu depth 0..1).
    pub(crate) fn view_proj(&self, aspect: f32) -> Mat4 {
        // wgpu's clip space: NDC z in 0..1 and y up, glam's "directx" convention.
        let proj =
            glam::camera::rh::proj::directx::perspective(FOV_Y_DEG.to_radians(), aspect, NEAR, FAR);
        proj * glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y)
    }

    /// Left drag by `(dx, dy)` pixels in a viewport `height` pixels high, as OrbitControls
    /// rotates: a drag across the full height turns the camera by 360 degrees.
    pub fn rotate(&mut self, dx: f32, dy: f32, height: f32) {
        let per_px = 360.0 / height.max(1.0);
        self.yaw_deg = (self.yaw_deg - dx * per_px).rem_euclid(360.0);
        self.pitch_deg = (self.pitch_deg + dy * per_px).clamp(-MAX_PITCH_DEG, MAX_PITCH_DEG);
    }

    /// Right drag by `(dx, dy)` pixels: moves the target in the view plane so the point
    /// under the cursor follows it at the target's depth.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32) {
        let eye = self.eye();
        let forward = (self.target - eye).normalize();
        let right = forward.cross(Vec3::Y).normalize();
        let up = right.cross(forward);
        let per_px = 2.0 * self.distance * (FOV_Y_DEG.to_radians() / 2.0).tan() / height.max(1.0);
        self.target += (-dx * right + dy * up) * per_px;
    }

    /// `steps` wheel steps (positive: towards the target), at the original's zoom speed.
    pub fn zoom(&mut self, steps: f32) {
        let scale = 0.95f32.powf(ZOOM_SPEED);
        self.distance = (self.distance * scale.powf(steps)).clamp(MIN_DISTANCE, MAX_DISTANCE);
    }

    /// Where world point `p` lands, in pixels from the top-left of a `width x height`
    /// image, or `None` behind the camera.
    pub fn project(&self, p: Vec3, width: f32, height: f32) -> Option<(f32, f32)> {
        let clip = self.view_proj(width / height) * p.extend(1.0);
        (clip.w > 0.0).then(|| {
            let ndc = clip.truncate() / clip.w;
            ((ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_camera_is_the_originals() {
        let c = OrbitCamera::default();
        assert!((c.eye() - Vec3::new(0.0, 0.0, 1000.0)).length() < 1e-3);
        let (x, y) = c.project(Vec3::ZERO, 800.0, 600.0).unwrap();
        assert!((x - 400.0).abs() < 1e-3 && (y - 300.0).abs() < 1e-3);
        // +Y is up on screen, +X right.
        assert!(
            c.project(Vec3::new(0.0, 100.0, 0.0), 800.0, 600.0)
                .unwrap()
                .1
                < 300.0
        );
        assert!(
            c.project(Vec3::new(100.0, 0.0, 0.0), 800.0, 600.0)
                .unwrap()
                .0
                > 400.0
        );
    }

    #[test]
    fn controls_move_the_camera_as_orbit_controls_do() {
        let mut c = OrbitCamera::default();
        c.rotate(250.0, 0.0, 1000.0); // a quarter of the height: 90 degrees
        assert!((c.eye() - Vec3::new(-1000.0, 0.0, 0.0)).length() < 0.1);
        c.rotate(0.0, 1e6, 1000.0);
        assert!(c.pitch_deg <= 89.9);
        let mut z = OrbitCamera::default();
        z.zoom(10.0);
        assert!((z.distance - 1000.0 * 0.95f32.powf(1.0)).abs() < 0.01);
        let mut p = OrbitCamera::default();
        p.pan(100.0, 0.0, 1000.0);
        assert!(p.target.x < 0.0 && p.target.y.abs() < 1e-3);
    }
}
