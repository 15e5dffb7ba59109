//! An orbit camera a person drives with the mouse: drag to orbit, scroll or pinch
//! to zoom, right- or shift-drag to pan. The elevation is clamped short of the
//! poles, so the picture never flips over.

use crate::render::Camera;
use glam::DVec3;

/// Highest elevation the orbit reaches (radians): 89°, short of the pole where the
/// up direction would flip.
pub const MAX_ELEVATION_RAD: f64 = 89.0 * std::f64::consts::PI / 180.0;

/// Azimuth, elevation and distance about a target.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OrbitCamera {
    /// The point orbited.
    pub target: DVec3,
    /// Azimuth from +x toward +y (radians).
    pub azimuth_rad: f64,
    /// Elevation from the xy plane (radians), within ±[`MAX_ELEVATION_RAD`].
    pub elevation_rad: f64,
    /// Distance from the target (scene units).
    pub distance: f64,
}

impl OrbitCamera {
    /// The azimuth in degrees within [−180, 180), as `--camera` and `[camera]` write it.
    ///
    /// ```
    /// use versor::app::OrbitCamera;
    /// let o = OrbitCamera { target: glam::DVec3::ZERO, azimuth_rad: 1.5 * std::f64::consts::PI, elevation_rad: 0.0, distance: 5.0 };
    /// assert!((o.azimuth_deg() + 90.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn azimuth_deg(&self) -> f64 {
        (self.azimuth_rad.to_degrees() + 180.0).rem_euclid(360.0) - 180.0
    }

    /// The orbit that reproduces a camera looking at its target.
    #[must_use]
    pub fn from_camera(camera: &Camera) -> Self {
        let (azimuth_rad, elevation_rad, distance) = camera.to_orbit();
        Self {
            target: camera.target,
            azimuth_rad,
            elevation_rad: elevation_rad.clamp(-MAX_ELEVATION_RAD, MAX_ELEVATION_RAD),
            distance,
        }
    }

    /// The render camera.
    #[must_use]
    pub fn to_camera(&self) -> Camera {
        Camera::orbit(self.target, self.azimuth_rad, self.elevation_rad, self.distance)
    }

    /// Orbits by a mouse drag of `dx`, `dy` points: a full turn per 720 points
    /// across, elevation clamped.
    pub fn orbit(&mut self, dx: f64, dy: f64) {
        let per_point = std::f64::consts::TAU / 720.0;
        self.azimuth_rad = (self.azimuth_rad - dx * per_point).rem_euclid(std::f64::consts::TAU);
        self.elevation_rad = (self.elevation_rad + dy * per_point).clamp(-MAX_ELEVATION_RAD, MAX_ELEVATION_RAD);
    }

    /// Zooms by a factor (> 1 moves closer), keeping the distance in [0.5, 200].
    pub fn zoom(&mut self, factor: f64) {
        if factor.is_finite() && factor > 0.0 {
            let (near, far) = crate::render::camera::DISTANCE_RANGE;
            self.distance = (self.distance / factor).clamp(near, far);
        }
    }

    /// Pans the target by a drag of `dx`, `dy` points in a view `height_points`
    /// tall, so that the point under the mouse follows it.
    pub fn pan(&mut self, dx: f64, dy: f64, height_points: f64) {
        let cam = self.to_camera();
        let forward = (cam.target - cam.eye).normalize();
        let right = forward.cross(DVec3::Z).normalize_or(DVec3::X);
        let up = right.cross(forward);
        let units_per_point = 2.0 * self.distance * (0.5 * cam.fov_y_rad).tan() / height_points.max(1.0);
        self.target += (-right * dx + up * dy) * units_per_point;
        // (as far as a scene file's [camera] target may lie, so that a view saved
        // with Ctrl+S loads again)
        let limit = crate::scene::params::bounds::CAMERA_TARGET_REACH;
        self.target = self.target.clamp(DVec3::splat(-limit), DVec3::splat(limit));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dragging_past_the_pole_stops_at_the_clamp() {
        let mut o = OrbitCamera { target: DVec3::ZERO, azimuth_rad: 0.0, elevation_rad: 0.0, distance: 5.0 };
        o.orbit(0.0, 10_000.0);
        assert_eq!(o.elevation_rad, MAX_ELEVATION_RAD);
        // the eye stays on the same side: no flip of the view's up direction
        let cam = o.to_camera();
        assert!(cam.eye.z > 0.0 && (cam.eye - cam.target).length() - 5.0 < 1e-9);
    }

    #[test]
    fn a_camera_survives_the_round_trip() {
        let cam = Camera::orbit(DVec3::new(0.5, 0.0, 0.0), 0.7, 0.3, 6.0);
        let back = OrbitCamera::from_camera(&cam).to_camera();
        assert!((back.eye - cam.eye).length() < 1e-12);
    }

    #[test]
    fn panning_moves_the_target_in_the_image_plane() {
        let mut o = OrbitCamera { target: DVec3::ZERO, azimuth_rad: 0.0, elevation_rad: 0.0, distance: 5.0 };
        o.pan(100.0, 0.0, 500.0);
        // looking along −x with z up, a drag to the right moves the target along −y... toward the left of the image
        assert!(o.target.x.abs() < 1e-12 && o.target.z.abs() < 1e-12 && o.target.y != 0.0);
    }
}
