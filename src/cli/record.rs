//! `versor record`: a scene (or a folder of slides) to an `.rrd` file, a spawned or
//! running viewer, or a gRPC server.

use super::*;

/// The most points (line-strip vertices and positions, 12 bytes each) one recording
/// may hold: about 12 GB.
pub const MAX_RECORD_POINTS: u64 = 1_000_000_000;

/// Whether an executable named `name` is on PATH.
fn on_path(name: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| std::env::split_paths(&paths).any(|d| d.join(name).is_file()))
}

/// A recording's timing for `doc` with `args`' `--fps` and `--duration`, and whether
/// its scene moves, checked against [`MAX_RECORD_POINTS`].
fn record_timing(args: &RecordArgs, doc: &crate::scene::SceneDoc) -> anyhow::Result<(crate::rerun_sink::Timing, bool)> {
    let natural = crate::scene::build(doc, 0.0);
    let timing = timing(args.fps, args.duration, if natural.animated { natural.period_secs } else { 0.0 })?;
    // a recording is bounded too: 200k fibers for a minute at 30 fps would be 270 GB
    let frames = if natural.animated { timing.frames() } else { 1 };
    let per_frame = crate::rerun_sink::points_per_frame(&natural);
    let points = per_frame.saturating_mul(frames);
    if points > MAX_RECORD_POINTS {
        return Err(user_error(format!(
            "{per_frame} points per frame × {frames} frames is {points} points (about {} GB), above the bound of \
             {MAX_RECORD_POINTS}; fewer fibers, frames (--duration, --fps) or points per fiber (hopf.samples)",
            points * 12 / 1_000_000_000
        )));
    }
    Ok((timing, natural.animated))
}

/// A Rerun recording named `name` (a preset's, a scene file's or a slide's), of the
/// application `versor-NAME` (Rerun puts any character it does not take in an
/// application id as `-`, with a hash). Rerun keeps one blueprint (the layout) for
/// all the recordings of an application: with one for every versor recording, a
/// lecture's recordings opened together, or a second scene streamed to a viewer, all
/// took the layout of the last (the Hopf link's views laid out as the gimbal rig's).
fn recording_builder(name: &str) -> rerun::RecordingStreamBuilder {
    // (a view Ctrl+S saved is versor-SCENE-N already)
    let id = if name.starts_with("versor-") { name.to_owned() } else { format!("versor-{name}") };
    let app = rerun::ApplicationId::try_new(id).unwrap_or_else(|_| "versor".into());
    rerun::RecordingStreamBuilder::new(app).recording_name(name)
}

/// With `--spawn`: a viewer can be started (`rerun` on PATH, a display for its
/// window), said in one line where it cannot; nothing to check for `--connect`.
fn check_spawn(args: &RecordArgs) -> anyhow::Result<()> {
    if !args.spawn {
        return Ok(());
    }
    if !on_path("rerun") {
        return Err(user_error(
            "--spawn: no Rerun viewer (`rerun`) on PATH; install one with `pip install rerun-sdk==0.36.3`, \
             or write a file with -o OUT.rrd and open it later",
        ));
    }
    // the viewer is a window: without a display it cannot start, and says so at
    // length; one line here instead
    if !crate::process::has_display() {
        return Err(user_error(
            "--spawn: no display for the Rerun viewer (none of DISPLAY, WAYLAND_DISPLAY and WAYLAND_SOCKET is set); \
             write a file with -o OUT.rrd, or --serve and connect from a machine with one",
        ));
    }
    Ok(())
}

/// The stream `builder` makes to a viewer: one `--spawn` starts (or finds running),
/// or the one `--connect` names.
fn viewer_stream(args: &RecordArgs, builder: rerun::RecordingStreamBuilder) -> anyhow::Result<rerun::RecordingStream> {
    match &args.connect {
        Some(url) if !args.spawn => {
            builder.connect_grpc_opts(url.clone()).map_err(|e| user_error(format!("--connect {url}: {e}")))
        }
        _ => builder.spawn().map_err(|e| user_error(format!("--spawn: {e}"))),
    }
}

/// Why a viewer did not take what was sent to it, as one line.
fn viewer_error(args: &RecordArgs, e: impl std::fmt::Display) -> anyhow::Error {
    match &args.connect {
        Some(url) => {
            user_error(format!("--connect {url}: {e}; is a Rerun viewer running there? (start one with `rerun`)"))
        }
        None if args.spawn => user_error(format!("--spawn: the Rerun viewer did not take the recording: {e}")),
        None => anyhow::anyhow!("rerun: {e}"),
    }
}

/// `versor record --scene FOLDER -o DIR/`: each of a lecture's slides (the scene
/// files of FOLDER, [`crate::scene::SceneDoc::slides_in`]) as one recording,
/// `DIR/NAME.rrd` after the file's name and named so in the viewer, each what
/// recording its file alone with the same flags gives. Everything is checked before
/// the first is written, and the folder appears whole or not at all. With
/// `--connect` or `--spawn`, each is sent to the one viewer instead.
fn record_slides(args: &RecordArgs, dir: &str) -> anyhow::Result<()> {
    refuse_sets_with_folder(&args.scene.sets)?;
    let refuse = |what: String| {
        Err(user_error(format!(
            "{what}: a folder of slides is recorded to a folder of .rrd files, one a slide (-o DIR/), \
             or sent to a viewer, a recording a slide (--connect, --spawn)"
        )))
    };
    if args.serve {
        return refuse("--serve".to_owned());
    }
    let to_viewer = args.spawn || args.connect.is_some();
    let text = args.output.as_ref().map(|o| o.to_string_lossy()).unwrap_or_default();
    if let Some(out) = args.output.as_ref()
        && (text == "-" || !names_a_folder(out))
    {
        return refuse(format!("-o {text}"));
    }
    // (the flags first, so that a bad one is not taken for a slide's fault)
    timing(args.fps, args.duration, 0.0)?;
    let slides = lecture_slides(dir)?;
    let names = slide_names(&slides)?;
    let mut plans = Vec::with_capacity(slides.len());
    for ((path, doc), name) in slides.iter().zip(names) {
        let (timing, _) = record_timing(args, doc).map_err(|e| user_error(format!("{path}: {e:#}")))?;
        plans.push((name, doc, timing));
    }
    let rerr = |e: rerun::RecordingStreamError| anyhow::anyhow!("rerun: {e}");
    if to_viewer {
        // a recording a slide, each of its own application (one layout each), sent in
        // turn to the one viewer
        check_spawn(args)?;
        let bar = progress_bar(plans.len() as u64, "slides");
        for (i, (name, doc, timing)) in plans.iter().enumerate() {
            let rec = viewer_stream(args, recording_builder(name))?;
            let stats = crate::rerun_sink::record_until(&rec, doc, *timing, interrupted).map_err(rerr)?;
            if stats.stopped {
                let sent = format!("{i} of {} sent whole, {name} in part", count(plans.len() as u64, "slide"));
                return Err(Interrupted(sent.into()).into());
            }
            rec.flush_blocking().map_err(|e| viewer_error(args, e))?;
            bar.inc(1);
        }
        bar.finish_and_clear();
        let to = args.connect.as_ref().map_or_else(|| "the Rerun viewer".to_owned(), |url| url.clone());
        crate::say!("sent {} to {to}, a recording each", count(plans.len() as u64, "slide"));
        return Ok(());
    }
    let out = args.output.as_ref().context("an output")?;
    let dest = new_folder(out, None)?;
    let tmp = dest.path().to_path_buf();
    std::fs::create_dir_all(&tmp).map_err(|e| user_error(format!("-o {}: cannot create: {e}", out.display())))?;
    let bar = progress_bar(plans.len() as u64, "slides");
    for (name, doc, timing) in &plans {
        let file = tmp.join(format!("{name}.rrd"));
        let rec = recording_builder(name)
            .save(&file)
            .map_err(|e| user_error(format!("{}: cannot write: {e}", out.display())))?;
        let stats = crate::rerun_sink::record_until(&rec, doc, *timing, interrupted).map_err(rerr)?;
        if stats.stopped {
            return Err(Interrupted::default().into()); // the folder goes with `dest`
        }
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: flushing {}: {e}", file.display()))?;
        drop(rec); // writes the footer
        bar.inc(1);
    }
    check_interrupt()?;
    dest.commit()?;
    bar.finish_and_clear();
    crate::say!(
        "wrote {} to {}, a recording each; open them with `rerun {}*.rrd`",
        count(plans.len() as u64, "slide"),
        out.display(),
        crate::text::shell_word(&format!("{}/", text.trim_end_matches('/')))
    );
    Ok(())
}

pub(super) fn run_record(args: &RecordArgs) -> anyhow::Result<()> {
    use crate::rerun_sink;
    if crate::scene::SceneDoc::is_folder(&args.scene.scene) {
        return record_slides(args, &args.scene.scene);
    }
    let doc = args.scene.load()?;
    let (timing, animated) = record_timing(args, &doc)?;
    // (named after the preset or file, or the scene for standard input)
    let source = &args.scene.scene;
    let name = Path::new(source).file_stem().and_then(|s| s.to_str()).filter(|_| source != "-");
    let builder = recording_builder(name.unwrap_or(doc.scene.as_str()));
    let rerr = |e: rerun::RecordingStreamError| anyhow::anyhow!("rerun: {e}");
    if args.output.as_deref() == Some(std::path::Path::new("-")) {
        // (rerun would keep a recording meant for a terminal in memory and drop it)
        refuse_terminal_stdout("versor record ... -o - | rerun -", "a file with -o OUT.rrd")?;
        let rec = builder.stdout().map_err(|e| user_error(format!("-o -: {e}")))?;
        let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: writing to standard output: {e}"))?;
        drop(rec); // writes the footer
        let frames = count(stats.frames, "frame");
        if stats.stopped {
            // (what was sent is a whole recording, only shorter)
            return Err(Interrupted(format!("{frames} of {} written to standard output", doc.scene).into()).into());
        }
        crate::say!("wrote {frames} of {} to standard output", doc.scene);
        return Ok(());
    }
    if let Some(path) = &args.output {
        if !path.extension().is_some_and(|e| e.eq_ignore_ascii_case("rrd")) {
            return Err(user_error(format!("-o {}: a Rerun recording is written as OUT.rrd", path.display())));
        }
        let tmp = AtomicFile::create(path)?;
        let rec = builder.save(tmp.path()).map_err(|e| user_error(format!("{}: cannot write: {e}", path.display())))?;
        let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
        if stats.stopped {
            return Err(Interrupted::default().into()); // the temporary file goes with `tmp`
        }
        rec.flush_blocking().map_err(|e| anyhow::anyhow!("rerun: flushing {}: {e}", path.display()))?;
        drop(rec); // writes the footer
        check_interrupt()?;
        tmp.commit()?;
        // (a still scene is its one frame, whatever --duration asked)
        let span = if animated {
            format!("{} s at {} fps", short_fixed(timing.duration_secs), short(timing.fps))
        } else {
            "a still scene".to_owned()
        };
        crate::say!(
            "wrote {}: scene {}, {} ({span}), {} strips per frame; open it with `rerun {}`",
            path.display(),
            doc.scene,
            count(stats.frames, "frame"),
            stats.strips,
            crate::text::shell_word(&path.to_string_lossy())
        );
        return Ok(());
    }
    // the recording stream, and for --serve the host as a URL writes it
    let (rec, serve_host) = if args.spawn || args.connect.is_some() {
        check_spawn(args)?;
        (viewer_stream(args, builder)?, None)
    } else {
        let addr = args
            .bind
            .parse::<std::net::IpAddr>()
            .map_err(|_| user_error(format!("--bind {}: not an IP address", args.bind)))?;
        if args.port == 0 {
            // the port the system would pick could not be told to the viewer
            return Err(user_error("--port 0: choose a port in 1..=65535 (the viewer must be told it)"));
        }
        // rerun's server binds on its own thread, and a failure there (the port taken,
        // an address not of this machine) only ends the recording later as "server
        // thread shut down": try the address here first, and say why
        drop(
            std::net::TcpListener::bind((addr, args.port))
                .map_err(|e| user_error(format!("--serve on {}:{}: cannot listen there: {e}", args.bind, args.port)))?,
        );
        // rerun joins "host:port", as a URL does, so an IPv6 host goes in brackets
        let host = if addr.is_ipv6() { format!("[{addr}]") } else { addr.to_string() };
        let rec = builder
            .serve_grpc_opts(host.clone(), args.port, Default::default())
            .map_err(|e| user_error(format!("--serve on {}:{}: {e}", args.bind, args.port)))?;
        (rec, Some(host))
    };
    let stats = rerun_sink::record_until(&rec, &doc, timing, interrupted).map_err(rerr)?;
    if stats.stopped {
        return Err(Interrupted(format!("{} of {} sent", count(stats.frames, "frame"), doc.scene).into()).into());
    }
    rec.flush_blocking().map_err(|e| viewer_error(args, e))?;
    crate::say!("sent {} of {}", count(stats.frames, "frame"), doc.scene);
    if let Some(host) = serve_host {
        let url = format!("rerun+http://{host}:{}/proxy", args.port);
        crate::say!("serving on {url} — connect with `rerun --connect {url}`; Ctrl-C to stop");
        while !interrupted() {
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        crate::say!("stopped serving");
    }
    Ok(())
}
