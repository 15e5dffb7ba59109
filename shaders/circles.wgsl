// Circles as lit tubes, generated on the GPU from one record per circle:
// centre + radius, unit normal + tube radius, colour, and a level of detail
// (segments along the circle | segments around the tube << 16) chosen on the CPU
// from the circle's size on screen. The CPU never builds per-vertex geometry.
//
// Records live in a storage buffer sorted by level of detail; each level is one
// instanced, indexed draw: the instance index is the circle, the vertex index
// (from a shared index buffer of that level's grid) is j * major + i on its
// (circle × tube) grid, so each grid vertex is shaded about once.

struct CircleRec {
    center_radius: vec4<f32>,
    normal_tube: vec4<f32>,
    color: u32,
    lod: u32,
    pad0: u32,
    pad1: u32,
};

@group(1) @binding(0) var<storage, read> circles: array<CircleRec>;

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, @builtin(instance_index) ci: u32) -> LitOut {
    let c = circles[ci];
    let major = c.lod & 0xffffu;
    let minor = c.lod >> 16u;
    let i = vi % major;
    let j = vi / major;
    let u = TAU * f32(i) / f32(major);
    let w = TAU * f32(j) / f32(minor);
    let n = normalize(c.normal_tube.xyz);
    let e1 = orthogonal(n);
    let e2 = cross(n, e1);
    let radial = e1 * cos(u) + e2 * sin(u);
    let on_circle = c.center_radius.xyz + c.center_radius.w * radial;
    let tube_normal = radial * cos(w) + n * sin(w);
    let world = on_circle + c.normal_tube.w * polygon_radius(minor) * tube_normal;
    return lit_vertex(world, tube_normal, c.color);
}

@fragment
fn fs_main(in: LitOut) -> @location(0) vec4<f32> {
    return lit_fragment(in, in.normal);
}
