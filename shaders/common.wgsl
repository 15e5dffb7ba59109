// Shared by every pipeline: the per-view uniforms and the lighting model.
// (Prepended to each pipeline's shader when the module is built.)

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: camera position
    eye: vec4<f32>,
    // xyz: direction towards the key light (unit)
    light_dir: vec4<f32>,
    // xyz: direction towards the fill light (unit)
    fill_dir: vec4<f32>,
    // x: samples a pixel; y: sides of a segment cylinder (circles and spheres carry
    // their own level of detail); z: the coverage of a billboard's disc at or below
    // which a fragment is dropped (one sample a pixel: a half-covered one); w: the
    // distance from the eye within which tubes and spheres are thinned (see
    // `near_thinned`)
    segments: vec4<f32>,
    // background gradient, top and bottom (linear RGB)
    bg_top: vec4<f32>,
    bg_bottom: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

const TAU: f32 = 6.283185307179586;

// One circle (circles.wgsl's tubes, splat.wgsl's curves of points): centre + radius,
// unit normal + tube radius, packed sRGB colour, a level of detail (segments along |
// around << 16), and two words the tube's shader does not read: its nearest point's
// distance (for the draw order, on the CPU) and the points a splat takes along it.
struct CircleRec {
    center_radius: vec4<f32>,
    normal_tube: vec4<f32>,
    color: u32,
    lod: u32,
    near: u32,
    points: u32,
};

// How a view's circles are splatted (splat.wgsl) and composited
// (splat_composite.wgsl): into one 32-bit key a pixel, the nearest point's depth
// in the high bits and its circle's index + 1 in the low `index_bits` (0: none).
struct SplatView {
    // clip space back to the world: where a pixel's point is
    world_from_clip: mat4x4<f32>,
    // the view's rectangle on the target: x, y, width, height in pixels
    rect: vec4<f32>,
    // x, y: the distances along the line of sight (clip w) that the depth steps
    // span, nearest first; z, w: a and b of the depth buffer's value a + b / w
    depth: vec4<f32>,
    // x: the low bits that hold the index; y, z: the view's width and height in
    // pixels, a key each
    bits_width: vec4<u32>,
};

// The depth steps of a view's keys: all the high bits can hold.
fn splat_steps(view: SplatView) -> u32 {
    return (1u << (32u - view.bits_width.x)) - 1u;
}

// The key of a point of circle `index` at clip w `w` (nearer: larger), or of its
// depth step alone with `index` 0.
fn splat_key(view: SplatView, w: f32, index: u32) -> u32 {
    let t = clamp((w - view.depth.x) / max(view.depth.y - view.depth.x, 1e-9), 0.0, 1.0);
    return (u32(round((1.0 - t) * f32(splat_steps(view)))) << view.bits_width.x) | index;
}

// The circle index + 1 a key holds (0: no point there).
fn splat_index(view: SplatView, key: u32) -> u32 {
    return key & ((1u << view.bits_width.x) - 1u);
}

// The clip w of a key's depth step: `splat_key` undone.
fn splat_w(view: SplatView, key: u32) -> f32 {
    let t = 1.0 - f32(key >> view.bits_width.x) / f32(splat_steps(view));
    return mix(view.depth.x, view.depth.y, t);
}

// A corner of the one triangle that covers the viewport, (-1,-1), (3,-1), (-1,3) in
// clip space for vertices 0, 1, 2.
fn covering_triangle(vi: u32) -> vec2<f32> {
    return vec2<f32>(f32(i32(vi & 1u) * 4 - 1), f32(i32(vi >> 1u) * 4 - 1));
}

// sRGB-encoded 8-bit colour to linear RGB (alpha unchanged).
fn srgb_to_linear(c: vec4<f32>) -> vec4<f32> {
    let lo = c.rgb / 12.92;
    let hi = pow((c.rgb + 0.055) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(hi, lo, c.rgb <= vec3<f32>(0.04045)), c.a);
}

fn unpack_color(packed: u32) -> vec4<f32> {
    return srgb_to_linear(unpack4x8unorm(packed));
}

// What the lighting model (`shade`) reads of a unit normal n: n · key light, n · fill
// light, n.z (up), n · the key light's half vector, n · the direction towards the eye.
// Each is linear in n, so that a mean of shadings over normals made of the same few
// vectors (splat_composite.wgsl) takes these of the vectors once and mixes them.
struct Facing {
    key_fill_up_half: vec4<f32>,
    view: f32,
};

// The Facing of unit normal `n`, with `v` the unit direction towards the eye and `h`
// the key light's unit half vector normalize(light + v).
fn facing_of(n: vec3<f32>, v: vec3<f32>, h: vec3<f32>) -> Facing {
    return Facing(vec4<f32>(dot(n, globals.light_dir.xyz), dot(n, globals.fill_dir.xyz), n.z, dot(n, h)), dot(n, v));
}

// The Facing of a · (the normal of `x`) + b · (the normal of `y`).
fn facing_mix(x: Facing, a: f32, y: Facing, b: f32) -> Facing {
    return Facing(a * x.key_fill_up_half + b * y.key_fill_up_half, a * x.view + b * y.view);
}

// Soft studio lighting that survives a projector: a key light, a cool fill from
// the other side, a sky/ground ambient, a gentle specular and a rim; of a unit
// normal's Facing.
fn shade_facing(base: vec3<f32>, f: Facing) -> vec3<f32> {
    let key = max(f.key_fill_up_half.x, 0.0);
    let fill = max(f.key_fill_up_half.y, 0.0) * 0.28;
    let sky = mix(0.32, 0.55, f.key_fill_up_half.z * 0.5 + 0.5);
    // x⁴⁸ and x³ by multiplication: pow is exp2(y·log2 x), which a software
    // rasterizer pays for at every fragment
    let s1 = max(f.key_fill_up_half.w, 0.0);
    let s4 = (s1 * s1) * (s1 * s1);
    let s16 = (s4 * s4) * (s4 * s4);
    let spec = s16 * s16 * s16 * 0.28;
    let e = 1.0 - max(f.view, 0.0);
    let rim = e * e * e * 0.18;
    return base * (sky + 0.75 * key + fill) + vec3<f32>(spec + rim);
}

// The lighting model (`shade_facing`) at `world_pos` for a normal (of any length).
fn shade(base: vec3<f32>, normal_in: vec3<f32>, world_pos: vec3<f32>) -> vec3<f32> {
    let v = normalize(globals.eye.xyz - world_pos);
    let h = normalize(globals.light_dir.xyz + v);
    return shade_facing(base, facing_of(normalize(normal_in), v, h));
}

// What the lit pipelines (circles, segments, spheres, mesh) pass to their fragment stage.
struct LitOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

// The lit vertex at a world position with its normal and packed sRGB colour.
fn lit_vertex(world: vec3<f32>, normal: vec3<f32>, packed_color: u32) -> LitOut {
    var out: LitOut;
    out.pos = globals.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    out.normal = normal;
    out.color = unpack_color(packed_color);
    return out;
}

// The shaded colour of a lit fragment seen from the side its normal faces.
fn lit_fragment(in: LitOut, normal: vec3<f32>) -> vec4<f32> {
    return vec4<f32>(shade(in.color.rgb, normal, in.world), in.color.a);
}

// What the circle and sphere pipelines pass to their fragment stage: a lit
// vertex, and for a flat stand-in for a round shape (a ribbon, a billboard) the
// direction towards the eye that `round_normal` completes its normal with (zero
// for a mesh) and, for a billboard, where its edge's coverage ramp is centred, in
// pixels inside its disc.
struct RoundOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) world: vec3<f32>,
    // a mesh's normal; on a stand-in, the part of the normal across it
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) facing: vec3<f32>,
    @location(4) @interpolate(flat) ramp: f32,
    // a polyline joint's tube direction (zero otherwise): see `as_tube_normal`
    @location(5) @interpolate(flat) axis: vec3<f32>,
};

// The lit vertex at `world` (see `lit_vertex`) with a stand-in's `facing` and
// `ramp` (zero for a mesh), and a joint's tube `axis` (zero for anything else).
fn round_vertex(world: vec3<f32>, normal: vec3<f32>, packed_color: u32, facing: vec3<f32>, ramp: f32, axis: vec3<f32>) -> RoundOut {
    let lit = lit_vertex(world, normal, packed_color);
    var out: RoundOut;
    out.pos = lit.pos;
    out.world = world;
    out.normal = normal;
    out.color = lit.color;
    out.facing = facing;
    out.ramp = ramp;
    out.axis = axis;
    return out;
}

// A sphere's normal `n` as the normal of a tube along the unit `axis` through it
// (its part square to the axis), or `n` itself where there is no axis or `n` runs
// along it. A polyline's joint shows where its two cylinders part; shaded as a
// sphere, it has the one normal that catches the highlight, which they need not
// have, and shone through as a bright dot at every joint of a fine curve.
fn as_tube_normal(n: vec3<f32>, axis: vec3<f32>) -> vec3<f32> {
    let square = n - dot(n, axis) * axis;
    return select(n, normalize(square), dot(axis, axis) > 0.25 && dot(square, square) > 1e-6);
}

// The normal of a round tube or sphere behind a fragment of a flat stand-in for it
// (a ribbon, a billboard): its part across the stand-in (length at most 1) plus as
// much of the direction towards the eye as makes it unit. A mesh passes its own
// normal with no facing part.
fn round_normal(across: vec3<f32>, facing: vec3<f32>) -> vec3<f32> {
    return across + facing * sqrt(1.0 - min(dot(across, across), 1.0));
}

// A tube's (or sphere's) radius `r` at `p`, thinned in proportion to p's distance
// from the eye when that is less than globals.segments.w (half the camera's distance
// from what it looks at): so nothing in the foreground looks more than twice as
// thick as it would there. The scenes' circles run through all of space, and one
// passing by the eye would otherwise draw its tube as a horn across the picture.
fn near_thinned(r: f32, p: vec3<f32>) -> f32 {
    return r * min(1.0, distance(p, globals.eye.xyz) / max(globals.segments.w, 1e-6));
}

// A unit vector orthogonal to the unit vector n.
fn orthogonal(n: vec3<f32>) -> vec3<f32> {
    let a = select(vec3<f32>(1.0, 0.0, 0.0), vec3<f32>(0.0, 1.0, 0.0), abs(n.x) > 0.8);
    return normalize(cross(n, a));
}

// The circumradius that gives a regular n-sided tube the mean width of a round
// one of radius 1. A polygon inscribed in the circle looks thinner (a 3-sided
// tube is 1.5 to 1.73 radii wide, not 2), and tubes of different levels of detail
// would differ in thickness; by Cauchy's formula a convex polygon's mean width is
// its perimeter / π, here 2 n R sin(π/n) / π = 2 when R = π / (n sin(π/n))
// (1.21 for 3 sides, 1.07 for 5, 1.03 for 8).
fn polygon_radius(sides: u32) -> f32 {
    let n = f32(sides);
    return TAU * 0.5 / (n * sin(TAU * 0.5 / n));
}

