//! Small meshes and helpers shared by the scenes: an aircraft, boxes, body axes, a
//! floor's grid.

use super::{Arrow, Color, Mesh, Polyline};
use glam::{DQuat, DVec3};

/// Colours of the x, y, z axes (red, green, blue, softened for projectors).
pub const AXIS_COLORS: [Color; 3] = [Color::rgb(222, 72, 66), Color::rgb(76, 178, 88), Color::rgb(70, 120, 225)];

/// A mesh builder collecting flat-shaded triangles.
#[derive(Debug, Default, Clone)]
pub struct MeshBuilder {
    positions: Vec<DVec3>,
    normals: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

impl MeshBuilder {
    /// Adds one flat triangle (counter-clockwise seen from outside).
    pub fn triangle(&mut self, a: DVec3, b: DVec3, c: DVec3) {
        let n = (b - a).cross(c - a).normalize_or_zero();
        let i = self.positions.len() as u32;
        self.positions.extend([a, b, c]);
        self.normals.extend([n, n, n]);
        self.triangles.push([i, i + 1, i + 2]);
    }

    /// Adds a flat quad `a b c d` (counter-clockwise).
    pub fn quad(&mut self, a: DVec3, b: DVec3, c: DVec3, d: DVec3) {
        self.triangle(a, b, c);
        self.triangle(a, c, d);
    }

    /// Adds a quad `a b c d` (counter-clockwise) of a smooth surface, with the
    /// surface's unit normal at each corner (on the counter-clockwise side), so that
    /// a curved surface cut into quads shades without facets.
    pub fn smooth_quad(&mut self, corners: [DVec3; 4], normals: [DVec3; 4]) {
        let i = self.positions.len() as u32;
        self.positions.extend(corners);
        self.normals.extend(normals);
        self.triangles.extend([[i, i + 1, i + 2], [i, i + 2, i + 3]]);
    }

    /// Adds an axis-aligned box with the given centre and half extents.
    pub fn cuboid(&mut self, center: DVec3, half: DVec3) {
        let p = |sx: f64, sy: f64, sz: f64| center + DVec3::new(sx * half.x, sy * half.y, sz * half.z);
        // +x, −x, +y, −y, +z, −z faces
        self.quad(p(1., -1., -1.), p(1., 1., -1.), p(1., 1., 1.), p(1., -1., 1.));
        self.quad(p(-1., 1., -1.), p(-1., -1., -1.), p(-1., -1., 1.), p(-1., 1., 1.));
        self.quad(p(1., 1., -1.), p(-1., 1., -1.), p(-1., 1., 1.), p(1., 1., 1.));
        self.quad(p(-1., -1., -1.), p(1., -1., -1.), p(1., -1., 1.), p(-1., -1., 1.));
        self.quad(p(-1., -1., 1.), p(1., -1., 1.), p(1., 1., 1.), p(-1., 1., 1.));
        self.quad(p(-1., 1., -1.), p(1., 1., -1.), p(1., -1., -1.), p(-1., -1., -1.));
    }

    /// Adds a closed prism around the x axis from `x0` to `x1` with radii `r0`, `r1`
    /// (`sides` faces), for fuselages and rods.
    pub fn prism_x(&mut self, x0: f64, x1: f64, r0: f64, r1: f64, sides: usize) {
        let ring = |x: f64, r: f64, k: usize| {
            let a = k as f64 * std::f64::consts::TAU / sides as f64;
            DVec3::new(x, r * a.cos(), r * a.sin())
        };
        for k in 0..sides {
            let (a0, a1) = (ring(x0, r0, k), ring(x0, r0, k + 1));
            let (b0, b1) = (ring(x1, r1, k), ring(x1, r1, k + 1));
            self.quad(a0, b0, b1, a1);
            self.triangle(DVec3::new(x1, 0.0, 0.0), b1, b0);
            self.triangle(DVec3::new(x0, 0.0, 0.0), a0, a1);
        }
    }

    /// The finished mesh, placed by `rotation` and `translation`.
    #[must_use]
    pub fn build(self, color: Color, rotation: DQuat, translation: DVec3) -> Mesh {
        Mesh {
            positions: self.positions,
            normals: self.normals,
            triangles: self.triangles,
            color,
            world_from_body_rotation: rotation,
            world_from_body_translation: translation,
        }
    }
}

/// A simple aircraft in its body frame: nose along +x, right wing along −y, fin
/// along +z, about 2 units long (scaled by `scale`).
#[must_use]
pub fn aircraft(scale: f64, color: Color, rotation: DQuat, translation: DVec3) -> Mesh {
    let mut m = MeshBuilder::default();
    let s = scale;
    m.prism_x(-0.9 * s, 0.7 * s, 0.12 * s, 0.11 * s, 10);
    m.prism_x(0.7 * s, 1.05 * s, 0.11 * s, 0.02 * s, 10);
    // wings: a flat box swept slightly back
    m.cuboid(DVec3::new(0.05 * s, 0.0, 0.0), DVec3::new(0.22 * s, 0.95 * s, 0.025 * s));
    // tail plane and fin
    m.cuboid(DVec3::new(-0.78 * s, 0.0, 0.0), DVec3::new(0.12 * s, 0.36 * s, 0.02 * s));
    m.cuboid(DVec3::new(-0.78 * s, 0.0, 0.22 * s), DVec3::new(0.12 * s, 0.02 * s, 0.22 * s));
    m.build(color, rotation, translation)
}

/// The three body axes as arrows of length `len` from `origin`, turned by `rotation`.
#[must_use]
pub fn body_axes(rotation: DQuat, origin: DVec3, len: f64, tube_radius: f64) -> Vec<Arrow> {
    (0..3)
        .map(|k| Arrow { origin, vector: rotation * (DVec3::AXES[k] * len), color: AXIS_COLORS[k], tube_radius })
        .collect()
}

/// A subtle floor: the lines x = k and y = k (k whole) of the rectangle |x| ≤ `half_x`,
/// |y| ≤ `half_y` in the plane z = `z`, translucent, so that things standing on it
/// read as standing somewhere.
#[must_use]
pub fn floor_grid(half_x: u32, half_y: u32, z: f64) -> Vec<Polyline> {
    let (hx, hy) = (f64::from(half_x), f64::from(half_y));
    let line = |a: DVec3, b: DVec3| Polyline::new(vec![a, b], FLOOR_COLOR, 0.008);
    let across = (-i64::from(half_x)..=i64::from(half_x))
        .map(|k| k as f64)
        .map(|x| line(DVec3::new(x, -hy, z), DVec3::new(x, hy, z)));
    let along = (-i64::from(half_y)..=i64::from(half_y))
        .map(|k| k as f64)
        .map(|y| line(DVec3::new(-hx, y, z), DVec3::new(hx, y, z)));
    across.chain(along).collect()
}

/// The floor grid's colour: light, and mostly transparent.
const FLOOR_COLOR: Color = Color([110, 115, 130, 30]);
