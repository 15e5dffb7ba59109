//! shaders/splat.wgsl's keys found on the CPU, for a software adapter, whose compute
//! passes run the atomics lane by lane ([`super::Renderer::splat_on_cpu`]).

use super::{CircleRecord, SplatView};
use glam::Vec4;
use rayon::prelude::*;

/// The most memory the keys of [`splat_keys_on_cpu`]'s parts take together (each part
/// keeps a key a pixel of the view).
const SPLAT_KEYS_BYTES: usize = 64 << 20;

/// The lanes of shaders/splat.wgsl's workgroup, whose points [`splat_keys_on_cpu`]
/// steps along a circle as the shader's lanes do.
const SPLAT_LANES: u32 = 8;

/// The keys shaders/splat.wgsl keeps, a pixel of the view each (row by row from its
/// top left, 0 where no point fell), found on the CPU: the same points of the same
/// `records`, by the same f32 steps (each of the eight lanes turned on by eight
/// steps at a time), through the same view-projection `vp`, each pixel keeping the
/// largest key. The records are split among the cores, each keeping keys of its
/// own, and the keys merged by their max, which, like the shader's atomic max, is
/// the same whatever order the points come in.
pub(super) fn splat_keys_on_cpu(records: &[CircleRecord], vp: glam::Mat4, view: &SplatView) -> Vec<u32> {
    let [_, width, height, _] = view.bits_width;
    let len = width as usize * height as usize;
    // a part a core, but keys of at most SPLAT_KEYS_BYTES in all (a view of
    // 1920×1080 on 64 cores would hold 0.5 GB) and at least 64 records a part
    let parts =
        rayon::current_num_threads().min(SPLAT_KEYS_BYTES / (len * 4).max(1)).min(records.len().div_ceil(64)).max(1);
    let per_part = records.len().div_ceil(parts).max(1);
    records
        .par_chunks(per_part)
        .enumerate()
        .map(|(part, chunk)| {
            let mut keys = vec![0u32; len];
            for (k, c) in chunk.iter().enumerate() {
                // (the shader's index: the record's place among all of the view's, + 1)
                splat_one_on_cpu(&mut keys, c, (part * per_part + k) as u32 + 1, vp, view);
            }
            keys
        })
        .reduce_with(|mut a, b| {
            a.iter_mut().zip(b).for_each(|(x, y)| *x = (*x).max(y));
            a
        })
        .unwrap_or_else(|| vec![0; len])
}

/// One record's points into `keys` (see [`splat_keys_on_cpu`]): shaders/splat.wgsl's
/// `cs_main` for circle `index` − 1, its eight lanes side by side.
fn splat_one_on_cpu(keys: &mut [u32], c: &CircleRecord, index: u32, vp: glam::Mat4, view: &SplatView) {
    use glam::{IVec2, UVec2, Vec2, Vec3};
    use wide::{f32x8, i32x8};
    let [bits, width, height, _] = view.bits_width;
    let size = UVec2::new(width, height);
    let [near, far, _, _] = view.depth;
    // (common.wgsl's `splat_steps` and `splat_key`, shifting as WGSL does: by the
    // amount modulo 32)
    let steps = 1u32.wrapping_shl(32 - bits).wrapping_sub(1);
    let span = (far - near).max(1e-9);
    let key = |w: f32| {
        let t = ((w - near) / span).clamp(0.0, 1.0);
        (((1.0 - t) * steps as f32).round_ties_even() as u32).wrapping_shl(bits) | index
    };
    let out_of_depth = |clip: Vec4| clip.w <= 0.0 || clip.z < 0.0 || clip.z > clip.w;
    let to_pixels = |ndc: Vec2| (ndc * Vec2::new(0.5, -0.5) + 0.5) * Vec2::new(view.rect[2], view.rect[3]);
    let mut keep = |pixel: u32, key: u32| {
        let kept = &mut keys[pixel as usize];
        *kept = (*kept).max(key);
    };
    let [x, y, z, rad] = c.center_radius;
    let centre = vp * Vec4::new(x, y, z, 1.0);
    let points = c.pad[1].max(1);
    if rad == 0.0 {
        // a point: a disc of pixels about the sphere's front
        if out_of_depth(centre) {
            return;
        }
        let radius_px = f32::from_bits(c.lod);
        let middle = to_pixels(centre.truncate().truncate() / centre.w);
        let key = key(centre.w - c.normal_tube[3]);
        let reach = radius_px * radius_px;
        let half = (points / 2) as i32;
        let (middle_px, size_px) = (middle.floor().as_ivec2(), size.as_ivec2());
        for k in 0..points * points {
            let d = IVec2::new((k % points) as i32, (k / points) as i32) - half;
            let p = middle_px + d;
            let off = p.as_vec2() + 0.5 - middle;
            let inside = off.dot(off) <= reach || d == IVec2::ZERO;
            if !inside || p.cmplt(IVec2::ZERO).any() || p.cmpge(size_px).any() {
                continue;
            }
            keep(p.y as u32 * size.x + p.x as u32, key);
        }
        return;
    }
    let n = Vec3::new(c.normal_tube[0], c.normal_tube[1], c.normal_tube[2]).normalize();
    // (common.wgsl's `orthogonal`)
    let e1 = n.cross(if n.x.abs() > 0.8 { Vec3::Y } else { Vec3::X }).normalize();
    let e2 = n.cross(e1);
    let axis1 = vp * (rad * e1).extend(0.0);
    let axis2 = vp * (rad * e2).extend(0.0);
    let step = std::f32::consts::TAU / points as f32;
    let lanes = SPLAT_LANES as f32;
    let (turn_cos, turn_sin) = (f32x8::splat((step * lanes).cos()), f32x8::splat((step * lanes).sin()));
    // the eight lanes' points side by side in SIMD registers, a round at a time, then
    // kept one by one
    const _: () = assert!(SPLAT_LANES == 8, "a lane an f32x8 element");
    let mut cos = f32x8::from(std::array::from_fn(|lane| (step * lane as f32).cos()));
    let mut sin = f32x8::from(std::array::from_fn(|lane| (step * lane as f32).sin()));
    let lane_index = i32x8::from(std::array::from_fn(|lane| lane as i32));
    let sp = f32x8::splat;
    let (zero, one, half) = (sp(0.0), sp(1.0), sp(0.5));
    let (rect_w, rect_h) = (sp(view.rect[2]), sp(view.rect[3]));
    let (near_w, span_w) = (sp(near), sp(span));
    let steps_f = sp(steps as f32);
    let (last_x, last_y) = (i32x8::splat(size.x as i32 - 1), i32x8::splat(size.y as i32 - 1));
    let (row, zero_i) = (i32x8::splat(size.x as i32), i32x8::splat(0));
    let index_lanes = i32x8::splat(index as i32);
    for round in 0..points.div_ceil(SPLAT_LANES) {
        let (u, v) = (cos, sin);
        let x = sp(centre.x) + u * sp(axis1.x) + v * sp(axis2.x);
        let y = sp(centre.y) + u * sp(axis1.y) + v * sp(axis2.y);
        let z = sp(centre.z) + u * sp(axis1.z) + v * sp(axis2.z);
        let w = sp(centre.w) + u * sp(axis1.w) + v * sp(axis2.w);
        (cos, sin) = (u * turn_cos - v * turn_sin, v * turn_cos + u * turn_sin);
        // (written so that a NaN is out)
        let in_depth = w.simd_gt(zero) & z.simd_ge(zero) & z.simd_le(w);
        let (nx, ny) = (x / w, y / w);
        let on_view = nx.abs().simd_lt(one) & ny.abs().simd_lt(one);
        let counted = (lane_index + i32x8::splat((round * SPLAT_LANES) as i32)).simd_lt(i32x8::splat(points as i32));
        let mut kept = (in_depth & on_view).to_bitmask() & counted.to_bitmask();
        if kept == 0 {
            continue;
        }
        // (a kept lane's pixel is on the view, at most a rounding past its far edge;
        // every lane's is clamped to it, so that the index cannot overflow)
        let px = ((nx * half + half) * rect_w).trunc_int().max(zero_i).min(last_x);
        let py = ((ny * -half + half) * rect_h).trunc_int().max(zero_i).min(last_y);
        let pixel = (py * row + px).to_array();
        let t = ((w - near_w) / span_w).max(zero).min(one);
        let key = ((one - t) * steps_f).round_ties_even().trunc_int().unbounded_shl_scalar(bits) | index_lanes;
        let key = key.to_array();
        while kept != 0 {
            let lane = kept.trailing_zeros() as usize;
            kept &= kept - 1;
            keep(pixel[lane] as u32, key[lane] as u32);
        }
    }
}
