// Triangle meshes (bodies, joints, the belt), already in world space, lit.

struct MeshIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: u32,
};

@vertex
fn vs_main(v: MeshIn) -> LitOut {
    var out: LitOut;
    out.pos = globals.view_proj * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.color = unpack_color(v.color);
    return out;
}

@fragment
fn fs_main(in: LitOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    let n = select(-in.normal, in.normal, front);
    return vec4<f32>(shade(in.color.rgb, n, in.world), in.color.a);
}
