//! The renderer: every shader validated by naga with no GPU; golden images on the
//! software adapter; `versor render` on good and bad input.

mod common;
use common::versor;

use glam::DVec3;
use std::path::{Path, PathBuf};
use std::process::Command;
use versor::render::{self, Gpu, Renderer, offscreen};
use versor::scene::{self, SceneDoc};

#[test]
fn every_shader_parses_and_validates() {
    for name in render::PIPELINES {
        let src = render::shader_source(name);
        let module =
            naga::front::wgsl::parse_str(&src).unwrap_or_else(|e| panic!("{name}.wgsl: {}", e.emit_to_string(&src)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}.wgsl: {e:?}"));
        // (the splat is a compute pass)
        let entries: &[&str] = if name == "splat" { &["cs_main"] } else { &["vs_main", "fs_main"] };
        for entry in entries {
            assert!(module.entry_points.iter().any(|e| e.name == *entry), "{name}: no {entry}");
        }
    }
    // one shader file per pipeline, plus the shared helpers
    let mut files: Vec<String> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let mut expected: Vec<String> = render::PIPELINES.iter().map(|p| format!("{p}.wgsl")).collect();
    expected.push("common.wgsl".into());
    expected.sort();
    assert_eq!(files, expected);
}

/// The adapter for golden tests, or `None` with a one-line reason. Where
/// `VERSOR_REQUIRE_ADAPTER` is set (CI), no adapter is a failure, not a skip.
fn gpu() -> Option<Gpu> {
    or_skip(Gpu::new(false), "the golden images")
}

/// The device `opened`, or `None` with a line saying `what` is skipped and why; a
/// failure where `VERSOR_REQUIRE_ADAPTER` is set.
fn or_skip(opened: Result<Gpu, render::RenderError>, what: &str) -> Option<Gpu> {
    match opened {
        Ok(g) => Some(g),
        Err(e) if std::env::var_os("VERSOR_REQUIRE_ADAPTER").is_some() => panic!("no adapter in CI: {e}"),
        Err(e) => {
            eprintln!("skipping {what}: {e}");
            None
        }
    }
}

const W: u32 = 320;
const H: u32 = 180;

/// `s` through `cam`, drawn by `r` into `target` and read back.
fn picture(
    gpu: &Gpu,
    target: &offscreen::Target,
    r: &Renderer,
    s: &scene::Scene,
    cam: &render::Camera,
) -> image::RgbaImage {
    target.render_image(&gpu.device, &gpu.queue, r, s, cam).unwrap()
}

fn render(gpu: &Gpu, r: &Renderer, doc: &SceneDoc, t: f64) -> image::RgbaImage {
    let s = scene::build(doc, t);
    let cam = render::Camera::for_view(&s.views[0]);
    let mut img = picture(gpu, &offscreen::Target::new(&gpu.device, W, H).unwrap(), r, &s, &cam);
    // the text `versor render` draws over the picture, in the renderer's theme
    render::labels::draw(&mut img, &s, &cam, r.theme, None);
    img
}

/// WCAG's contrast ratio of two sRGB colours, 1 (the same) to 21 (black on white).
fn contrast(a: [u8; 3], b: [u8; 3]) -> f64 {
    let luminance = |c: [u8; 3]| {
        let lin = |v: u8| {
            let v = f64::from(v) / 255.0;
            if v <= 0.04045 { v / 12.92 } else { ((v + 0.055) / 1.055).powf(2.4) }
        };
        0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2])
    };
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

#[test]
fn every_label_reads_on_its_halo_in_both_themes() {
    // the contrast WCAG asks of body text, 4.5:1, for every label, legend entry and
    // plain line of every scene, preset and demonstration, in either theme
    assert!((contrast([0, 0, 0], [255, 255, 255]) - 21.0).abs() < 1e-9);
    let mut docs: Vec<SceneDoc> = scene::SceneName::ALL.into_iter().map(SceneDoc::new).collect();
    docs.extend(scene::params::PRESETS.iter().map(|p| SceneDoc::load(p.name).unwrap()));
    for demo in ["into-lock", "out-of-lock", "interpolate"] {
        let mut doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
        doc.set(&format!("gimbal.demo={demo}")).unwrap();
        docs.push(doc);
    }
    let mut checked = 0;
    for theme in render::Theme::ALL {
        let halo = theme.halo_rgb();
        assert!(contrast(theme.plain_text_rgb(), halo) >= 7.0, "{theme}: plain text");
        for doc in &docs {
            // (every step of every demonstration, the lock's lost axis among them)
            for t in (0..20).map(|k| f64::from(k) * 0.8) {
                let s = scene::build(doc, t);
                let labels = s.layers.iter().flat_map(|l| match &l.content {
                    scene::Content::Labels(v) => v.iter().map(|l| (l.text.clone(), l.color)).collect(),
                    _ => Vec::new(),
                });
                for (text, color) in labels.chain(s.legend.iter().cloned()) {
                    let c = contrast(theme.text_rgb(color), halo);
                    assert!(
                        c >= f64::from(render::theme::TEXT_CONTRAST),
                        "{theme}: {:?} {text:?} in {:?} is {c:.2}:1 on its halo",
                        doc.scene,
                        color.0
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 100, "{checked} labels");
}

/// Tolerance: mean absolute difference per channel ≤ 2 (of 255), and at most 1 % of
/// pixels off by more than 40 in any channel (edges may move by a pixel between
/// rasterizers).
fn compare(name: &str, got: &image::RgbaImage, want: &image::RgbaImage) {
    assert_eq!(got.dimensions(), want.dimensions(), "{name}: size");
    let mut total = 0u64;
    let mut bad = 0usize;
    for (a, b) in got.pixels().zip(want.pixels()) {
        let d: Vec<u32> = (0..4).map(|k| u32::from(a.0[k].abs_diff(b.0[k]))).collect();
        total += u64::from(d.iter().sum::<u32>());
        if d.iter().any(|x| *x > 40) {
            bad += 1;
        }
    }
    let n = (W * H) as f64;
    let mean = total as f64 / (n * 4.0);
    let frac = bad as f64 / n;
    assert!(mean <= 2.0 && frac <= 0.01, "{name}: mean diff {mean:.2}, {:.2}% pixels off", frac * 100.0);
}

/// `img` compared with the golden image at `path`, or written there when asked to
/// (`update`) or when there is none yet.
fn golden(path: &Path, name: &str, img: &image::RgbaImage, update: bool) {
    if update || !path.exists() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        img.save(path).unwrap();
        eprintln!("wrote golden image {}", path.display());
        return;
    }
    compare(name, img, &image::open(path).unwrap().to_rgba8());
}

#[test]
fn golden_images_on_the_software_adapter() {
    let Some(gpu) = gpu() else { return };
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/golden");
    let update = std::env::var_os("VERSOR_UPDATE_GOLDEN").is_some();
    let cases = [
        ("hopf", 0.0),
        ("s3-grid", 0.0),
        ("gimbal", 0.0),
        ("gimbal-lock-ypr", 5.0),
        ("double-cover", 2.0),
        ("exp-map", 4.0),
        ("subgroups", 1.0),
        ("gyro", 10.0),
        ("hopf-link", 0.0),
    ];
    for (name, t) in cases {
        let doc = SceneDoc::load(name).unwrap();
        let img = render(&gpu, &r, &doc, t);
        // not blank: the picture has structure beyond the background gradient
        let distinct: std::collections::BTreeSet<[u8; 4]> = img.pixels().map(|p| p.0).collect();
        assert!(distinct.len() > 200, "{name}: only {} colours", distinct.len());
        golden(&dir.join(format!("{name}.png")), name, &img, update);
    }
    // the light theme, for a white slide: a pale background, the same scenes
    let mut light = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    light.theme = render::Theme::Light;
    for (name, t) in [("gimbal-lock-ypr", 5.0), ("exp-map", 4.0), ("nested-tori", 0.0)] {
        let img = render(&gpu, &light, &SceneDoc::load(name).unwrap(), t);
        let corner = img.get_pixel(W - 1, H - 1).0;
        assert!(corner[..3].iter().all(|&c| c > 180), "{name}: light theme's corner {corner:?}");
        golden(&dir.join(format!("light-{name}.png")), name, &img, update);
    }
    // determinism: the same frame twice gives the same bytes
    let doc = SceneDoc::load("gimbal").unwrap();
    assert_eq!(render(&gpu, &r, &doc, 0.0), render(&gpu, &r, &doc, 0.0));
    // and the comparison can fail
    let a = render(&gpu, &r, &SceneDoc::load("hopf").unwrap(), 0.0);
    let b = render(&gpu, &r, &SceneDoc::load("subgroups").unwrap(), 0.0);
    assert!(std::panic::catch_unwind(|| compare("different scenes", &a, &b)).is_err());
}

#[test]
fn the_gl_backend_draws_the_golden_pictures_too() {
    // a scene of three views (wgpu's GL backend resolved only the last one once),
    // and one whose lines fade out at their reach (on GL by whole pixels, not
    // samples: see shaders/segments.wgsl)
    let dir = common::scratch_dir("render-gl");
    for (scene, time) in [("gimbal-lock-ypr", "5"), ("s3-grid", "0")] {
        let png = dir.join(format!("{scene}.png"));
        let o = Command::new(env!("CARGO_BIN_EXE_versor"))
            .args(["render", "--scene", scene, "--time", time, "--width", "320", "--height", "180", "-o"])
            .arg(&png)
            .env("WGPU_BACKEND", "gl")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        if !o.status.success() {
            assert!(std::env::var_os("VERSOR_REQUIRE_ADAPTER").is_none(), "no GL adapter in CI: {err}");
            eprintln!("skipping the GL backend: {err}");
            return;
        }
        let want = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/data/golden/{scene}.png"));
        compare(
            &format!("{scene} on GL"),
            &image::open(&png).unwrap().to_rgba8(),
            &image::open(want).unwrap().to_rgba8(),
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_frame_cut_into_many_passes_draws_the_same_picture() {
    let Some(gpu) = gpu() else { return };
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let mut doc = SceneDoc::load("hopf").unwrap();
    doc.set("hopf.pattern=random").unwrap();
    doc.set("hopf.count=3000").unwrap();
    let s = scene::build(&doc, 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let target = offscreen::Target::new(&gpu.device, W, H).unwrap();
    let picture = |max_triangles| {
        let (passes, _) = target.draw_in_passes(&gpu.device, &gpu.queue, &r, &s, &cam, max_triangles);
        let img = image::RgbaImage::from_raw(W, H, target.read(&gpu.device, &gpu.queue).unwrap()).unwrap();
        (passes, img)
    };
    let (one, whole) = picture(u64::MAX);
    let (many, cut) = picture(1);
    assert_eq!(one, 1);
    // every draw its own pass: 3000 circles in runs of at most 256, the spheres, ...
    assert!(many > 12, "{many} passes");
    compare("hopf in one pass and in many", &cut, &whole);
}

/// The mean difference of two pictures of the same size averaged over 4×4 blocks,
/// per channel (0–255): near 0 for the same picture drawn with edges a pixel apart.
fn block_difference(a: &image::RgbaImage, b: &image::RgbaImage) -> f64 {
    let (w, h) = a.dimensions();
    let block = |img: &image::RgbaImage, bx: u32, by: u32, k: usize| {
        let mut sum = 0u32;
        for y in by * 4..by * 4 + 4 {
            for x in bx * 4..bx * 4 + 4 {
                sum += u32::from(img.get_pixel(x, y).0[k]);
            }
        }
        f64::from(sum) / 16.0
    };
    let mut total = 0.0;
    for by in 0..h / 4 {
        for bx in 0..w / 4 {
            for k in 0..3 {
                total += (block(a, bx, by, k) - block(b, bx, by, k)).abs();
            }
        }
    }
    total / f64::from(w / 4 * (h / 4) * 3)
}

#[test]
fn a_one_sample_target_draws_the_same_picture_save_its_edges() {
    let Some(gpu) = gpu() else { return };
    let smooth = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let rough = Renderer::new(&gpu.device, offscreen::FORMAT, 1);
    for name in ["hopf", "gimbal-lock-ypr", "subgroups"] {
        let s = scene::build(&SceneDoc::load(name).unwrap(), 1.0);
        let cam = render::Camera::for_view(&s.views[0]);
        let drawn = |r: &Renderer, samples| {
            let target = offscreen::Target::with_samples(&gpu.device, W, H, samples).unwrap();
            assert_eq!(target.samples(), samples);
            picture(&gpu, &target, r, &s, &cam)
        };
        let (a, b) = (drawn(&smooth, offscreen::SAMPLES), drawn(&rough, 1));
        // one sample takes one side's colour along an edge where four blend both:
        // pixel by pixel they differ there, but averaged over 4×4 blocks (as MSAA
        // averages its samples) they are the same picture
        let mean = block_difference(&a, &b);
        // (2.7, 0.7 and 0.5 here; a picture with nothing drawn is 31 off)
        assert!(mean < 6.0, "{name}: 4×4 blocks differ by {mean:.2} on average");
    }
}

#[test]
fn a_rough_level_of_detail_takes_fewer_triangles_and_keeps_the_picture() {
    let Some(gpu) = gpu() else { return };
    let fine = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let mut rough = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    rough.detail = 0.5;
    let s = scene::build(&SceneDoc::load("hopf").unwrap(), 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let (w, h) = (2 * W, 2 * H);
    let triangles = |r: &Renderer| r.prepare(&gpu.device, &s, &cam, w, h).triangles();
    let (n_fine, n_rough) = (triangles(&fine), triangles(&rough));
    // (11,490 against 17,058 here: coarser polygons along the circles; a ribbon
    // is two triangles a segment at any level)
    assert!(n_rough * 4 < n_fine * 3, "{n_rough} triangles against {n_fine}");
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let (a, b) = (picture(&gpu, &target, &fine, &s, &cam), picture(&gpu, &target, &rough, &s, &cam));
    let mean = block_difference(&a, &b);
    // (4.4 here: chords a pixel from the true circles move edges by a pixel)
    assert!(mean < 6.0, "the rough picture's 4×4 blocks are {mean:.2} off on average");
}

#[test]
fn a_half_size_picture_at_twice_the_detail_takes_the_full_pictures_polygons() {
    let Some(gpu) = gpu() else { return };
    // the window's rough picture of a small scene: half the pixels each way, at the
    // detail of the full picture (`versor::app::SMOOTH_ROUGH_DETAIL`) or at its own
    let full = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let mut twice = full.clone();
    twice.detail = versor::app::SMOOTH_ROUGH_DETAIL;
    let (w, h) = (4 * W, 4 * H);
    // the rig in lock, its rings large
    let s = scene::build(&SceneDoc::load("gimbal-lock-ypr").unwrap(), 5.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let triangles = |r: &Renderer, w, h| r.prepare(&gpu.device, &s, &cam, w, h).triangles();
    let (n_full, n_own, n_twice) =
        (triangles(&full, w, h), triangles(&full, w / 2, h / 2), triangles(&twice, w / 2, h / 2));
    assert!(n_own * 5 < n_full * 4, "at its own detail the half picture has fewer: {n_own} against {n_full}");
    assert!(n_twice.abs_diff(n_full) * 50 < n_full, "{n_twice} triangles against the full picture's {n_full}");
    // and, scaled up as the window shows it (bilinearly), nearer the full picture:
    // its rings round where its own detail left their corners (0.64 against 0.72
    // here; the blur of half the pixels is most of either)
    let big = picture(&gpu, &offscreen::Target::new(&gpu.device, w, h).unwrap(), &full, &s, &cam);
    let target = offscreen::Target::new(&gpu.device, w / 2, h / 2).unwrap();
    let shown = |r: &Renderer| {
        image::imageops::resize(&picture(&gpu, &target, r, &s, &cam), w, h, image::imageops::FilterType::Triangle)
    };
    let (d_own, d_twice) = (block_difference(&big, &shown(&full)), block_difference(&big, &shown(&twice)));
    assert!(d_twice < d_own * 0.95, "twice the detail {d_twice:.2} off the full picture, its own {d_own:.2}");
}

#[test]
fn ribbons_and_billboards_draw_the_picture_tubes_and_meshes_draw_with_fewer_triangles() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (2 * W, 2 * H);
    for samples in [offscreen::SAMPLES, 1] {
        let impostors = Renderer::new(&gpu.device, offscreen::FORMAT, samples);
        let mut meshes = Renderer::new(&gpu.device, offscreen::FORMAT, samples);
        meshes.impostors = false;
        let target = offscreen::Target::with_samples(&gpu.device, w, h, samples).unwrap();
        // thin and fat tubes, face-on and edge-on circles, crossings marked by
        // spheres, a thousand base points in the S² inset
        let hopf = SceneDoc::load("hopf").unwrap();
        let mut fat = hopf.clone();
        fat.set("hopf.tube_radius=0.12").unwrap();
        let mut points = hopf.clone();
        points.set("hopf.pattern=random").unwrap();
        points.set("hopf.count=1000").unwrap();
        // (the dense thousand differ most: each of their many edges is shaded a
        // little differently)
        let cases = [
            ("hopf", hopf, 0.0, 3.0),
            ("s3-grid", SceneDoc::load("s3-grid").unwrap(), 0.0, 3.0),
            ("fat hopf", fat, 0.0, 3.0),
            ("1000 fibers", points, 0.0, 5.5),
            ("gyro traces", SceneDoc::load("gyro-drift").unwrap(), 25.0, 3.0),
        ];
        for (name, doc, t, bound) in cases {
            let s = scene::build(&doc, t);
            let cam = render::Camera::for_view(&s.views[0]);
            let triangles = |r: &Renderer| r.prepare(&gpu.device, &s, &cam, w, h).triangles();
            let (n_impostors, n_meshes) = (triangles(&impostors), triangles(&meshes));
            assert!(n_impostors * 4 < n_meshes * 3, "{name}: {n_impostors} triangles against {n_meshes}");
            let a = picture(&gpu, &target, &impostors, &s, &cam);
            let b = picture(&gpu, &target, &meshes, &s, &cam);
            // the picture stays opaque where a billboard's coverage was partial
            assert!(a.pixels().all(|p| p.0[3] == 255), "{name}: a pixel not opaque");
            let mean = block_difference(&a, &b);
            // (0.7 to 2.4 here, 4.4 for the thousand and 4.8 with one sample, from
            // the shading near the edges
            // and where thin tubes cross; in the hopf scene a ribbon a third too thin
            // was 5.9, one culled away 23, one shaded flat 4.7; the spheres' sizes
            // are checked below)
            assert!(mean < bound, "{name}, {samples} samples: the impostors differ by {mean:.2} in 4×4 blocks");
        }
    }
}

#[test]
fn splats_draw_the_rough_picture_of_many_fibers_with_few_triangles() {
    let Some(gpu) = gpu() else { return };
    // the window's rough picture of a big scene: one sample a pixel, without and with
    // thin circles and small points splatted
    let tubes = Renderer::new(&gpu.device, offscreen::FORMAT, 1);
    let splats = tubes.clone().splatting(&gpu.device);
    assert!(splats.is_splatting() && !tubes.is_splatting());
    // (only with one sample a pixel)
    let smooth = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    assert!(!smooth.splatting(&gpu.device).is_splatting());
    let (w, h) = (640, 360);
    let target = offscreen::Target::with_samples(&gpu.device, w, h, 1).unwrap();
    let mut doc = SceneDoc::load("hopf").unwrap();
    doc.set("hopf.pattern=random").unwrap();
    doc.set("hopf.count=3000").unwrap();
    let s = scene::build(&doc, 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let (by_tubes, by_splats) =
        (tubes.prepare(&gpu.device, &s, &cam, w, h), splats.prepare(&gpu.device, &s, &cam, w, h));
    assert_eq!(by_tubes.splat_count, 0);
    assert_eq!(by_splats.circle_count, by_tubes.circle_count);
    // most of the 3,000 fibers and their 3,000 base points
    assert!(by_splats.splat_count > 5000, "{} splatted", by_splats.splat_count);
    assert!(
        by_splats.triangles() * 5 < by_tubes.triangles(),
        "{} triangles against {} ({} splatted of {} circles)",
        by_splats.triangles(),
        by_tubes.triangles(),
        by_splats.splat_count,
        by_splats.circle_count
    );
    let a = picture(&gpu, &target, &tubes, &s, &cam);
    let b = picture(&gpu, &target, &splats, &s, &cam);
    let mean = block_difference(&a, &b);
    // (2.0 here, the pixel-wide curve shaded as the mean across the tube through its
    // point; one colour a circle, the mean at its centre, was 2.7; the picture
    // without its fibers is 54 off)
    assert!(mean < 2.5, "the splatted picture's 4×4 blocks are {mean:.2} off the tubes'");
    let bare = {
        let mut s = s.clone();
        s.layers.retain(|l| !matches!(l.content, scene::Content::Circles(_)) || l.view != s.views[0].name);
        picture(&gpu, &target, &splats, &s, &cam)
    };
    assert!(block_difference(&bare, &b) > 20.0, "the comparison sees the fibers");
    // whatever order the points land in, the same picture
    assert_eq!(picture(&gpu, &target, &splats, &s, &cam), b);
    // the keys found on the CPU (a software adapter's way, as here) and by the
    // compute pass (a GPU's): the same points by the same steps, so the same
    // picture but for a pixel where a point falls within rounding of a pixel's edge
    let on_cpu = gpu.device.adapter_info().device_type == wgpu::DeviceType::Cpu;
    assert_eq!(splats.is_splatting_on_cpu(), on_cpu);
    let (by_cpu, by_pass) = (splats.clone().splat_on_cpu(true), splats.clone().splat_on_cpu(false));
    assert!(by_cpu.is_splatting_on_cpu() && !by_pass.is_splatting_on_cpu());
    assert!(!tubes.clone().splat_on_cpu(true).is_splatting_on_cpu(), "a renderer that does not splat");
    let (c, p) = (picture(&gpu, &target, &by_cpu, &s, &cam), picture(&gpu, &target, &by_pass, &s, &cam));
    let differ = c.pixels().zip(p.pixels()).filter(|(x, y)| x != y).count();
    // (none of 230,400 here; the y of the CPU's points left unflipped: 42,295, their
    // circle left out of their keys: 28,727)
    assert!(differ <= 50, "{differ} pixels differ between the CPU's splats and the compute pass's");
    assert_eq!(if on_cpu { &c } else { &p }, &b);
    // and on targets with no room for the inset, or hardly any for anything (the
    // window made tiny), a picture and no fault
    for (w, h) in [(40, 20), (3, 2), (1, 1)] {
        let tiny = offscreen::Target::with_samples(&gpu.device, w, h, 1).unwrap();
        let img = picture(&gpu, &tiny, &splats, &s, &cam);
        assert_eq!(img.dimensions(), (w, h));
    }
}

#[test]
fn splatted_circles_stand_in_depth_among_the_triangles() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (320u32, 180u32);
    let cam = render::Camera { eye: DVec3::new(0.0, -10.0, 0.0), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
    // seen face on: a thin red circle in front of a big grey sphere (too big to
    // splat: drawn as triangles) and a thin blue one behind it, which the sphere
    // hides (0.005 thick, a third of a pixel)
    let thin = |y: f64, color| scene::Circle {
        center: DVec3::new(0.0, y, 0.0),
        normal: DVec3::Y,
        radius: 1.0,
        color,
        tube_radius: 0.005,
    };
    let red = scene::Color::rgb(230, 30, 30);
    let blue = scene::Color::rgb(30, 30, 230);
    let mut s = only(scene::Content::Circles(vec![thin(-2.0, red), thin(3.0, blue)]));
    s.layers.push(scene::Layer {
        path: "ball".into(),
        view: s.views[0].name,
        animated: false,
        content: scene::Content::Points(vec![scene::Point {
            position: DVec3::ZERO,
            radius: 1.5,
            color: scene::Color::rgb(128, 128, 128),
        }]),
        show_hidden: false,
    });
    let splats = Renderer::new(&gpu.device, offscreen::FORMAT, 1).splatting(&gpu.device);
    assert_eq!(splats.prepare(&gpu.device, &s, &cam, w, h).splat_count, 2);
    let target = offscreen::Target::with_samples(&gpu.device, w, h, 1).unwrap();
    let img = picture(&gpu, &target, &splats, &s, &cam);
    let count = |f: &dyn Fn([u8; 4]) -> bool| img.pixels().filter(|p| f(p.0)).count();
    let reddish = count(&|p| p[0] > 100 && p[1] < 90 && p[2] < 90);
    let bluish = count(&|p| p[2] > 100 && p[0] < 90 && p[1] < 90);
    // the red ring all round (2π · 1 / 8 · 285 px ≈ 220 pixels of it), the blue none
    assert!(reddish > 150, "{reddish} red pixels");
    assert_eq!(bluish, 0, "the ring behind the ball shows");
    // and without the ball the blue ring shows: it was the depth test
    s.layers.pop();
    let img = picture(&gpu, &target, &splats, &s, &cam);
    let bluish = img.pixels().filter(|p| p.0[2] > 100 && p.0[0] < 90 && p.0[1] < 90).count();
    assert!(bluish > 80, "{bluish} blue pixels without the ball");
}

/// A scene of one view, the main one, holding only `content`.
fn only(content: scene::Content) -> scene::Scene {
    let mut s = scene::build(&SceneDoc::load("hopf").unwrap(), 0.0);
    s.views.truncate(1);
    let view = s.views[0].name;
    s.layers = vec![scene::Layer { path: "only".into(), view, animated: false, content, show_hidden: false }];
    s
}

#[test]
fn a_tube_passing_by_the_eye_stays_a_line_not_a_horn() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (640u32, 360u32);
    let cam = render::Camera { eye: DVec3::new(0.0, -10.0, 0.0), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
    // a circle of radius 20 in the plane x = 0 and a straight polyline, each passing
    // 0.3 under the eye and on into the picture: from its bottom edge, where they are
    // about 1 from the eye, up towards the horizon. A tube of 0.05 there would be
    // 2 · 0.05 / 1 · focal = 57 px wide; thinned within half the camera's distance
    // (5 units), it is at most as wide as at 5: 2 · 0.05 / 5 · focal = 11 px.
    let white = scene::Color::rgb(235, 235, 235);
    let circle = only(scene::Content::Circles(vec![scene::Circle {
        center: DVec3::new(0.0, -10.0, -20.3),
        normal: DVec3::X,
        radius: 20.0,
        color: white,
        tube_radius: 0.05,
    }]));
    let line = only(scene::Content::Polylines(vec![scene::Polyline::new(
        (0..=400).map(|k| DVec3::new(0.0, -9.8 + 0.125 * f64::from(k), -0.3)).collect(),
        white,
        0.05,
    )]));
    let empty = only(scene::Content::Circles(Vec::new()));
    let target = offscreen::Target::with_samples(&gpu.device, w, h, offscreen::SAMPLES).unwrap();
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let bg = picture(&gpu, &target, &r, &empty, &cam);
    for (name, s) in [("circle", circle), ("polyline", line)] {
        let a = picture(&gpu, &target, &r, &s, &cam);
        let covered = |row: u32| {
            (0..w)
                .filter(|&x| (0..3).any(|k| a.get_pixel(x, row).0[k].abs_diff(bg.get_pixel(x, row).0[k]) > 40))
                .count()
        };
        // the bottom row, where the tube passes nearest the eye: a line, not a wedge
        let bottom = covered(h - 1);
        assert!((3..=14).contains(&bottom), "{name}: {bottom} px across at the bottom edge");
        // and a little farther up, still there and no wider
        let up = covered(h - 40);
        assert!((1..=bottom).contains(&up), "{name}: {up} px across farther up, {bottom} at the bottom");
    }
}

#[test]
fn spheres_cover_the_area_of_their_true_silhouette() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (640u32, 360u32);
    // five white spheres 1.5 to 18 px in radius in a row across the picture, seen
    // from 10 units away; the area each covers against the analytic one
    let cam = render::Camera { eye: DVec3::new(0.0, -10.0, 0.0), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
    let focal = f64::from(h) / 2.0 / (cam.fov_y_rad / 2.0).tan();
    let spheres: Vec<(f64, f64)> = [(-4.0, 1.5), (-2.0, 3.0), (0.0, 6.0), (2.0, 10.0), (4.0, 18.0)]
        .iter()
        .map(|&(x, px): &(f64, f64)| (x, px * 10.0 / focal))
        .collect();
    let with = |points: Vec<scene::Point>| only(scene::Content::Points(points));
    let dots = with(
        spheres
            .iter()
            .map(|&(x, r)| scene::Point {
                position: DVec3::new(x, 0.0, 0.0),
                color: scene::Color::rgb(235, 235, 235),
                radius: r,
            })
            .collect(),
    );
    let empty = with(Vec::new());
    for samples in [offscreen::SAMPLES, 1] {
        let target = offscreen::Target::with_samples(&gpu.device, w, h, samples).unwrap();
        for impostors in [true, false] {
            let mut r = Renderer::new(&gpu.device, offscreen::FORMAT, samples);
            r.impostors = impostors;
            let (a, bg) = (picture(&gpu, &target, &r, &dots, &cam), picture(&gpu, &target, &r, &empty, &cam));
            for &(x, r) in &spheres {
                // the silhouette cone (sin α = r / d) seen at θ off the axis: an
                // ellipse of semi-axes f tan α / cos θ and f tan α / cos² θ
                let d = (100.0 + x * x).sqrt();
                let cos = 10.0 / d;
                let tan_a = r / (d * d - r * r).sqrt();
                let (minor, major) = (focal * tan_a / cos, focal * tan_a / (cos * cos));
                let want = std::f64::consts::PI * minor * major;
                let cx = f64::from(w) / 2.0 + focal * x / 10.0;
                let reach = (major + 3.0) as i64;
                let mut got = 0.0;
                for py in (i64::from(h) / 2 - reach)..(i64::from(h) / 2 + reach) {
                    for px in (cx as i64 - reach)..(cx as i64 + reach) {
                        let (p, q) = (a.get_pixel(px as u32, py as u32).0, bg.get_pixel(px as u32, py as u32).0);
                        // a pixel is the sphere's where it is lit well above the dark
                        // background: those at least about a fifth covered
                        if (0..3).any(|k| p[k].abs_diff(q[k]) > 40) {
                            got += 1.0;
                        }
                    }
                }
                // a pixel counts from about 8 % covered (in linear light, 40 of 255 in
                // sRGB): the silhouette grown by about 0.4 px (0.2 to 0.4 measured);
                // a polygon inside the true outline is smaller. So within the
                // ellipses half a pixel smaller and three quarters of a pixel bigger
                // (a billboard two thirds the size, or covering its margin, is out)
                let ellipse = |grow: f64| std::f64::consts::PI * (minor + grow) * (major + grow);
                let (lo, hi) = (ellipse(-0.5), ellipse(0.75));
                let what = if impostors { "billboard" } else { "mesh" };
                assert!(
                    (lo..=hi).contains(&got),
                    "{what}, {samples} samples, {minor:.1} px: {got} pixels, want {want:.1} ({lo:.1} to {hi:.1})"
                );
            }
        }
    }
}

#[test]
fn a_straight_polyline_shows_no_joints() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (640u32, 360u32);
    // a line of 2 points and the same line through 40 collinear ones, thin (a few
    // pixels, billboard joints) and fat (mesh joints): a joint sphere of the line's
    // own radius lies inside the cylinders meeting there, so the two pictures are
    // one (a joint drawn at the sphere's front showed as a bead at every point)
    let cam = render::Camera { eye: DVec3::new(1.0, -10.0, 2.0), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
    let line = |n: usize, radius: f64| {
        // (its ends, open cylinders, out of the picture)
        let (a, b) = (DVec3::new(-9.0, 2.25, -3.4), DVec3::new(9.0, -2.25, 3.4));
        let points = (0..n).map(|i| a.lerp(b, i as f64 / (n - 1) as f64)).collect();
        only(scene::Content::Polylines(vec![scene::Polyline::new(points, scene::Color::rgb(90, 140, 240), radius)]))
    };
    for samples in [offscreen::SAMPLES, 1] {
        let target = offscreen::Target::with_samples(&gpu.device, w, h, samples).unwrap();
        let r = Renderer::new(&gpu.device, offscreen::FORMAT, samples);
        for radius in [0.04, 0.4] {
            let (one, many) = (
                picture(&gpu, &target, &r, &line(2, radius), &cam),
                picture(&gpu, &target, &r, &line(40, radius), &cam),
            );
            let off =
                one.pixels().zip(many.pixels()).filter(|(p, q)| (0..3).any(|k| p.0[k].abs_diff(q.0[k]) > 24)).count();
            let line_px = one.pixels().filter(|p| p.0[2] > 120).count();
            // (18 of the thin line's 3,300 pixels and 9 of the fat one's 30,500 here,
            // a sample's worth at an edge; joints at the sphere's front were 120 of
            // the thin line's, joints of the full radius 29 of the thin and 102 of
            // the fat line's, standing out of the prisms' flat sides)
            assert!(
                off <= 24 + line_px / 1000,
                "radius {radius}, {samples} samples: {off} of {line_px} pixels differ with joints"
            );
        }
    }
}

#[test]
fn a_finely_bent_polyline_shows_no_beads_at_its_joints() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (1920u32, 1080u32);
    // the subgroups scene as in the gallery (its helical path has hundreds of points),
    // against the same scene with every polyline cut into two-point lines (no
    // joints): where two cylinders part a little at a joint, the joint shows, and
    // shaded as a sphere it caught the highlight that no cylinder there has, a bright
    // bead at every point of the path
    let joined = scene::build(&SceneDoc::load("subgroups").unwrap(), 1.0);
    let mut apart = joined.clone();
    for layer in &mut apart.layers {
        if let scene::Content::Polylines(lines) = &mut layer.content {
            *lines = lines
                .iter()
                .flat_map(|l| l.points.windows(2).map(|p| scene::Polyline { points: p.to_vec(), ..l.clone() }))
                .collect();
        }
    }
    let cam = render::Camera::orbit(DVec3::ZERO, (-90f64).to_radians(), 35f64.to_radians(), 12.5);
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let (a, b) = (picture(&gpu, &target, &r, &joined, &cam), picture(&gpu, &target, &r, &apart, &cam));
    // beads: blue pixels brighter by 8 than all eight neighbours (a lit tube's
    // brightness varies smoothly along and across it)
    let beads = |img: &image::RgbaImage| {
        let lum = |x: u32, y: u32| img.get_pixel(x, y).0[..3].iter().map(|&c| f32::from(c)).sum::<f32>() / 3.0;
        let mut n = 0;
        for y in 1..h - 1 {
            for x in 1..w - 1 {
                let p = img.get_pixel(x, y).0;
                if p[2] <= 150 || p[2] < p[0].saturating_add(40) {
                    continue;
                }
                let c = lum(x, y);
                let neighbours =
                    (-1i32..=1).flat_map(|dy| (-1i32..=1).map(move |dx| (dx, dy))).filter(|d| *d != (0, 0));
                if neighbours
                    .map(|(dx, dy)| lum(x.wrapping_add_signed(dx), y.wrapping_add_signed(dy)))
                    .all(|l| c > l + 8.0)
                {
                    n += 1;
                }
            }
        }
        n
    };
    let (with_joints, without) = (beads(&a), beads(&b));
    // (10 and 8 here; 104 with the joints shaded as spheres)
    assert!(with_joints <= without + 20, "{with_joints} beads with joints, {without} without");
}

#[test]
fn a_line_cut_at_its_reach_fades_out_into_the_background_before_it() {
    let Some(native) = gpu() else { return };
    // and on GL, where the fade leaves out whole pixels instead of samples
    let gl = or_skip(Gpu::on(Some(wgpu::Backends::GL), false), "the fade on GL");
    for gpu in std::iter::once(native).chain(gl) {
        fades_out_at_its_reach(&gpu);
    }
}

fn fades_out_at_its_reach(gpu: &Gpu) {
    let backend = gpu.adapter.get_info().backend;
    let (w, h) = (640u32, 360u32);
    // a line along x through the origin, cut at |x| = 9 as `clip_projected` cuts a
    // line at a view's reach, seen square on from 20 away: x = 1 unit is 15.6 px
    let cam = render::Camera { eye: DVec3::new(0.0, -20.0, 0.0), target: DVec3::ZERO, fov_y_rad: 60f64.to_radians() };
    let focal = f64::from(h) / 2.0 / (cam.fov_y_rad / 2.0).tan();
    let cut = scene::clip_projected(
        &versor::math::s3::ProjectedCircle::Line { point: DVec3::ZERO, direction: DVec3::X },
        scene::Color::rgb(90, 200, 110),
        0.12,
        9.0,
    );
    let Some(Err(faded)) = cut else { panic!("a line is clipped to a polyline") };
    let fade = faded.fade.expect("a clipped line fades");
    let sharp = scene::Polyline { fade: None, ..faded.clone() };
    let empty = only(scene::Content::Circles(Vec::new()));
    for samples in [offscreen::SAMPLES, 1] {
        let target = offscreen::Target::with_samples(&gpu.device, w, h, samples).unwrap();
        let r = Renderer::new(&gpu.device, offscreen::FORMAT, samples);
        let bg = picture(gpu, &target, &r, &empty, &cam);
        let draw =
            |l: &scene::Polyline| picture(gpu, &target, &r, &only(scene::Content::Polylines(vec![l.clone()])), &cam);
        let (a, b) = (draw(&faded), draw(&sharp));
        // the light a stretch of the line 0.4 long about x adds over the background
        // (linear light, summed over the rows about it: the mean of the dithered
        // samples over some 6 x 15 pixels)
        let light = |img: &image::RgbaImage, x: f64| {
            let cx = f64::from(w) / 2.0 + focal * x / 20.0;
            let (x0, x1) = ((cx - focal * 0.2 / 20.0).round() as u32, (cx + focal * 0.2 / 20.0).round() as u32);
            let mut sum = 0.0;
            for px in x0..x1 {
                for py in h / 2 - 7..h / 2 + 8 {
                    let (p, q) = (img.get_pixel(px, py).0, bg.get_pixel(px, py).0);
                    sum += (0..3).map(|k| linear(p[k]) - linear(q[k])).sum::<f64>();
                }
            }
            sum
        };
        for x in [-8.6, -7.2, -6.0, -3.0, 0.0, 2.5, 5.0, 6.3, 7.2, 7.9, 8.6] {
            let (got, full) = (light(&a, x), light(&b, x));
            let want = fade.coverage_at(f64::abs(x));
            assert!(full > 1.0, "{backend:?}, {samples} samples: the sharp line at x = {x} adds {full:.2}");
            // the dither's error over a stretch: within 6 % of the line's light with
            // four samples a pixel (3 % measured), 12 % with one (5 %) or on GL,
            // which keeps whole pixels (9 %)
            let tol = if samples == 1 || backend == wgpu::Backend::Gl { 0.12 } else { 0.06 };
            assert!(
                (got / full - want).abs() <= tol,
                "{backend:?}, {samples} samples: at x = {x} the line has {:.2} of its light, want {want:.2}",
                got / full
            );
        }
        // a fade with no room (`to_radius` no farther than `from_radius`) cuts there,
        // at the origin too (nothing of it seen)
        for at in [4.0, 0.0] {
            let cut = scene::Fade { from_radius: at, to_radius: at };
            let c = draw(&scene::Polyline { fade: Some(cut), ..faded.clone() });
            for x in [-6.0, -3.0, 0.0, 3.0, 6.0] {
                let (got, want) = (light(&c, x) / light(&b, x), cut.coverage_at(f64::abs(x)));
                assert!((got - want).abs() < 1e-3, "{backend:?}, {samples} samples: cut at {at}, x = {x}: {got:.2}");
            }
        }
    }
}

#[test]
fn a_fatter_tube_around_a_circle_hides_it() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (640u32, 360u32);
    // the window's highlight: the same circle again with a tube 1.8 times as wide,
    // drawn after it; near and far (2 to 10 px of tube) the fat one must cover the
    // thin one everywhere (ribbons at the depth of their axis fought there, the
    // thin one's colour showing through in specks)
    let (thin, fat) = (scene::Color::rgb(20, 200, 40), scene::Color::rgb(230, 60, 200));
    let circle = |color, tube_radius| scene::Circle {
        center: DVec3::ZERO,
        normal: DVec3::new(0.3, -0.4, 0.87).normalize(),
        radius: 1.0,
        color,
        tube_radius,
    };
    let s = only(scene::Content::Circles(vec![circle(thin, 0.02), circle(fat, 0.036)]));
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    for distance in [4.0, 8.0, 16.0] {
        let cam =
            render::Camera { eye: DVec3::new(0.0, -distance, 0.4 * distance), target: DVec3::ZERO, fov_y_rad: 0.6 };
        let img = picture(&gpu, &target, &r, &s, &cam);
        let greenish = img
            .pixels()
            .filter(|p| i32::from(p.0[1]) > i32::from(p.0[0]) + 40 && i32::from(p.0[1]) > i32::from(p.0[2]) + 40)
            .count();
        let drawn = img.pixels().filter(|p| p.0[0] > 100).count();
        assert!(drawn > 500, "at {distance}: only {drawn} pixels of the fat tube");
        // (none here; 536 at 4 units while ribbons stood at their axis' depth)
        assert!(greenish == 0, "at {distance}: {greenish} pixels of the thin tube show through the fat one");
    }
}

#[test]
fn a_layer_that_shows_its_hidden_parts_shows_them_faintly_through_what_hides_them() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (320u32, 180u32);
    // a pale ring around a blue ball, seen from a little above: its far side passes
    // behind the ball, its near side in front of it
    let cam = render::Camera { eye: DVec3::new(6.0, 0.0, 2.2), target: DVec3::ZERO, fov_y_rad: 35f64.to_radians() };
    let ball = scene::Point { position: DVec3::ZERO, color: scene::Color::rgb(40, 60, 200), radius: 1.0 };
    let ring = scene::Circle {
        center: DVec3::ZERO,
        normal: DVec3::Z,
        radius: 1.5,
        color: scene::Color::rgb(240, 240, 240),
        tube_radius: 0.06,
    };
    let with_ring = |show_hidden| {
        let mut s = only(scene::Content::Points(vec![ball]));
        let view = s.views[0].name;
        let content = scene::Content::Circles(vec![ring]);
        s.layers.push(scene::Layer { path: "ring".into(), view, animated: false, content, show_hidden });
        s
    };
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let (plain, shown) =
        (picture(&gpu, &target, &r, &with_ring(false), &cam), picture(&gpu, &target, &r, &with_ring(true), &cam));
    let s = with_ring(false);
    let rect = render::Layout::new(&s.views, w, h).rects[0];
    let at = |img: &image::RgbaImage, p: DVec3| {
        let [x, y] = rect.project(&rect.view_proj(&cam), p).unwrap();
        img.get_pixel(x as u32, y as u32).0
    };
    let (far, near) = (DVec3::new(-1.5, 0.0, 0.0), DVec3::new(1.5, 0.0, 0.0));
    // behind the ball: the ball's blue, lightened by the ring but still the ball's
    let (a, b) = (at(&plain, far), at(&shown, far));
    assert!(a[2] > a[0] + 100, "the ball hides the far side: {a:?}");
    assert!(b[0] > a[0] + 30 && b[2] > b[0] + 40, "its far side faintly through the ball: {a:?} then {b:?}");
    // in front: the ring as it was
    let (a, b) = (at(&plain, near), at(&shown, near));
    assert!(a[0] > 180 && (0..3).all(|k| a[k].abs_diff(b[k]) <= 2), "the near side as drawn: {a:?} then {b:?}");
    // and nothing else changed: where the two differ the ball is drawn, in the pixel
    // or beside it (at its edge, partly)
    let ball_alone = picture(&gpu, &target, &r, &only(scene::Content::Points(vec![ball])), &cam);
    let empty = picture(&gpu, &target, &r, &only(scene::Content::Points(Vec::new())), &cam);
    let differ = |p: &image::Rgba<u8>, q: &image::Rgba<u8>| (0..3).any(|k| p.0[k].abs_diff(q.0[k]) > 8);
    let on_ball = |x: u32, y: u32| {
        (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|x| {
            (y.saturating_sub(1)..=(y + 1).min(h - 1))
                .any(|y| differ(ball_alone.get_pixel(x, y), empty.get_pixel(x, y)))
        })
    };
    let changed: Vec<(u32, u32)> = plain
        .enumerate_pixels()
        .filter(|(x, y, p)| differ(p, shown.get_pixel(*x, *y)))
        .map(|(x, y, _)| (x, y))
        .collect();
    assert!(changed.len() > 20, "{} pixels changed", changed.len());
    let off = changed.iter().find(|&&(x, y)| !on_ball(x, y));
    assert!(off.is_none(), "a pixel changed off the ball: {off:?}");
}

#[test]
fn base_points_on_the_far_side_of_s2_are_seen_dimmer_through_its_globe() {
    let Some(gpu) = gpu() else { return };
    let (w, h) = (960u32, 540u32);
    let s = scene::build(&SceneDoc::load("nested-tori").unwrap(), 0.0);
    let mut bare = s.clone();
    bare.layers.retain(|l| l.path != "shell");
    assert_eq!(bare.layers.len() + 1, s.layers.len(), "the S² view has one globe");
    let cam = render::Camera::for_view(&s.views[0]);
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let (with, without) = (picture(&gpu, &target, &r, &s, &cam), picture(&gpu, &target, &r, &bare, &cam));
    let k = s.views.iter().position(|v| v.name == "s2").unwrap();
    let rect = render::Layout::new(&s.views, w, h).rects[k];
    let s2_cam = render::Camera::for_view(&s.views[k]);
    let vp = rect.view_proj(&s2_cam);
    let eye = (s2_cam.eye - s2_cam.target).normalize();
    let points = s.layers.iter().find(|l| l.view == "s2" && l.path == "base_points").unwrap();
    let scene::Content::Points(points) = &points.content else { panic!("base points are points") };
    // each point's centre pixel with the globe and without it, by which side it is on
    let (mut near, mut far) = (Vec::new(), Vec::new());
    for p in points {
        let side = p.position.normalize().dot(eye);
        let [x, y] = rect.project(&vp, p.position).unwrap();
        let (a, b) = (with.get_pixel(x as u32, y as u32).0, without.get_pixel(x as u32, y as u32).0);
        let change = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap();
        if side > 0.3 {
            near.push(change);
        } else if side < -0.3 {
            far.push(change);
        }
    }
    assert!(near.len() >= 10 && far.len() >= 10, "{} near, {} far", near.len(), far.len());
    // the near side in front of the globe, as drawn without it
    assert!(near.iter().all(|&c| c <= 3), "near-side points changed: {near:?}");
    // the far side through it (but where a near point stands in front of a far one)
    let dimmed = far.iter().filter(|&&c| c >= 12).count();
    assert!(dimmed * 5 >= far.len() * 4, "{dimmed} of {} far-side points seen through the globe: {far:?}", far.len());
}

#[test]
fn a_target_too_small_for_the_insets_draws_without_them() {
    let Some(gpu) = gpu() else { return };
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let s = scene::build(&SceneDoc::load("hopf").unwrap(), 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    // the S² inset has no room on these (wgpu refuses a viewport outside the target)
    for (w, h) in [(1, 1), (3, 3), (100, 1), (1, 100), (7, 5)] {
        let layout = render::Layout::new(&s.views, w, h);
        assert!(layout.rects.iter().all(|r| r.w < 1.0 || (r.x + r.w <= w as f32 && r.y + r.h <= h as f32)));
        let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
        target.draw_in_passes(&gpu.device, &gpu.queue, &r, &s, &cam, u64::MAX);
        assert_eq!(target.read(&gpu.device, &gpu.queue).unwrap().len(), (w * h * 4) as usize);
    }
}

#[test]
fn render_refuses_bad_input_without_leaving_a_file() {
    let dir = common::scratch_dir("render-bad");
    let png = dir.join("x.png");
    let p = png.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["render", "--scene", "torus", "-o", p], "unknown scene"),
        (&["render", "--scene", "hopf", "--set", "hopf.bogus=1", "-o", p], "unknown key"),
        (&["render", "--scene", "hopf", "--width", "0", "-o", p], "--width"),
        (&["render", "--scene", "hopf", "--height", "0", "-o", p], "--height"),
        // a size written whole is named as the two flags
        (&["render", "--scene", "hopf", "--width", "1920x1080", "-o", p], "--width 1920 --height 1080"),
        (&["render", "--scene", "hopf", "--height", "1.5", "-o", p], "a whole number of pixels"),
        (&["render", "--scene", "hopf", "--width", "-5", "-o", p], "-5: expected a whole number of pixels, 1 or more"),
        (&["render", "--scene", "hopf", "--frames", "-3", "-o", "x.gif"], "-3: expected a whole number, 0 or more"),
        (&["render", "--scene", "hopf", "--frames", "0", "-o", p], "--frames 0"),
        (&["render", "--scene", "hopf", "--frames", "5", "-o", p], "OUT.gif"),
        (&["render", "--scene", "hopf", "--frames", "5", "-o", "-"], "to standard output: one PNG goes there"),
        (&["render", "--scene", "hopf", "--frames", "100001", "-o", "x.gif"], "--frames 100001: above the bound of"),
        (&["render", "--scene", "hopf", "--camera", "10", "-o", p], "--camera"),
        (&["render", "--scene", "hopf", "--camera", "10,95,3", "-o", p], "the elevation 95 is outside [-90, 90]"),
        (
            &["render", "--scene", "hopf", "--camera", "10,45,1e308", "-o", p],
            "the distance 1e308 is outside [0.5, 200]",
        ),
        (&["render", "--scene", "hopf", "--camera", "10,45,0.01", "-o", p], "the distance 0.01 is outside [0.5, 200]"),
        (&["render", "--scene", "hopf", "-o", "/no/such/folder/x.png"], "does not exist"),
        (&["render", "--scene", "hopf", "-o", "x.jpeg"], "OUT.png, OUT.gif or DIR/"),
        (&["render", "--scene", "hopf", "--frames", "3", "-o", "frames"], "in a new folder: -o frames/)"),
        (&["render", "--scene", "hopf", "--fps", "0", "--frames", "3", "-o", "x.gif"], "--fps"),
        (&["render", "--scene", "hopf", "--fps", "60", "--frames", "3", "-o", "x.gif"], "a GIF plays 0.002 to 50"),
        (&["render", "--scene", "hopf", "--fps", "0.001", "--frames", "3", "-o", "x.gif"], "a GIF plays"),
        (&["render", "--scene", "hopf", "--transparent", "-o", "x.gif"], "--transparent: a GIF has no partial"),
        (&["render", "--scene", "hopf", "--samples", "3", "-o", p], "--samples 3: must be 4"),
        (&["render", "--scene", "hopf", "--theme", "Dark", "-o", p], "unknown theme \"Dark\" (did you mean dark?)"),
        (&["render", "--scene", "hopf", "--theme", "blue", "-o", p], "unknown theme \"blue\": expected dark or light"),
        (&["render", "--scene", "hopf", "--samples", "0", "-o", p], "--samples 0"),
        (&["render", "--scene", "hopf", "--time", "1e308", "-o", p], "--time 1e308"),
        (&["render", "--scene", "hopf", "--time", "nan", "-o", p], "--time NaN"),
        (&["render", "--scene", "hopf", "--set", "hopf.spin_deg_per_s=1e308", "-o", p], "±1e6"),
        // a key of another scene than the one drawn
        (&["render", "--scene", "gimbal-lock-ypr", "--set", "hopf.count=3", "-o", p], "but the scene is gimbal"),
    ];
    for (args, needle) in cases {
        let r = versor(args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // a backend override that names nothing
    let r = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["render", "--scene", "hopf", "-o", p])
        .env("WGPU_BACKEND", "bogus")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("WGPU_BACKEND=\"bogus\" names no backend"), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "nothing left behind");
    // a folder with files in it, named for one picture: where that picture would go
    let full = common::scratch_dir("render-full");
    std::fs::write(full.join("notes.txt"), "kept").unwrap();
    let r = versor(&["render", "--scene", "hopf", "-o", full.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    let inside = full.join("NAME.png");
    assert!(
        err.contains(&format!(
            "not empty (files are written only into a new or empty folder; -o {} writes one in it)",
            inside.display()
        )),
        "{err}"
    );
    assert_eq!(std::fs::read_dir(&full).unwrap().count(), 1, "nothing added");
    std::fs::remove_dir_all(&full).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An sRGB byte in linear light.
fn linear(v: u8) -> f64 {
    let c = f64::from(v) / 255.0;
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

#[test]
fn a_transparent_picture_laid_over_a_colour_is_the_picture_drawn_over_it() {
    let Some(gpu) = gpu() else { return };
    let doc = SceneDoc::load("gimbal-lock-ypr").unwrap();
    let s = scene::build(&doc, 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let target = offscreen::Target::new(&gpu.device, W, H).unwrap();
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    let labels = |img: &mut image::RgbaImage| render::labels::draw(img, &s, &cam, r.theme, None);
    let cut = target.render_transparent(&gpu.device, &gpu.queue, &r, &s, &cam, labels).unwrap();
    // the same picture drawn by the GPU over a slide's blue (linear light), labels
    // and all: a third background, which the matte never saw
    let blue = [0.012, 0.045, 0.19];
    let mut over_blue = r.clone();
    over_blue.backdrop = Some(blue);
    let mut want = picture(&gpu, &target, &over_blue, &s, &cam);
    labels(&mut want);
    // the cut-out laid over the same blue in linear light
    let (mut total, mut off, mut clear, mut solid) = (0.0, 0, 0, 0);
    for (c, w) in cut.pixels().zip(want.pixels()) {
        let a = f64::from(c.0[3]) / 255.0;
        clear += usize::from(c.0[3] == 0);
        solid += usize::from(c.0[3] == 255);
        for ((&cut_c, &want_c), &bg) in c.0.iter().zip(&w.0).zip(&blue) {
            let laid = a * linear(cut_c) + (1.0 - a) * f64::from(bg);
            let laid = 255.0 * if laid <= 0.003_130_8 { laid * 12.92 } else { 1.055 * laid.powf(1.0 / 2.4) - 0.055 };
            let d = (laid - f64::from(want_c)).abs();
            total += d;
            off += usize::from(d > 8.0);
        }
    }
    let n = f64::from(W * H);
    let mean = total / (3.0 * n);
    assert!(mean < 0.5, "mean difference {mean:.3} of 255");
    // the labels' text is blended in sRGB, the rest in linear light: only text
    // edges may be off
    assert!(f64::from(off as u32) < 0.005 * 3.0 * n, "{off} channels off by more than 8");
    // most of the main view is background; the insets keep theirs, opaque
    assert!(clear as f64 > 0.4 * n, "{clear} transparent pixels");
    let (ix, iy) = (W - 20, 20);
    assert_eq!(cut.get_pixel(ix, iy).0[3], 255, "an inset's background is kept");
    assert_eq!(cut.get_pixel(2, H - 2).0[3], 0, "the main view's corner is clear");
    assert!(solid > 0 && clear + solid < W as usize * H as usize);
}

#[test]
fn a_tall_picture_is_read_back_in_strips_without_a_seam() {
    // 2048 px rows are 8 KiB: 8192 rows fill a 64 MiB strip, so 8300 rows take two
    let Some(gpu) = gpu() else { return };
    let r = Renderer::new(&gpu.device, offscreen::FORMAT, offscreen::SAMPLES);
    // no fibers: the main view is the background alone, the S² inset on the right
    let mut doc = SceneDoc::load("hopf").unwrap();
    doc.set("hopf.pattern=points").unwrap();
    doc.set("hopf.points=[]").unwrap();
    let s = scene::build(&doc, 0.0);
    let cam = render::Camera::for_view(&s.views[0]);
    let (w, h) = (2048u32, 8300u32);
    let target = offscreen::Target::new(&gpu.device, w, h).unwrap();
    let px = target.render(&gpu.device, &gpu.queue, &r, &s, &cam).unwrap();
    assert_eq!(px.len(), (w * h * 4) as usize);
    // the left edge is background only: a smooth gradient, lighter at the top, with
    // no jump where one strip ends and the next begins
    let at = |y: u32| i32::from(px[(y * w * 4) as usize + 1]);
    assert!(at(0) > at(h - 1) + 10, "top {} bottom {}", at(0), at(h - 1));
    for y in 1..h {
        assert!((at(y) - at(y - 1)).abs() <= 2, "row {y}: {} after {}", at(y), at(y - 1));
    }
}

#[test]
fn a_picture_too_big_for_memory_is_refused_in_one_line() {
    // on a software adapter device memory is the process's: cap it at 3 GB and ask
    // for 16384x16384 (about 10 GiB of targets)
    let Some(gpu) = gpu() else { return };
    if gpu.adapter.get_info().device_type != wgpu::DeviceType::Cpu {
        return;
    }
    let dir = common::scratch_dir("render-oom");
    let png = dir.join("huge.png");
    let cmd = format!(
        "ulimit -v 3000000; exec '{}' render --scene gimbal --width 16384 --height 16384 -o '{}'",
        env!("CARGO_BIN_EXE_versor"),
        png.display()
    );
    let o = Command::new("sh").args(["-c", &cmd]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: ") && err.lines().count() == 1 && err.contains("memory"), "{err}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "nothing left behind");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The frame delays of a GIF, in hundredths of a second, from its graphic control
/// extensions (each followed by its frame's image descriptor, so the pattern is not
/// mistaken for pixel data).
fn gif_delays(bytes: &[u8]) -> Vec<u16> {
    bytes
        .windows(9)
        .filter(|w| w[..3] == [0x21, 0xF9, 0x04] && w[7] == 0 && w[8] == 0x2C)
        .map(|w| u16::from_le_bytes([w[4], w[5]]))
        .collect()
}

#[test]
fn render_writes_png_gif_and_frames() {
    if gpu().is_none() {
        return;
    }
    let dir = common::scratch_dir("render");
    let png = dir.join("a.png");
    // as over ssh or in CI: no session, no Wayland; stderr says what was written, and
    // nothing else (no driver noise)
    let o = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["render", "--scene", "gimbal", "--width", "160", "--height", "90", "-o", png.to_str().unwrap()])
        .env_remove("XDG_RUNTIME_DIR")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("NODEVICE_SELECT")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.lines().count() == 1 && stderr.starts_with("wrote "), "{stderr}");
    let img = image::open(&png).unwrap();
    assert_eq!((img.width(), img.height()), (160, 90));
    // deterministic: the same command gives the same bytes
    let png2 = dir.join("b.png");
    versor(&["render", "--scene", "gimbal", "--width", "160", "--height", "90", "-o", png2.to_str().unwrap()]);
    assert_eq!(std::fs::read(&png).unwrap(), std::fs::read(&png2).unwrap());
    // -o -: the same picture on standard output, said on stderr; one frame only
    let piped = versor(&["render", "--scene", "gimbal", "--width", "160", "--height", "90", "-o", "-"]);
    let said = String::from_utf8_lossy(&piped.stderr);
    assert!(piped.status.success(), "{said}");
    assert_eq!(said.trim(), "wrote a PNG to standard output (160x90, t = 0 s)");
    assert!(piped.stdout == std::fs::read(&png).unwrap(), "the bytes -o a.png writes");
    let many = versor(&["render", "--scene", "gimbal", "--frames", "3", "-o", "-"]);
    assert!(many.status.code() == Some(2) && many.stdout.is_empty(), "{}", String::from_utf8_lossy(&many.stderr));
    // --no-text: the S³ grid without its key, and nothing else changed
    let (keyed, plain) = (dir.join("keyed.png"), dir.join("plain.png"));
    let grid = ["render", "--scene", "s3-grid", "--width", "320", "--height", "180", "-o"];
    assert!(versor(&[&grid[..], &[keyed.to_str().unwrap()]].concat()).status.success());
    assert!(versor(&[&grid[..], &[plain.to_str().unwrap(), "--no-text"]].concat()).status.success());
    let (a, b) = (image::open(&keyed).unwrap().to_rgba8(), image::open(&plain).unwrap().to_rgba8());
    let changed: Vec<(u32, u32)> =
        a.enumerate_pixels().filter(|(x, y, p)| *p != b.get_pixel(*x, *y)).map(|(x, y, _)| (x, y)).collect();
    assert!(changed.len() > 200, "the key is drawn without --no-text ({} pixels)", changed.len());
    assert!(changed.iter().all(|&(x, y)| x < 100 && y < 60), "only the key's corner differs");
    // --transparent: the background gone, what covers a pixel wholly as drawn over it
    let cut = dir.join("cut.png");
    let o = versor(
        &["render", "--scene", "gimbal", "--width", "160", "--height", "90", "--transparent", "-o"]
            .into_iter()
            .chain([cut.to_str().unwrap()])
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (cut, drawn) = (image::open(&cut).unwrap().to_rgba8(), image::open(&png).unwrap().to_rgba8());
    assert_eq!(cut.get_pixel(1, 88).0[3], 0, "the main view's corner is clear");
    let solid: Vec<_> = cut.pixels().zip(drawn.pixels()).filter(|(c, _)| c.0[3] == 255).collect();
    assert!(solid.len() > 500, "{} opaque pixels", solid.len());
    for (c, d) in solid {
        assert!((0..3).all(|k| c.0[k].abs_diff(d.0[k]) <= 1), "{c:?} against {d:?}");
    }
    // a one-sample draft: the same picture save its edges
    let draft = dir.join("draft.png");
    let o = versor(
        &["render", "--scene", "gimbal", "--width", "160", "--height", "90", "--samples", "1", "-o"]
            .into_iter()
            .chain([draft.to_str().unwrap()])
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (smooth, rough) = (image::open(&png).unwrap().to_rgba8(), image::open(&draft).unwrap().to_rgba8());
    assert_ne!(smooth, rough, "--samples 1 is not anti-aliased");
    let mean = block_difference(&smooth, &rough);
    assert!(mean < 6.0, "4×4 blocks differ by {mean:.2} on average");
    let gif = dir.join("c.gif");
    let o = versor(&[
        "render",
        "--scene",
        "double-cover",
        "--width",
        "96",
        "--height",
        "54",
        "--frames",
        "3",
        "-o",
        gif.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&gif).unwrap();
    assert!(bytes.starts_with(b"GIF89a"));
    // 30 fps in whole hundredths of a second: 3.33, 6.67 and 10 rounded, so the
    // animation keeps its rate (3 each would play 11 % fast)
    assert_eq!(gif_delays(&bytes), [3, 4, 3]);
    // a fractional frame rate keeps its delay: 2.5 fps is 40 hundredths of a second
    let slow = dir.join("slow.gif");
    let o = versor(
        &["render", "--scene", "gimbal", "--width", "32", "--height", "18", "--frames", "2", "--fps", "2.5"]
            .into_iter()
            .chain(["-o", slow.to_str().unwrap()])
            .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(gif_delays(&std::fs::read(&slow).unwrap()), [40, 40]);
    // a still scene's GIF is its one frame, and says so in the singular
    let one = dir.join("one.gif");
    let o =
        versor(&["render", "--scene", "nested-tori", "--width", "32", "--height", "18", "-o", one.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && said.contains("(1 frame, 32x18"), "{said}");
    let frames = dir.join("frames");
    let o = versor(&[
        "render",
        "--scene",
        "s3-grid",
        "--width",
        "96",
        "--height",
        "54",
        "--frames",
        "2",
        "-o",
        &format!("{}/", frames.display()),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut names: Vec<_> = std::fs::read_dir(&frames).unwrap().map(|e| e.unwrap().file_name()).collect();
    names.sort();
    assert_eq!(names, ["frame_0000.png", "frame_0001.png"]);
    // into a folder that exists, empty, named without its slash, and through a link to
    // one (the link stays); not into a file
    let small = |out: &str| {
        versor(&["render", "--scene", "gimbal", "--width", "32", "--height", "18", "--frames", "2", "-o", out])
    };
    let empty = dir.join("empty");
    std::fs::create_dir(&empty).unwrap();
    let o = small(empty.to_str().unwrap());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_dir(&empty).unwrap().count(), 2);
    #[cfg(unix)]
    {
        let (linked, link) = (dir.join("linked"), dir.join("link"));
        std::fs::create_dir(&linked).unwrap();
        std::os::unix::fs::symlink("linked", &link).unwrap();
        let o = small(&format!("{}/", link.display()));
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(std::fs::read_dir(&linked).unwrap().count(), 2);
        assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    }
    let file = dir.join("file");
    std::fs::write(&file, "").unwrap();
    let o = small(&format!("{}/", file.display()));
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && said.contains("is not a folder"), "{said}");
    // and a folder named as a picture is not taken for the folder of frames
    let named = dir.join("shot.png");
    std::fs::create_dir(&named).unwrap();
    let o = versor(&["render", "--scene", "gimbal", "--width", "32", "--height", "18", "-o", named.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.code() == Some(2) && said.contains("is a folder, not a file"), "{said}");
    assert_eq!(std::fs::read_dir(&named).unwrap().count(), 0);
    // frames are encoded side by side while the next are drawn: a GIF and numbered PNGs
    // of the same animation hold the same pictures in the same order, and the GIF's
    // bytes are the same run to run
    let belt = |out: &str| {
        let o = versor(&[
            "render",
            "--scene",
            "belt-trick",
            "--width",
            "96",
            "--height",
            "54",
            "--frames",
            "5",
            "--fps",
            "1",
            "-o",
            out,
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    let (gif_a, gif_b, pngs) = (dir.join("belt-a.gif"), dir.join("belt-b.gif"), dir.join("belt"));
    belt(gif_a.to_str().unwrap());
    belt(gif_b.to_str().unwrap());
    belt(&format!("{}/", pngs.display()));
    assert_eq!(std::fs::read(&gif_a).unwrap(), std::fs::read(&gif_b).unwrap());
    use image::AnimationDecoder;
    let decoded: Vec<image::RgbaImage> =
        image::codecs::gif::GifDecoder::new(std::io::BufReader::new(std::fs::File::open(&gif_a).unwrap()))
            .unwrap()
            .into_frames()
            .map(|f| f.unwrap().into_buffer())
            .collect();
    let want: Vec<image::RgbaImage> =
        (0..5).map(|k| image::open(pngs.join(format!("frame_{k:04}.png"))).unwrap().to_rgba8()).collect();
    assert_eq!(decoded.len(), 5);
    for (k, got) in decoded.iter().enumerate() {
        let nearest =
            (0..5).min_by(|&a, &b| block_difference(got, &want[a]).total_cmp(&block_difference(got, &want[b])));
        assert_eq!(nearest, Some(k), "GIF frame {k} is closest to PNG frame {nearest:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_joint_of_the_subgroups_stays_in_the_picture_of_any_shape() {
    // (the joints stand 1.6 view heights across: in a window beside its panels,
    // 957×750, the helical joint was cut off at the left and the spherical at the right;
    // then the helical joint's arm, swung out towards the eye, touched the left edge)
    let doc = SceneDoc::load("subgroups").unwrap();
    for k in 0..24 {
        let t = doc.subgroups.period_s * f64::from(k) / 24.0;
        let s = scene::build(&doc, t);
        let cam = render::Camera::for_view(&s.views[0]);
        for (w, h) in [(1280, 720), (957, 750), (900, 900), (720, 1280), (1920, 1080)] {
            let layout = render::Layout::new(&s.views, w, h);
            let main = layout.rects[0];
            let vp = main.view_proj(&cam);
            let (room_w, room_h) = main.room();
            // clear of the edges by a hundredth of the room, not touching them
            let (mx, my) = (0.01 * room_w, 0.01 * room_h);
            let mut seen = 0;
            for layer in &s.layers {
                let points: Vec<glam::DVec3> = match &layer.content {
                    scene::Content::Mesh(m) if layer.path.starts_with("joints/") => m.world_positions(),
                    // the axles, the rail, the posts and the helical joint's path
                    scene::Content::Polylines(v) if layer.path == "axes" => {
                        v.iter().flat_map(|l| l.points.iter().copied()).collect()
                    }
                    _ => continue,
                };
                for p in points {
                    let [x, y] = main.project(&vp, p).unwrap();
                    assert!(
                        (mx..=room_w - mx).contains(&x) && (my..=room_h - my).contains(&y),
                        "{} at {w}x{h}, t = {t}: {x} {y} in {room_w}x{room_h}",
                        layer.path
                    );
                    seen += 1;
                }
            }
            assert!(seen > 100, "{seen} vertices");
        }
    }
}

#[test]
fn a_folder_of_slides_renders_to_a_picture_each_as_each_file_renders() {
    if gpu().is_none() {
        return;
    }
    let dir = common::scratch_dir("render-slides");
    let slides = common::two_slides(&dir);
    let out = dir.join("out");
    let size = ["--width", "320", "--height", "180", "--time", "3.38", "--camera", "40,25"];
    let o =
        versor(&[&["render", "--scene", slides.to_str().unwrap()], &size[..], &["-o", out.to_str().unwrap()]].concat());
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert_eq!(said.trim(), format!("wrote 2 slides to {} (320x180, t = 3.38 s)", out.display()));
    assert_eq!(common::file_names(&out), ["01-link.png", "02-lock.png"]);
    // each the picture `render --scene FILE` draws with the same flags, byte for byte
    for name in ["01-link", "02-lock"] {
        let one = dir.join(format!("{name}.png"));
        let file = slides.join(format!("{name}.toml"));
        let args = [&["render", "--scene", file.to_str().unwrap()], &size[..], &["-o", one.to_str().unwrap()]].concat();
        assert!(versor(&args).status.success());
        assert!(std::fs::read(&one).unwrap() == std::fs::read(out.join(format!("{name}.png"))).unwrap(), "{name}");
    }
    // a slide's own moment (time_s) where --time is not given: the same picture
    let at = dir.join("at-lock.toml");
    let lock = std::fs::read_to_string("assets/gimbal-lock-ypr.toml").unwrap();
    std::fs::write(&at, format!("time_s = 3.38\n{lock}")).unwrap();
    let own = dir.join("own.png");
    let flags = &size[..size.len() - 4];
    let args =
        [&["render", "--scene", at.to_str().unwrap()], flags, &["--camera", "40,25", "-o", own.to_str().unwrap()]];
    assert!(versor(&args.concat()).status.success());
    assert!(std::fs::read(&own).unwrap() == std::fs::read(out.join("02-lock.png")).unwrap(), "time_s draws --time's");
    // a folder there already is not filled
    let again =
        versor(&[&["render", "--scene", slides.to_str().unwrap()], &size[..], &["-o", out.to_str().unwrap()]].concat());
    assert_eq!(again.status.code(), Some(2));
    let says = String::from_utf8_lossy(&again.stderr);
    assert!(says.contains("the folder exists and is not empty"), "{says}");
    assert!(says.ends_with("(files are written only into a new or empty folder)\n"), "{says}");
    // with --frames, a slide that moves is a GIF from its moment, the one that does
    // not a picture: each what rendering its file alone to that name draws
    let animated = dir.join("animated");
    let frames = ["--frames", "6", "--fps", "12"];
    let o = versor(
        &[
            &["render", "--scene", slides.to_str().unwrap()],
            &size[..],
            &frames[..],
            &["-o", animated.to_str().unwrap()],
        ]
        .concat(),
    );
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert!(said.trim().ends_with("(320x180, t = 3.38 s, 1 animation of 6 frames at 12 fps)"), "{said}");
    assert_eq!(common::file_names(&animated), ["01-link.png", "02-lock.gif"]);
    for (name, flags) in [("01-link.png", &size[..]), ("02-lock.gif", &[&size[..], &frames[..]].concat()[..])] {
        let one = dir.join(name);
        let stem = name.split('.').next().unwrap();
        let file = slides.join(format!("{stem}.toml"));
        let args = [&["render", "--scene", file.to_str().unwrap()], flags, &["-o", one.to_str().unwrap()]].concat();
        assert!(versor(&args).status.success());
        assert!(std::fs::read(&one).unwrap() == std::fs::read(animated.join(name)).unwrap(), "{name}");
    }
    let gif = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(
        std::fs::File::open(animated.join("02-lock.gif")).unwrap(),
    ))
    .unwrap();
    assert_eq!(image::AnimationDecoder::into_frames(gif).count(), 6);
    std::fs::remove_dir_all(&dir).unwrap();
}
