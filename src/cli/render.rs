//! `versor render`: a scene (or a folder of slides) to a PNG, a GIF or numbered PNGs,
//! with no window.

use super::*;

/// The frame rates a GIF can play: its delays are whole hundredths of a second, a
/// delay under 2 is slowed to 10 by browsers, and one is at most 65535.
const GIF_FPS: std::ops::RangeInclusive<f64> = 0.002..=50.0;

/// The delay of each of `frames` GIF frames at `fps`, in hundredths of a second:
/// frame i lasts from round(100 i / fps) to round(100 (i + 1) / fps), so the
/// animation keeps its rate over any number of frames (30 fps is 3, 4, 3, 3, 4,
/// 3, … rather than 3 throughout, which would play 11 % fast) and every frame is
/// within half a hundredth of its time. `fps` is within [`GIF_FPS`].
fn gif_delays_cs(fps: f64, frames: u64) -> impl Iterator<Item = u16> {
    let at = move |i: u64| (100.0 * i as f64 / fps).round();
    (0..frames).map(move |i| (at(i + 1) - at(i)) as u16)
}

/// What draws `versor render`'s pictures: the device, the renderer and the target
/// of the size and samples asked for, and the device's errors caught as they come.
struct Drawing<'a> {
    args: &'a RenderArgs,
    gpu: crate::render::Gpu,
    renderer: crate::render::Renderer,
    target: crate::render::offscreen::Target,
    device_error: std::sync::Arc<std::sync::Mutex<Option<String>>>,
}

impl<'a> Drawing<'a> {
    /// The adapter, the pipelines and the target for `args` (its size, samples,
    /// theme; `--verbose` names the adapter).
    fn new(args: &'a RenderArgs) -> anyhow::Result<Self> {
        use crate::render::{Gpu, Renderer, offscreen};
        let gpu = Gpu::new(args.verbose).map_err(|e| user_error(e.to_string()))?;
        let device_error = gpu.capture_errors();
        let mut renderer = Renderer::new(&gpu.device, offscreen::FORMAT, args.samples);
        renderer.theme = args.theme;
        let target = offscreen::Target::with_samples(&gpu.device, args.width, args.height, args.samples)
            .map_err(|e| user_error(format!("--width/--height: {e}")))?;
        Ok(Self { args, gpu, renderer, target, device_error })
    }

    /// What the device reported instead of panicking, as one line.
    fn check_device(&self) -> anyhow::Result<()> {
        match self.device_error.lock().ok().and_then(|mut e| e.take()) {
            Some(e) => {
                Err(user_error(format!("the graphics device failed at {}x{}: {e}", self.args.width, self.args.height)))
            }
            None => Ok(()),
        }
    }

    /// `scene` from `camera`: the picture, then its labels (unless `--no-text`) from
    /// where `memory` has them last frame, which it then keeps; `--transparent` draws
    /// it over black and over white.
    fn picture(
        &self,
        scene: &crate::scene::Scene,
        camera: &crate::render::Camera,
        memory: &std::cell::RefCell<crate::render::labels::Memory>,
    ) -> anyhow::Result<image::RgbaImage> {
        let (args, gpu) = (self.args, &self.gpu);
        // (each drawing of the frame's labels from the frames before's places: a
        // transparent frame draws them twice, over black and over white)
        let before = memory.take();
        let labels = |img: &mut image::RgbaImage| {
            if !args.no_text {
                let mut m = before.clone();
                crate::render::labels::draw(img, scene, camera, args.theme, Some(&mut m));
                *memory.borrow_mut() = m;
            }
        };
        if args.transparent {
            let img = self.target.render_transparent(&gpu.device, &gpu.queue, &self.renderer, scene, camera, labels);
            self.check_device()?;
            return Ok(img?);
        }
        let img = self.target.render_image(&gpu.device, &gpu.queue, &self.renderer, scene, camera);
        self.check_device()?;
        let mut img = img?;
        labels(&mut img);
        Ok(img)
    }
}

/// Checks that `args` can make a GIF: its sides are u16, its delays whole hundredths
/// of a second ([`GIF_FPS`]), and it has no partial transparency. `slides`: the GIFs
/// are a folder of slides' animations, whose refusals say how to make pictures of
/// them instead.
fn check_gif(args: &RenderArgs, slides: bool) -> anyhow::Result<()> {
    let (gif, rate, transparent) = if slides {
        (
            "a slide that moves is drawn as a GIF, which",
            "leave out --frames for a picture a slide",
            "leave out --frames",
        )
    } else {
        ("a GIF", "write numbered PNGs (-o DIR/) for another rate", "write -o OUT.png or numbered PNGs (-o DIR/)")
    };
    if u16::try_from(args.width).is_err() || u16::try_from(args.height).is_err() {
        return Err(user_error(format!(
            "--width/--height: {gif} is at most {} pixels a side, not {}x{}",
            u16::MAX,
            args.width,
            args.height
        )));
    }
    if !GIF_FPS.contains(&args.fps) {
        return Err(user_error(format!(
            "--fps {}: {gif} plays {} to {} frames a second (its delays are whole hundredths of a second); {rate}",
            short(args.fps),
            GIF_FPS.start(),
            GIF_FPS.end()
        )));
    }
    if args.transparent {
        return Err(user_error(format!("--transparent: {gif} has no partial transparency; {transparent}")));
    }
    Ok(())
}

/// Writes `frames` frames drawn by `frame_at` to `file` as a looping GIF of
/// `args`' size at its `--fps` (checked by [`check_gif`]), reduced to 256 colours
/// on another thread as the next is drawn ([`draw_and_encode`]).
fn write_gif(
    args: &RenderArgs,
    file: std::fs::File,
    frames: u64,
    frame_at: impl FnMut(u64) -> anyhow::Result<image::RgbaImage>,
) -> anyhow::Result<()> {
    let (gw, gh) = u16::try_from(args.width).ok().zip(u16::try_from(args.height).ok()).context("a GIF's sides")?;
    let mut enc = gif::Encoder::new(io::BufWriter::new(file), gw, gh, &[])
        .and_then(|mut enc| enc.set_repeat(gif::Repeat::Infinite).map(|()| enc))
        .context("writing the gif")?;
    let delays: Vec<u16> = gif_delays_cs(args.fps, frames).collect();
    draw_and_encode(
        frames,
        frame_at,
        |i, img| {
            // 256 colours and LZW, the slow part, away from the file
            let mut rgba = img.into_raw();
            let mut f = gif::Frame::from_rgba_speed(gw, gh, &mut rgba, 10);
            f.delay = delays[i as usize];
            f.dispose = gif::DisposalMethod::Background;
            f.make_lzw_pre_encoded();
            Ok(f)
        },
        |f| enc.write_lzw_pre_encoded_frame(&f).context("writing the gif"),
    )?;
    enc.into_inner().and_then(|mut out| Ok(out.flush()?)).context("writing the gif")
}

/// Where `versor render` writes, as named by `-o`, with `F` the file it writes to
/// (`()` while the arguments are checked, before anything is made on disk, then
/// the [`AtomicFile`] committed when the picture is whole; standard output has none).
enum RenderOutput<F = ()> {
    /// `-o -`: one PNG to standard output
    Stdout,
    Png(PathBuf, F),
    Gif(PathBuf, F),
    Dir(PathBuf, F),
}

/// `--samples N`: the multisampled picture or the one-sample draft.
fn check_samples(samples: u32) -> anyhow::Result<()> {
    use crate::render::offscreen::SAMPLES;
    if !matches!(samples, 1 | SAMPLES) {
        return Err(user_error(format!(
            "--samples {samples}: must be {SAMPLES} (anti-aliased) or 1 (a quicker draft)"
        )));
    }
    Ok(())
}

/// `versor render --scene FOLDER -o DIR/`: each of a lecture's slides (the scene
/// files of FOLDER, [`crate::scene::SceneDoc::slides_in`]) as one picture at
/// `--time`, `DIR/NAME.png` after the file's name, for a handout or another
/// program's slides; with `--frames N`, a slide whose scene moves as
/// `DIR/NAME.gif`, N frames from that moment (a still one stays a picture). Each
/// is what rendering its file alone to that name with the same flags draws.
/// Everything is checked before the first is drawn, and the folder appears whole
/// or not at all.
fn render_slides(args: &RenderArgs, dir: &str) -> anyhow::Result<()> {
    refuse_sets_with_folder(&args.scene.sets)?;
    // (a folder is all it can be)
    let text = args.output.to_string_lossy();
    if text == "-" || !names_a_folder(&args.output) {
        return Err(user_error(format!(
            "-o {text}: a folder of slides is drawn to a folder of pictures, one a slide: -o DIR/"
        )));
    }
    let frames = check_frames(args.frames.unwrap_or(1))?;
    if frames > 1 {
        check_fps(args.fps)?;
        check_gif(args, true)?;
    }
    if let Some(t) = args.time {
        check_time(t)?;
    }
    check_samples(args.samples)?;
    let slides = lecture_slides(dir)?;
    /// A slide as it is drawn.
    struct Shot<'d> {
        /// `NAME.png`, or `NAME.gif` for an animation
        file: String,
        frames_of: crate::scene::Frames<'d>,
        /// its moment (the first frame's), and the scene then
        time: f64,
        first: crate::scene::Scene,
        camera: crate::render::Camera,
        moving: bool,
    }
    let names = slide_names(&slides)?;
    let mut shots = Vec::with_capacity(slides.len());
    for ((_, doc), name) in slides.iter().zip(names) {
        let frames_of = crate::scene::Frames::new(doc);
        let time = args.time.or(doc.time_s).unwrap_or(0.0);
        let first = frames_of.at(time);
        let camera = parse_camera(args.camera.as_deref(), &first.views[0])?;
        let moving = frames > 1 && first.animated;
        let file = format!("{name}.{}", if moving { "gif" } else { "png" });
        shots.push(Shot { file, frames_of, time, first, camera, moving });
    }
    let dest = new_folder(&args.output, None)?;
    let drawing = Drawing::new(args)?;
    let tmp = dest.path().to_path_buf();
    std::fs::create_dir_all(&tmp)
        .map_err(|e| user_error(format!("-o {}: cannot create: {e}", args.output.display())))?;
    if frames == 1 {
        // pictures only: each drawn as the one before is encoded
        let bar = progress_bar(shots.len() as u64, "slides");
        draw_and_encode(
            shots.len() as u64,
            |i| {
                check_interrupt()?;
                let shot = &shots[i as usize];
                // (each slide's labels placed afresh)
                let img = drawing.picture(&shot.first, &shot.camera, &std::cell::RefCell::default())?;
                bar.inc(1);
                Ok(img)
            },
            |i, img| Ok(img.save_with_format(tmp.join(&shots[i as usize].file), image::ImageFormat::Png)?),
            |()| Ok(()),
        )?;
        bar.finish_and_clear();
    } else {
        let total = shots.iter().map(|s| if s.moving { frames } else { 1 }).sum();
        let bar = progress_bar(total, "frames");
        for shot in &shots {
            // the labels' places from frame to frame, as `versor render` keeps them
            let memory = std::cell::RefCell::new(crate::render::labels::Memory::default());
            let frame_at = |i: u64| -> anyhow::Result<image::RgbaImage> {
                check_interrupt()?;
                let scene =
                    if i == 0 { shot.first.clone() } else { shot.frames_of.at(shot.time + i as f64 / args.fps) };
                let img = drawing.picture(&scene, &shot.camera, &memory)?;
                bar.inc(1);
                Ok(img)
            };
            let path = tmp.join(&shot.file);
            if shot.moving {
                let f = std::fs::File::create(&path).with_context(|| format!("writing {}", path.display()))?;
                write_gif(args, f, frames, frame_at)?;
            } else {
                frame_at(0)?.save_with_format(&path, image::ImageFormat::Png)?;
            }
        }
        bar.finish_and_clear();
    }
    dest.commit()?;
    let (w, h) = (args.width, args.height);
    // (each at its file's moment unless --time named one)
    let at = args.time.map(|t| format!(", t = {} s", short(t))).unwrap_or_default();
    let moving = shots.iter().filter(|s| s.moving).count() as u64;
    let animations = if frames > 1 {
        format!(", {} of {} at {} fps", count(moving, "animation"), count(frames, "frame"), short(args.fps))
    } else {
        String::new()
    };
    crate::say!("wrote {} to {} ({w}x{h}{at}{animations})", count(shots.len() as u64, "slide"), args.output.display());
    Ok(())
}

pub(super) fn run_render(args: &RenderArgs) -> anyhow::Result<()> {
    // a folder: a lecture's slides, a picture each
    let scene = &args.scene.scene;
    if crate::scene::SceneDoc::is_folder(scene) {
        return render_slides(args, scene);
    }
    let doc = args.scene.load()?;
    let time = check_time(args.time.or(doc.time_s).unwrap_or(0.0))?;
    let frames_of = crate::scene::Frames::new(&doc);
    let first = frames_of.at(time);
    let camera = parse_camera(args.camera.as_deref(), &first.views[0])?;
    let out = render_output(args)?;
    let frames = frame_count(args, &out, &first)?;
    check_fps(args.fps)?;
    check_samples(args.samples)?;
    if matches!(out, RenderOutput::Gif(..)) {
        check_gif(args, false)?;
    }
    // check the destination before any GPU work
    let out = out.opened()?;
    let drawing = Drawing::new(args)?;
    let (w, h) = (args.width, args.height);
    let bar = progress_bar(frames, "frames");
    // the labels' places from frame to frame (see `labels::Memory`)
    let memory = std::cell::RefCell::new(crate::render::labels::Memory::default());
    let frame_at = |i: u64| -> anyhow::Result<image::RgbaImage> {
        check_interrupt()?;
        let t = time + i as f64 / args.fps;
        let scene = if i == 0 { first.clone() } else { frames_of.at(t) };
        drawing.picture(&scene, &camera, &memory)
    };
    if let Some(n) = args.bench {
        bench(&drawing, &first, &camera, n, (w, h))?;
    }
    // an animation's frame, counted on the progress bar
    let counted = |i: u64| -> anyhow::Result<image::RgbaImage> {
        let img = frame_at(i)?;
        bar.inc(1);
        Ok(img)
    };
    match out {
        RenderOutput::Stdout => {
            let img = frame_at(0)?;
            // (encoded whole first: an error leaves nothing half written on the pipe)
            let mut png = Vec::new();
            img.write_to(&mut io::Cursor::new(&mut png), image::ImageFormat::Png).context("encoding the PNG")?;
            let mut stdout = io::stdout().lock();
            stdout.write_all(&png).and_then(|()| stdout.flush()).context("writing to stdout")?;
            crate::say!("wrote a PNG to standard output ({w}x{h}, t = {} s)", short(time));
        }
        RenderOutput::Png(p, dest) => {
            let img = frame_at(0)?;
            img.save_with_format(dest.path(), image::ImageFormat::Png)
                .with_context(|| format!("writing {}", p.display()))?;
            dest.commit()?;
            crate::say!("wrote {} ({w}x{h}, t = {} s)", p.display(), short(time));
        }
        RenderOutput::Gif(p, dest) => {
            write_gif(args, dest.file()?, frames, counted)?;
            dest.commit()?;
            bar.finish_and_clear();
            crate::say!("wrote {} ({}, {w}x{h}, {} fps)", p.display(), count(frames, "frame"), short(args.fps));
        }
        RenderOutput::Dir(d, dest) => {
            let tmp = dest.path().to_path_buf();
            std::fs::create_dir_all(&tmp).map_err(|e| user_error(format!("-o {}: cannot create: {e}", d.display())))?;
            // (the folder of frames goes with `dest` if this fails)
            draw_and_encode(
                frames,
                counted,
                |i, img| Ok(img.save_with_format(tmp.join(format!("frame_{i:04}.png")), image::ImageFormat::Png)?),
                |()| Ok(()),
            )?;
            dest.commit()?;
            bar.finish_and_clear();
            crate::say!("wrote {} to {} ({w}x{h}, {} fps)", count(frames, "frame"), d.display(), short(args.fps));
        }
    }
    Ok(())
}

/// What `-o` names: standard output, a PNG, a GIF or a folder of frames (refused
/// where it names none of them).
fn render_output(args: &RenderArgs) -> anyhow::Result<RenderOutput> {
    let text = args.output.to_string_lossy();
    let extension = args.output.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    // (a folder named as a picture, `-o out.png` where out.png is a folder, is refused
    // as one rather than filled with frames)
    let picture = matches!(extension.as_deref(), Some("png" | "gif"));
    Ok(if text == "-" {
        // (checked before any GPU work)
        refuse_terminal_stdout("versor render ... -o - | display", "-o OUT.png")?;
        RenderOutput::Stdout
    } else if text.ends_with('/') || (args.output.is_dir() && !picture) {
        RenderOutput::Dir(args.output.clone(), ())
    } else {
        match extension.as_deref() {
            Some("png") => RenderOutput::Png(args.output.clone(), ()),
            Some("gif") => RenderOutput::Gif(args.output.clone(), ()),
            // (a name with no extension is most likely a folder meant for frames)
            None => {
                return Err(user_error(format!(
                    "-o {text}: expected OUT.png, OUT.gif or DIR/ (numbered PNGs in a new folder: -o {text}/)"
                )));
            }
            Some(_) => return Err(user_error(format!("-o {text}: expected OUT.png, OUT.gif or DIR/"))),
        }
    })
}

/// The frames to draw to `out`: one for a PNG, `--frames` for an animation, or an
/// animated scene's period at `--fps` (one frame for a still one).
fn frame_count(args: &RenderArgs, out: &RenderOutput, first: &crate::scene::Scene) -> anyhow::Result<u64> {
    let frames = match (out, args.frames) {
        // (refused below, before anything else is said of it)
        (_, Some(0)) => 0,
        (RenderOutput::Png(..), Some(n)) if n > 1 => {
            return Err(user_error(format!("--frames {n} with a .png: use -o OUT.gif or -o DIR/ for an animation")));
        }
        (RenderOutput::Stdout, Some(n)) if n > 1 => {
            return Err(user_error(format!(
                "--frames {n} to standard output: one PNG goes there; use -o OUT.gif or -o DIR/ for an animation"
            )));
        }
        (RenderOutput::Png(..) | RenderOutput::Stdout, _) => 1,
        (_, Some(n)) => n,
        (_, None) => timing(args.fps, None, if first.animated { first.period_secs } else { 0.0 })?.frames(),
    };
    check_frames(frames)
}

/// `frames`, if at least one and at most [`MAX_FRAMES`].
fn check_frames(frames: u64) -> anyhow::Result<u64> {
    match frames {
        0 => Err(user_error("--frames 0: must be at least 1")),
        n if n > MAX_FRAMES => Err(user_error(format!("--frames {n}: above the bound of {MAX_FRAMES}"))),
        n => Ok(n),
    }
}

impl RenderOutput {
    /// The destination opened: a temporary file beside the picture or the GIF, or a
    /// new folder's, renamed into place once written whole (refused here, before any
    /// GPU work, where it cannot be made).
    fn opened(self) -> anyhow::Result<RenderOutput<AtomicFile>> {
        Ok(match self {
            RenderOutput::Stdout => RenderOutput::Stdout,
            RenderOutput::Png(p, ()) => {
                let f = AtomicFile::create(&p)?;
                RenderOutput::Png(p, f)
            }
            RenderOutput::Gif(p, ()) => {
                let f = AtomicFile::create(&p)?;
                RenderOutput::Gif(p, f)
            }
            RenderOutput::Dir(d, ()) => {
                let f = new_folder(&d, Some("NAME.png"))?;
                RenderOutput::Dir(d, f)
            }
        })
    }
}

/// `--bench N`: draws `first` N times and says the frame times (the records prepared,
/// drawn and read back), its circles and triangles, the adapter and the peak memory.
fn bench(
    drawing: &Drawing,
    first: &crate::scene::Scene,
    camera: &crate::render::Camera,
    n: u32,
    (w, h): (u32, u32),
) -> anyhow::Result<()> {
    let (gpu, target) = (&drawing.gpu, &drawing.target);
    let (mut times, mut triangles) = (Vec::new(), 0);
    for _ in 0..n.max(1) {
        let t0 = std::time::Instant::now();
        // render's two halves, to keep the frame's triangle count
        triangles = target.draw(&gpu.device, &gpu.queue, &drawing.renderer, first, camera);
        let pixels = target.read(&gpu.device, &gpu.queue);
        drawing.check_device()?;
        pixels?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    let mean = times.iter().sum::<f64>() / times.len() as f64;
    crate::say!(
        "frame time over {} at {w}x{h}: mean {mean:.2} ms, median {:.2} ms, min {:.2} ms ({} circles, {} triangles) on {}",
        count(times.len() as u64, "frame"),
        times[times.len() / 2],
        times[0],
        first.circle_count(),
        triangles,
        crate::render::gpu::describe(&gpu.adapter.get_info())
    );
    if let Some(rss) = crate::process::memory_mib("VmHWM") {
        crate::say!("peak resident memory: {rss:.0} MiB");
    }
    Ok(())
}

/// Draws frames 0..`frames` with `frame_at` on this thread while another thread
/// encodes them (`encode`, frames that wait for it side by side on the cores) and
/// hands the results to `consume` in frame order.
///
/// Why: encoding can take longer than drawing (a 1280×720 frame of the belt trick:
/// about 35 ms to draw, 60 ms more to reduce to 256 colours and compress for a GIF),
/// and one after the other left a core idle (60 such frames: 5.6 → 3.7 s). Each
/// frame is encoded on its own, so the output does not depend on how frames were
/// grouped. The first error, drawing or encoding, stops both.
fn draw_and_encode<T: Send>(
    frames: u64,
    mut frame_at: impl FnMut(u64) -> anyhow::Result<image::RgbaImage>,
    encode: impl Fn(u64, image::RgbaImage) -> anyhow::Result<T> + Sync,
    mut consume: impl FnMut(T) -> anyhow::Result<()> + Send,
) -> anyhow::Result<()> {
    use rayon::prelude::*;
    let batch = rayon::current_num_threads().max(1);
    let (tx, rx) = std::sync::mpsc::sync_channel::<(u64, image::RgbaImage)>(batch);
    std::thread::scope(|scope| {
        let encode = &encode;
        let encoder = scope.spawn(move || -> anyhow::Result<()> {
            let mut waiting = Vec::with_capacity(batch);
            while let Ok(first) = rx.recv() {
                waiting.push(first);
                waiting.extend(rx.try_iter().take(batch - 1));
                let done: Vec<anyhow::Result<T>> = waiting.par_drain(..).map(|(i, img)| encode(i, img)).collect();
                for t in done {
                    consume(t?)?;
                }
            }
            Ok(())
        });
        let mut drawn = Ok(());
        for i in 0..frames {
            match frame_at(i) {
                // a closed channel: the encoder stopped on an error, reported below
                Ok(img) => {
                    if tx.send((i, img)).is_err() {
                        break;
                    }
                }
                Err(e) => {
                    drawn = Err(e);
                    break;
                }
            }
        }
        drop(tx);
        let encoded = encoder.join().unwrap_or_else(|_| Err(anyhow::anyhow!("the encoder stopped")));
        drawn.and(encoded)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gif_delays_keep_the_rate_in_whole_hundredths() {
        // 30 fps: frames end at 3.33, 6.67, 10 hundredths, rounded 3, 7, 10
        assert_eq!(gif_delays_cs(30.0, 6).collect::<Vec<_>>(), [3, 4, 3, 3, 4, 3]);
        // 12 fps: 8.33, 16.67, 25
        assert_eq!(gif_delays_cs(12.0, 3).collect::<Vec<_>>(), [8, 9, 8]);
        assert_eq!(gif_delays_cs(2.5, 2).collect::<Vec<_>>(), [40, 40]);
        // ten seconds of frames last ten seconds, whether the rate divides 100 or not
        for fps in [7.0, 24.0, 29.97, 30.0, 50.0] {
            let n = (fps * 10.0_f64).round() as u64;
            let total: u64 = gif_delays_cs(fps, n).map(u64::from).sum();
            assert!((total as f64 - 100.0 * n as f64 / fps).abs() <= 0.5, "{fps}: {total}");
        }
        // the ends of the playable rates: no delay under 2 (slowed by viewers) or past u16
        for fps in [*GIF_FPS.start(), *GIF_FPS.end()] {
            assert!(gif_delays_cs(fps, 20).all(|d| d >= 2), "{fps}");
        }
        assert_eq!(gif_delays_cs(*GIF_FPS.start(), 1).next(), Some(50_000));
    }
}
