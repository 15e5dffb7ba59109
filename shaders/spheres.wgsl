// Points as lit spheres: one record per point (centre, radius, colour, and a level
// of detail: rings | segments << 16, chosen on the CPU from its size on screen);
// the latitude-longitude grid is generated from vertex_index.

struct SphereIn {
    @location(0) center_radius: vec4<f32>,
    @location(1) color: u32,
    @location(2) lod: u32,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, s: SphereIn) -> LitOut {
    let rings = s.lod & 0xffffu;
    let segs = s.lod >> 16u;
    let quad = vi / 6u;
    let k = vi % 6u;
    var di = array<u32, 6>(0u, 1u, 0u, 0u, 1u, 1u);
    var dj = array<u32, 6>(0u, 0u, 1u, 1u, 0u, 1u);
    let i = quad % segs + di[k];
    let j = quad / segs + dj[k];
    let lon = TAU * f32(i) / f32(segs);
    let lat = 3.14159265 * (f32(j) / f32(rings) - 0.5);
    let n = vec3<f32>(cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat));
    let world = s.center_radius.xyz + s.center_radius.w * n;
    return lit_vertex(world, n, s.color);
}

@fragment
fn fs_main(in: LitOut) -> @location(0) vec4<f32> {
    return lit_fragment(in, in.normal);
}
