//! A look-at perspective camera.

use glam::{DVec3, Mat4, Vec3};

/// Nearest and farthest an orbiting camera goes from its target, in scene units
/// (the unit sphere has radius 1): the window's zoom and `--camera`'s distance.
pub const DISTANCE_RANGE: (f64, f64) = crate::scene::params::bounds::CAMERA_DISTANCE;

/// The near clipping plane's distance from the eye over the eye's distance from the
/// target: nothing nearer than this is drawn. Small, because the scenes' content can
/// pass close by the eye (random Hopf fibers fill space): a near plane at 15 % cut
/// foreground tubes of 10,000 fibers open in the middle of the picture.
pub const NEAR_FRACTION: f32 = 0.02;

/// A perspective camera looking at `target` from `eye`, z up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Camera position.
    pub eye: DVec3,
    /// The point looked at.
    pub target: DVec3,
    /// Vertical field of view (radians).
    pub fov_y_rad: f64,
}

impl Camera {
    /// A camera at `distance` from `target` in the direction of azimuth and elevation
    /// (radians; azimuth from +x toward +y, elevation from the xy plane).
    #[must_use]
    pub fn orbit(target: DVec3, azimuth_rad: f64, elevation_rad: f64, distance: f64) -> Self {
        let dir = DVec3::new(
            elevation_rad.cos() * azimuth_rad.cos(),
            elevation_rad.cos() * azimuth_rad.sin(),
            elevation_rad.sin(),
        );
        Self { eye: target + dir * distance, target, fov_y_rad: crate::scene::VIEW_FOV_Y_DEG.to_radians() }
    }

    /// Azimuth, elevation (radians) and distance of the eye about the target.
    #[must_use]
    pub fn to_orbit(&self) -> (f64, f64, f64) {
        let d = self.eye - self.target;
        let dist = d.length();
        (d.y.atan2(d.x), (d.z / dist).clamp(-1.0, 1.0).asin(), dist)
    }

    /// The camera a scene view asks for.
    #[must_use]
    pub fn for_view(view: &crate::scene::View) -> Self {
        let d = view.eye_direction.normalize();
        Self {
            eye: view.target + d * view.eye_distance,
            target: view.target,
            fov_y_rad: crate::scene::VIEW_FOV_Y_DEG.to_radians(),
        }
    }

    /// The camera `view` asks for, moved to azimuth `azimuth_deg` and elevation
    /// `elevation_deg` (degrees) about the same target, at `distance` or, without
    /// one, the view's own: what `--camera AZ,EL[,DIST]` asks for.
    ///
    /// ```
    /// # use versor::render::Camera;
    /// # use versor::scene::{build, SceneDoc};
    /// let view = &build(&SceneDoc::load("gimbal").unwrap(), 0.0).views[0];
    /// let c = Camera::for_view_from(view, 90.0, 0.0, None);
    /// assert!((c.eye - c.target).normalize().abs_diff_eq(glam::DVec3::Y, 1e-12));
    /// assert!(((c.eye - c.target).length() - view.eye_distance).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn for_view_from(
        view: &crate::scene::View,
        azimuth_deg: f64,
        elevation_deg: f64,
        distance: Option<f64>,
    ) -> Self {
        let own = Self::for_view(view);
        let distance = distance.unwrap_or_else(|| own.to_orbit().2);
        Self::orbit(own.target, azimuth_deg.to_radians(), elevation_deg.to_radians(), distance)
    }

    /// The view-projection matrix for an aspect ratio (width / height), depth in
    /// [0, 1] (wgpu convention).
    #[must_use]
    pub fn view_proj(&self, aspect: f64) -> Mat4 {
        let eye = self.eye.as_vec3();
        let target = self.target.as_vec3();
        let forward = (target - eye).normalize_or_zero();
        // near-vertical views: pick another up so that look_at stays defined
        let up = if forward.cross(Vec3::Z).length() < 1e-4 { Vec3::Y } else { Vec3::Z };
        let view = Mat4::look_at_rh(eye, target, up);
        let dist = (self.eye - self.target).length() as f32;
        let proj = Mat4::perspective_rh(self.fov_y_rad as f32, aspect as f32, self.near_plane(), dist * 20.0 + 50.0);
        proj * view
    }

    /// The near clipping plane's distance from the eye: [`NEAR_FRACTION`] of the
    /// eye's distance from the target, at least 0.001.
    ///
    /// ```
    /// # use versor::render::Camera;
    /// # use glam::DVec3;
    /// let cam = Camera { eye: DVec3::new(0.0, -10.0, 0.0), target: DVec3::ZERO, fov_y_rad: 0.6 };
    /// assert!((cam.near_plane() - 0.2).abs() < 1e-6);
    /// ```
    #[must_use]
    pub fn near_plane(&self) -> f32 {
        ((self.eye - self.target).length() as f32 * NEAR_FRACTION).max(1e-3)
    }
}
