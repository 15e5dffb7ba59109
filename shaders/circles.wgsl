// Circles as lit tubes, generated on the GPU from one record per circle:
// centre + radius, unit normal + tube radius, colour, and a level of detail
// (segments along the circle | segments around the tube << 16) chosen on the CPU
// from the circle's size on screen. The CPU never builds per-vertex geometry.
//
// Records live in a storage buffer sorted by level of detail; each level is one
// instanced, indexed draw: the instance index is the circle, the vertex index
// (from a shared index buffer of that level's grid) is j * major + i on its
// (circle × tube) grid, so each grid vertex is shaded about once.
//
// A thin tube (2 "segments around") is a ribbon instead: one strip along the
// circle, turned to face the eye and spanning the tube's silhouette, whose
// fragments take the normal of the round tube behind them. Two triangles a
// segment instead of one ring of them, and rounder shading than a 3- or 5-sided
// prism; its depth is that of the tube's front all across.

@group(1) @binding(0) var<storage, read> circles: array<CircleRec>;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, @builtin(instance_index) ci: u32) -> RoundOut {
    let c = circles[ci];
    let major = c.lod & 0xffffu;
    let minor = c.lod >> 16u;
    let i = vi % major;
    let j = vi / major;
    let u = TAU * f32(i) / f32(major);
    let n = normalize(c.normal_tube.xyz);
    let e1 = orthogonal(n);
    let e2 = cross(n, e1);
    let radial = e1 * cos(u) + e2 * sin(u);
    let on_circle = c.center_radius.xyz + c.center_radius.w * radial;
    let r = near_thinned(c.normal_tube.w, on_circle);
    if minor == 2u {
        // the silhouette points of a tube of radius r seen from the eye: in the
        // plane across the axis, at r (±cos a · side + sin a · facing) where
        // sin a = r / (distance to the axis)
        let tangent = cross(n, radial);
        let to_eye = globals.eye.xyz - on_circle;
        let across = to_eye - dot(to_eye, tangent) * tangent;
        let d = length(across);
        // seen along the axis (the eye on the tangent line) any side will do
        let facing = select(radial, across / d, d > 1e-9);
        let side = cross(facing, tangent);
        let sin_a = min(r / max(d, 1e-9), 0.999);
        let cos_a = sqrt(1.0 - sin_a * sin_a);
        let s = f32(j) * 2.0 - 1.0;
        let silhouette = on_circle + r * (s * cos_a * side + sin_a * facing);
        // brought a tube's radius nearer along its own line of sight: the same
        // place on the screen, at the depth of the tube's front, so that what
        // stands on the tube (a highlight around it, a marker on it) is not fought
        // over at the depth of its axis
        let world = silhouette + r * normalize(globals.eye.xyz - silhouette);
        // facing: the direction towards the eye across the tube's axis
        return round_vertex(world, s * cos_a * side, c.color, facing, 0.0, vec3<f32>(0.0));
    }
    let w = TAU * f32(j) / f32(minor);
    let tube_normal = radial * cos(w) + n * sin(w);
    let world = on_circle + r * polygon_radius(minor) * tube_normal;
    return round_vertex(world, tube_normal, c.color, vec3<f32>(0.0), 0.0, vec3<f32>(0.0));
}

@fragment
fn fs_main(in: RoundOut) -> @location(0) vec4<f32> {
    // (a tube's facing is zero: its own normal)
    return vec4<f32>(shade(in.color.rgb, round_normal(in.normal, in.facing), in.world), in.color.a);
}
