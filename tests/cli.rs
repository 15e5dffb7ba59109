//! The `versor` command line, run as a user would run it.

mod common;

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn versor(args: &[&str], stdin: &str) -> Output {
    versor_bytes(args, stdin.as_bytes())
}

fn versor_bytes(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run versor");
    // a process that refuses its arguments may exit before reading stdin
    let _ = child.stdin.take().unwrap().write_all(stdin);
    child.wait_with_output().unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn numbers(s: &str) -> Vec<f64> {
    s.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()).map(|t| t.parse().unwrap()).collect()
}

fn assert_user_error(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "stderr: {}", stderr(o));
    let err = stderr(o);
    assert!(err.contains(needle), "expected {needle:?} in {err:?}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "one clear line, got {err:?}");
}

#[test]
fn converts_one_rotation() {
    // 90° yaw: q = (cos 45°, 0, 0, sin 45°)
    let o = versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees", "90", "0", "0"], "");
    assert!(o.status.success());
    let q = numbers(&stdout(&o));
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((q[0] - h).abs() < 1e-15 && q[1] == 0.0 && q[2] == 0.0 && (q[3] - h).abs() < 1e-15, "{q:?}");
    // negative numbers are values, not flags; a comma-separated argument works too
    let o = versor(&["convert", "--from", "rotvec", "--to", "axis-angle", "0,0,-1.5"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(numbers(&stdout(&o)), [0.0, 0.0, -1.0, 1.5]);
    assert!(stdout(&o).contains(','));
}

#[test]
fn a_scalar_last_quaternion_is_read_and_written_in_its_own_order() {
    // 90° about z, scalar last as scipy's as_quat() writes it: (0, 0, sin 45°, cos 45°)
    let h = "0.7071067811865476";
    let o = versor(&["convert", "--from", "quat:xyzw", "--to", "matrix", "0", "0", h, h], "");
    assert!(o.status.success(), "{}", stderr(&o));
    let m = numbers(&stdout(&o));
    let want = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!(m.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-15), "{m:?}");
    // from one order to the other only reorders: the sign of w < 0 is kept, and
    // `quat:wxyz` is `quat`
    let o = versor(&["convert", "--from", "quat:wxyz", "--to", "quat:xyzw"], "-0.5,0.5,-0.5,0.5\n");
    assert_eq!(stdout(&o), "0.5,-0.5,0.5,-0.5\n");
    let o = versor(&["convert", "--from", "quat:xyzw", "--to", "quat"], "0.5 -0.5 0.5 -0.5\n");
    assert_eq!(stdout(&o), "-0.5 0.5 -0.5 0.5\n");
    // any other rotation comes out with the canonical sign, w ≥ 0 last
    let o = versor(&["convert", "--from", "rotvec", "--to", "quat:xyzw", "0", "0", "-1.5"], "");
    let q = numbers(&stdout(&o));
    assert!(q[3] > 0.0 && q[2] < 0.0 && q[0] == 0.0 && q[1] == 0.0, "{q:?}");
    assert_user_error(&versor(&["convert", "--from", "quat:zyxw", "--to", "quat"], ""), "quat:xyzw");
    assert_user_error(
        &versor(&["convert", "--from", "quat:xyzw", "--to", "quat", "0", "0", "0"], ""),
        "quat:xyzw (x y z w)",
    );
}

#[test]
fn streams_rows_in_order_with_round_trip_digits() {
    let input = "1,0,0,0\n0.5 0.5 0.5 0.5\n0, 0, 0, 2\n";
    let o = versor(&["convert", "--from", "quat", "--to", "matrix"], input);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let rows: Vec<&str> = out.lines().collect();
    assert_eq!(rows.len(), 3);
    assert_eq!(numbers(rows[0]), [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    // (0.5, 0.5, 0.5, 0.5) is the 120° turn about (1,1,1): x→y→z→x
    assert_eq!(numbers(rows[1]), [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    // z half turn after normalizing (0,0,0,2)
    assert_eq!(numbers(rows[2]), [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0]);
    assert!(!rows[1].contains(','), "space-separated in, space-separated out");
    // every printed number round-trips: convert back and compare bit for bit
    let o2 = versor(&["convert", "--from", "matrix", "--to", "quat"], &out);
    let q: Vec<f64> = numbers(&stdout(&o2));
    assert_eq!(q[4..8], [0.5, 0.5, 0.5, 0.5]);
}

#[test]
fn all_24_conventions_round_trip_through_the_cli() {
    let matrix = "0.36,0.48,-0.8,-0.8,0.6,0.0,0.48,0.64,0.6\n"; // a rotation (det 1)
    for seq in versor::math::euler::EulerSequence::all() {
        let kind = format!("euler:{seq}");
        let angles = stdout(&versor(&["convert", "--from", "matrix", "--to", &kind], matrix));
        let back = stdout(&versor(&["convert", "--from", &kind, "--to", "matrix"], &angles));
        let (a, b) = (numbers(matrix), numbers(&back));
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() < 1e-15, "{seq}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn to_all_prints_every_representation_as_to_each_would() {
    // yaw 30°, pitch 90°, roll 10° in ZYX: at lock there, and not in most others
    let values = ["30", "90", "10"];
    let all = versor(&[&["convert", "--from", "euler:ZYX", "--to", "all", "--degrees"][..], &values].concat(), "");
    assert!(all.status.success(), "{}", stderr(&all));
    let text = stdout(&all);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 7 + 24, "{text}");
    let mut locked = 0;
    for line in &lines {
        let (name, rest) = line.split_once("  ").unwrap();
        // each line: what `--to NAME` prints, and its lock warning as a mark
        let one = versor(&[&["convert", "--from", "euler:ZYX", "--to", name, "--degrees"][..], &values].concat(), "");
        assert!(one.status.success(), "{name}: {}", stderr(&one));
        let (numbers, mark) = match rest.trim().split_once("   (") {
            Some((n, m)) => (n, Some(m)),
            None => (rest.trim(), None),
        };
        assert_eq!(numbers, stdout(&one).trim(), "{name}");
        assert_eq!(mark.is_some(), stderr(&one).contains("gimbal lock"), "{name}: {line}");
        locked += usize::from(mark.is_some());
    }
    assert!(lines[0].starts_with("quat ") && lines[12].starts_with("euler:ZYX "), "{text}");
    assert!((1..24).contains(&locked), "{locked} conventions at lock");
    // one rotation only: a stream of rows is refused, as is a wrong count
    assert_user_error(&versor(&["convert", "--from", "quat", "--to", "all"], "1 0 0 0\n"), "--to all: one rotation");
    assert_user_error(&versor(&["convert", "--from", "quat", "--to", "all", "1", "0", "0"], ""), "expected 4 numbers");
}

#[test]
fn gibbs_vectors_convert_and_a_half_turn_has_none() {
    // 120° about (1, 1, 1)/√3: tan 60° = √3, so g = (1, 1, 1) (Schaub & Junkins' CRP)
    let o = versor(&["convert", "--from", "gibbs", "--to", "axis-angle", "--degrees", "1", "1", "1"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Vec<f64> = stdout(&o).split_whitespace().map(|x| x.parse().unwrap()).collect();
    let third = 1.0 / 3f64.sqrt();
    assert!(v[..3].iter().all(|x| (x - third).abs() < 1e-15) && (v[3] - 120.0).abs() < 1e-12, "{v:?}");
    // and back from the quaternion of 90° about z: (0, 0, tan 45°)
    let half = std::f64::consts::FRAC_1_SQRT_2.to_string();
    let o = versor(&["convert", "--from", "quat", "--to", "gibbs", &half, "0", "0", &half], "");
    let g: Vec<f64> = stdout(&o).split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert!(g[0] == 0.0 && g[1] == 0.0 && (g[2] - 1.0).abs() < 1e-15, "{g:?}");
    // a half-turn among rows: refused by its row, nothing written
    let o = versor(&["convert", "--from", "quat", "--to", "gibbs"], "1 0 0 0\n0 0 1 0\n");
    assert_user_error(&o, "row 2: a half-turn (180°) has no Gibbs vector");
    assert!(stdout(&o).is_empty(), "{}", stdout(&o));
    // --to all says so on its line and prints the rest
    let o = versor(&["convert", "--from", "axis-angle", "--to", "all", "--degrees", "0", "1", "0", "180"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.lines().any(|l| l.starts_with("gibbs ") && l.ends_with("none: infinite at a half-turn")), "{text}");
    assert!(text.lines().any(|l| l.starts_with("mrp ")) && text.lines().count() == 31, "{text}");
}

#[test]
fn gimbal_lock_warns_once_and_still_reproduces() {
    let rows = "0 90 10\n5 5 5\n20 90 0\n-30 -90 40\n";
    let o = versor(&["convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--degrees"], rows);
    assert!(o.status.success());
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("gimbal lock in 3 of 4 rows") && err.contains("first: row 1"), "{err}");
    // a file of one row: no count of one
    let one = stderr(&versor(&["convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--degrees"], "0 90 10\n"));
    assert!(one.contains("warning: gimbal lock in the one row: "), "{one}");
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    // ZYX at pitch 90°: only yaw − roll is determined; roll set to 0
    assert_eq!(numbers(lines[0])[2], 0.0);
    assert!((numbers(lines[0])[0] + 10.0).abs() < 1e-9, "{}", lines[0]);
    let back = stdout(&versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees"], &out));
    let orig = stdout(&versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees"], rows));
    for (a, b) in back.lines().zip(orig.lines()) {
        let (a, b) = (numbers(a), numbers(b));
        let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
        assert!((dot.abs() - 1.0).abs() < 1e-12, "{a:?} vs {b:?}");
    }
}

#[test]
fn matrices_near_a_rotation_are_projected_and_others_refused() {
    let near = "1.0000004 0 0 0 1 0 0 0 0.9999996";
    let o = versor(&["convert", "--from", "matrix", "--to", "quat", near], "");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(numbers(&stdout(&o)), [1.0, 0.0, 0.0, 0.0]);
    assert_user_error(
        &versor(&["convert", "--from", "matrix", "--to", "quat", "1 0 0 0 1 0 0 0 -1"], ""),
        "reflection",
    );
    assert_user_error(
        &versor(&["convert", "--from", "matrix", "--to", "quat", "1.01 0 0 0 1 0 0 0 1"], ""),
        "not orthogonal",
    );
    assert_user_error(
        &versor(&["convert", "--from", "matrix", "--to", "quat"], "1 0 0 0 1 0 0 0 1\n0 0 0 0 0 0 0 0 0\n"),
        "row 2: the matrix is a reflection",
    );
    assert!(stderr(&o).is_empty(), "orthogonal to its digits: no word of it, {}", stderr(&o));
}

#[test]
fn a_matrix_written_as_three_rows_of_three_is_refused_with_how_to_join_them() {
    let o = versor(&["convert", "--from", "matrix", "--to", "quat"], "1 0 0\n0 1 0\n0 0 1\n");
    assert_user_error(&o, "row 1: expected 9 numbers for matrix (row-major 3x3), got 3");
    assert!(stderr(&o).contains("`paste -d' ' - - -`"), "{}", stderr(&o));
    // what the hint says to run, run: one row of nine, the identity
    let joined = std::process::Command::new("sh")
        .args(["-c", "printf '1 0 0\\n0 1 0\\n0 0 1\\n' | paste -d' ' - - -"])
        .output()
        .unwrap();
    let o = versor(&["convert", "--from", "matrix", "--to", "quat"], &String::from_utf8(joined.stdout).unwrap());
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(numbers(&stdout(&o)), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn one_rotation_s_angles_over_a_turn_in_radians_are_said_to_be_read_as_radians() {
    // a yaw of 90 typed without --degrees: 90 rad, which is 5157°
    for (kind, values) in [("euler:ZYX", vec!["90", "0", "0"]), ("axis-angle", vec!["0", "0", "1", "180"])] {
        let mut args = vec!["convert", "--from", kind, "--to", "quat"];
        args.extend(&values);
        let o = versor(&args, "");
        assert!(o.status.success(), "{}", stderr(&o));
        let err = stderr(&o);
        assert!(err.starts_with("warning: the angles were read as radians") && err.contains("--degrees"), "{err}");
        args.push("--degrees");
        assert_eq!(stderr(&versor(&args, "")), "", "{kind} in degrees");
    }
    let o = versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "90", "0", "0"], "");
    assert!(stderr(&o).contains("(90 rad is 5157°"), "{}", stderr(&o));
    let o = versor(&["convert", "--from", "rotvec", "--to", "all", "0", "0", "7"], "");
    assert!(stderr(&o).contains("(7 rad is 401°"), "{}", stderr(&o));
    // a rotation vector whose Σx² overflows (|φ| = 5e200 rad) is still one over a turn
    let o = versor(&["convert", "--from", "rotvec", "--to", "quat", "3e200", "4e200", "0"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).starts_with("warning: the angles were read as radians (5e200 rad is"), "{}", stderr(&o));
    // and one whose degrees are past f64::MAX, in radians alone
    let o = versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "-1e308", "0", "0"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).starts_with("warning: the angles were read as radians (1e308 rad, over a whole turn)"),
        "{}",
        stderr(&o)
    );
    // within a turn, or rows (angles unwrapped over many turns are data): nothing
    assert_eq!(stderr(&versor(&["convert", "--from", "euler:ZYX", "--to", "quat", "3", "-1.5", "6"], "")), "");
    assert_eq!(stderr(&versor(&["convert", "--from", "euler:ZYX", "--to", "quat"], "90 0 0\n")), "");
}

#[test]
fn an_angle_in_degrees_over_many_turns_keeps_its_exact_part_of_a_turn() {
    // 10¹⁷ ≡ 280 (mod 360) and 10¹⁷ + 720·k the same rotation: by number theory
    // (10¹⁷ ≡ 0 mod 40 and ≡ 1 mod 9), not by the float's arithmetic
    let yaw = |args: &[&str]| -> f64 {
        let o = versor(args, "");
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o).split_whitespace().next().and_then(|t| t.parse().ok()).unwrap()
    };
    let a = yaw(&["convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--degrees", "1e17", "0", "0"]);
    assert!((a + 80.0).abs() < 1e-12, "{a}");
    // 1000000.5° = 2777 turns + 280.5°, and about −z the same as −79.5° about z
    let a = yaw(&["convert", "--from", "axis-angle", "--to", "euler:ZYX", "--degrees", "0", "0", "-1", "1000000.5"]);
    assert!((a - 79.5).abs() < 1e-12, "{a}");
    // a rotation vector's length too: (0, −600000, −800000)° is 1000000° (2777 turns and
    // 280°) about −(0, 0.6, 0.8), so 80° about (0, 0.6, 0.8)
    let o = versor(&["convert", "--from", "rotvec", "--to", "axis-angle", "--degrees", "0", "-600000", "-800000"], "");
    let v: Vec<f64> = stdout(&o).split_whitespace().map(|t| t.parse().unwrap()).collect();
    assert!((v[3] - 80.0).abs() < 1e-12 && (v[1] - 0.6).abs() < 1e-15 && (v[2] - 0.8).abs() < 1e-15, "{v:?}");
}

#[test]
fn one_rotation_s_angle_too_large_to_hold_its_turn_is_said_to_be_imprecise() {
    // 1e17 is a multiple of 16 (2⁵⁶ ≤ 1e17 < 2⁵⁷: steps of 2⁴), in degrees or radians
    let warned = |args: &[&str]| {
        let o = versor(args, "");
        assert!(o.status.success(), "{}", stderr(&o));
        stderr(&o)
    };
    let e = warned(&["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees", "1e17", "0", "0"]);
    assert_eq!(
        e,
        "warning: an angle of 1e17° is held by its float only to steps of 16°, so the rotation it names is not known any closer\n"
    );
    let e = warned(&["convert", "--from", "rotvec", "--to", "quat", "0", "1e17", "0"]);
    assert!(e.contains("an angle of 1e17 rad is held by its float only to steps of 16 rad"), "{e}");
    let e = warned(&["convert", "--from", "axis-angle", "--to", "quat", "--degrees", "0", "0", "1", "-1e300"]);
    assert!(e.contains("an angle of 1e300° is held"), "{e}");
    // steps of 2⁻²³° ≈ 1.2e-7° = 2.1e-9 rad: past the 1e-9 rad the readouts hold
    assert!(
        warned(&["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees", "1e9", "0", "0"])
            .contains("1.19209e-7°")
    );
    // many turns that a float still holds to a hair: nothing
    for values in [["1e6", "0", "0"], ["720", "-3600", "1e8"]] {
        let mut args = vec!["convert", "--from", "euler:ZYX", "--to", "quat", "--degrees"];
        args.extend(values);
        assert_eq!(warned(&args), "", "{values:?}");
    }
    // (a quaternion or a matrix holds no angle)
    assert_eq!(warned(&["convert", "--from", "quat", "--to", "rotvec", "1e17", "1", "0", "0"]), "");
}

#[test]
fn a_matrix_to_four_decimals_is_read_as_the_nearest_rotation_and_said_so() {
    // R_z(45°) to four decimals is 0.99998 R_z(45°), whose nearest rotation is R_z(45°):
    // q = (cos 22.5°, 0, 0, sin 22.5°) to the last digit or so
    let rounded = "0.7071 -0.7071 0 0.7071 0.7071 0 0 0 1";
    let (c, s) = (22.5f64.to_radians().cos(), 22.5f64.to_radians().sin());
    let o = versor(&["convert", "--from", "matrix", "--to", "quat", rounded], "");
    assert!(o.status.success(), "{}", stderr(&o));
    let q = numbers(&stdout(&o));
    assert!((q[0] - c).abs() < 1e-15 && q[1] == 0.0 && q[2] == 0.0 && (q[3] - s).abs() < 1e-15, "{q:?}");
    let err = stderr(&o);
    assert!(err.starts_with("warning: the matrix is not orthogonal to 1e-6 (max |M^T M − I| = 1.9e-5)"), "{err}");
    assert!(err.contains("read as the nearest rotation") && err.lines().count() == 1, "{err}");
    // `--to all` says it once, after its lines
    let o = versor(&["convert", "--from", "matrix", "--to", "all", rounded], "");
    assert!(o.status.success() && stderr(&o).lines().count() == 1, "{}", stderr(&o));
    // rows: how many, the first, the furthest off
    let rows = format!("1 0 0 0 1 0 0 0 1\n{rounded}\n0.8660 -0.5 0 0.5 0.8660 0 0 0 1\n");
    let o = versor(&["convert", "--from", "matrix", "--to", "euler:ZYX", "--degrees"], &rows);
    assert!(o.status.success(), "{}", stderr(&o));
    let yaw: Vec<f64> = stdout(&o).lines().map(|l| numbers(l)[0]).collect();
    // (the third as scipy's `Rotation.from_matrix(...).as_euler("ZYX", degrees=True)` reads it)
    assert!(yaw[0] == 0.0 && (yaw[1] - 45.0).abs() < 1e-12 && (yaw[2] - 30.00072778).abs() < 1e-7, "{yaw:?}");
    let err = stderr(&o);
    assert!(err.starts_with("warning: 2 of 3 rows (first: row 2) are not orthogonal to 1e-6"), "{err}");
    assert!(err.contains("up to 4.4e-5)"), "the furthest off of the two: {err}");
}

#[test]
fn blank_and_comment_lines_keep_their_place() {
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "# w x y z\n1 0 0 0\n\n  \n0 1 0 0\n");
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<String> = stdout(&o).lines().map(str::to_owned).collect();
    assert_eq!(lines.len(), 5, "{lines:?}");
    assert_eq!(lines[0], "# w x y z");
    assert!(lines[2].is_empty() && lines[3].is_empty());
    assert!((numbers(&lines[4])[0] - std::f64::consts::PI).abs() < 1e-15, "{lines:?}");
    // a spreadsheet's byte-order mark before the first row is not part of a number
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "\u{feff}1,0,0,0\n");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "0.0,0.0,0.0\n");
    // a bad row after them is still named by its line
    assert_user_error(&versor(&["convert", "--from", "quat", "--to", "rotvec"], "# h\n\n1 0 0\n"), "row 3");
    // a header row is refused, saying how to keep it
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "w,x,y,z\n1,0,0,0\n");
    assert_user_error(&o, "row 1: \"w\" is not a number (a header row is read as a comment when it starts with #)");
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "#w,x,y,z\n1,0,0,0\n");
    assert_eq!(stdout(&o), "#w,x,y,z\n0.0,0.0,0.0\n");
    // a first row of numbers with one that is not read is no header
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "1, 0x1, 0, 0\n");
    assert_user_error(&o, "row 1: \"0x1\" is not a number");
    assert!(!stderr(&o).contains("header"), "{}", stderr(&o));
    // UTF-16 (Windows PowerShell's `>`, with its byte-order mark): said, with the mend
    let utf16: Vec<u8> =
        [0xff, 0xfe].into_iter().chain("1,0,0,0\n".encode_utf16().flat_map(u16::to_le_bytes)).collect();
    let o = versor_bytes(&["convert", "--from", "quat", "--to", "rotvec"], &utf16);
    assert_user_error(&o, "row 1: UTF-16 text, not UTF-8");
    assert!(stderr(&o).contains("iconv -f UTF-16 -t UTF-8"), "{}", stderr(&o));
}

#[test]
fn huge_values_convert_to_finite_numbers() {
    for (from, to, values) in
        [("rotvec", "mrp", "1e308 0 0"), ("mrp", "quat", "1e200 0 0"), ("axis-angle", "quat", "1e308 0 0 1")]
    {
        let o = versor(&["convert", "--from", from, "--to", to, values], "");
        assert!(o.status.success(), "{}", stderr(&o));
        let n = numbers(&stdout(&o));
        assert!(!n.is_empty() && n.iter().all(|x| x.is_finite() && x.abs() <= 1.0), "{from} {values}: {}", stdout(&o));
    }
}

#[test]
fn bad_input_names_the_row_or_flag() {
    let q = ["convert", "--from", "quat", "--to", "rotvec"];
    assert_user_error(&versor(&q, "1,0,0,0\n1,0,0\n"), "row 2: expected 4 numbers");
    assert_user_error(&versor(&q, "0,0,0,0\n"), "row 1: the quaternion is zero");
    assert_user_error(&versor(&q, "1,nan,0,0\n"), "row 1: value 2 is not finite");
    assert_user_error(&versor(&q, "1,0,inf,0\n"), "row 1: value 3 is not finite");
    assert_user_error(&versor(&q, "w,x,y,z\n"), "row 1: \"w\" is not a number");
    // a spreadsheet's semicolons and quotes: said as what they are, on any row
    assert_user_error(&versor(&q, "1,0,0,0\n1;0;0;0\n"), "row 2: \"1;0;0;0\" is not a number (fields are separated");
    assert_user_error(&versor(&q, "\"1\",\"0\",\"0\",\"0\"\n"), "(numbers are read without quotes");
    // a value left out is not skipped (it would shift the others into its place)
    assert_user_error(&versor(&q, "1,0,0,0\n1,,0,0,0\n"), "row 2: field 2 is empty");
    assert_user_error(&versor(&q, "1,0,0,0,\n"), "row 1: field 5 is empty");
    // an input with no line ends (`< /dev/zero`) is refused after a row's bound, not
    // held until the memory runs out
    assert_user_error(
        &versor(&q, &format!("1,0,0,0\n{}", "0 ".repeat(40_000))),
        "row 2: over 64 KiB without a line's end",
    );
    assert_user_error(
        &versor(&["convert", "--from", "euler:XXY", "--to", "quat", "1", "2", "3"], ""),
        "invalid Euler sequence",
    );
    assert_user_error(
        &versor(&["convert", "--from", "euler:Zyx", "--to", "quat", "1", "2", "3"], ""),
        "invalid Euler sequence",
    );
    assert_user_error(&versor(&["convert", "--from", "quaternion", "--to", "quat"], ""), "unknown rotation kind");
    // another program's names, and Euler sequences named by their angles: what they meant
    for (kind, says) in [
        ("quaternion", "\"quaternion\" (did you mean quat?)"),
        ("QUAT", "(did you mean quat?)"),
        ("rotation_vector", "(did you mean rotvec?)"),
        ("DCM", "(did you mean matrix?)"),
        ("matirx", "(did you mean matrix?)"),
        ("rotvek", "(did you mean rotvec?)"),
        ("rodrigues", "(the classical Rodrigues parameters n tan(θ/2) are gibbs; OpenCV's Rodrigues vector is rotvec)"),
        ("euler", "(an Euler kind names its sequence: euler:ZYX intrinsic, euler:zyx extrinsic)"),
        ("euler:ypr", "invalid Euler sequence \"ypr\" (yaw, pitch, roll is ZYX: a sequence names axes, not angles)"),
        ("euler:RPY", "\"RPY\" (roll, pitch, yaw about fixed axes, as ROS takes them, is xyz"),
        ("ypr", "\"ypr\" (yaw, pitch, roll is euler:ZYX"),
        // the prefix in capitals: the sequence kept, its case its meaning
        ("Euler:ZYX", "\"Euler:ZYX\" (did you mean euler:ZYX?)"),
        ("EULER:zxz", "(did you mean euler:zxz?)"),
        ("axis-angle:deg", "(degrees are a flag: --degrees, for every angle in and out)"),
        // a list of kinds
        ("quat,matrix", "2 kinds: --from and --to take one each (`--to all` writes every kind of one rotation)"),
        ("euler:ZXY, euler:yxz", "2 kinds: --from and --to take one each"),
    ] {
        assert_user_error(&versor(&["convert", "--from", "quat", "--to", kind, "1", "0", "0", "0"], ""), says);
    }
    assert_user_error(&versor(&["convert", "--from", "bogus", "--to", "quat"], ""), "\"bogus\": expected quat");
    assert_user_error(
        &versor(&["convert", "--from", "axis-angle", "--to", "quat", "0", "0", "0", "1"], ""),
        "axis is zero (only a zero angle may go with it)",
    );
    // no turn about no axis is the identity, as a log may write it
    let o = versor(&["convert", "--from", "axis-angle", "--to", "quat", "--degrees", "--", "0", "0", "0", "-0"], "");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1.0 0.0 0.0 0.0\n");
    // clap's own usage errors: exit 2, one line naming the flag
    assert_user_error(&versor(&["convert", "--to", "quat"], ""), "not provided: --from <KIND>");
    assert_user_error(&versor(&["render", "--scnee", "hopf", "-o", "x.png"], ""), "similar argument exists: '--scene'");
    assert_user_error(&versor(&["render", "--width", "abc", "-o", "x.png"], ""), "'--width <WIDTH>'");
    assert_user_error(&versor(&["rend"], ""), "'render'");
    // an option given before any command: which commands take it
    assert_user_error(
        &versor(&["--scene", "hopf"], ""),
        "(tip: the window's options follow `view`: `versor view --scene …`",
    );
    assert_user_error(&versor(&["--fullscreen"], ""), "`versor view --fullscreen`); try '--help'");
    assert_user_error(
        &versor(&["-o", "x.png"], ""),
        "`-o` is an option of `versor convert`, `versor record` and `versor render`",
    );
    assert_user_error(&versor(&["--bogus"], ""), "error: unexpected argument '--bogus' found; try '--help'");
    // a --set whose value was given apart: how to join it
    let apart = ["render", "--scene", "hopf", "--set", "hopf.count", "100", "-o", "x.png"];
    assert_user_error(&versor(&apart, ""), "(tip: `--set hopf.count=100`: SCENE.KEY=VALUE is one word)");
    assert_user_error(
        &versor(&["render", "--set", "hopf.count", "-o", "x.png"], ""),
        "as one word, as in `--set hopf.count=…`",
    );
    // help is not an error: stdout, exit 0, as clap writes it
    let o = versor(&["render", "--help"], "");
    assert!(o.status.success() && stdout(&o).contains("Usage: versor render"));
}

#[test]
fn output_file_is_complete_or_absent() {
    let dir = common::scratch_dir("cli");
    let good = dir.join("good.csv");
    let o = versor(&["convert", "--from", "quat", "--to", "mrp", "-o", good.to_str().unwrap()], "1,0,0,0\n0,1,0,0\n");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&good).unwrap(), "0.0,0.0,0.0\n1.0,0.0,0.0\n");
    let bad = dir.join("bad.csv");
    let o = versor(&["convert", "--from", "quat", "--to", "mrp", "-o", bad.to_str().unwrap()], "1,0,0,0\n0,0,0,0\n");
    assert_user_error(&o, "row 2");
    assert!(!bad.exists());
    let leftovers: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok()).map(|e| e.file_name()).collect();
    assert_eq!(leftovers.len(), 1, "no temporary files left: {leftovers:?}");
    let missing = dir.join("no/such/folder/out.csv");
    assert_user_error(
        &versor(&["convert", "--from", "quat", "--to", "mrp", "-o", missing.to_str().unwrap()], "1,0,0,0\n"),
        "does not exist",
    );
    // a folder that exists and takes no files (even for root): said before any work,
    // by every command that writes one
    if std::path::Path::new("/proc/self").is_dir() {
        for args in [
            &["convert", "--from", "quat", "--to", "mrp", "-o", "/proc/out.csv"][..],
            &["render", "--width", "8", "--height", "8", "-o", "/proc/out.png"],
            &["record", "--scene", "gimbal", "-o", "/proc/out.rrd"],
        ] {
            let o = versor(args, "1,0,0,0\n");
            assert_user_error(&o, "/proc/out.");
            assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_closed_stderr_or_a_full_stdout_is_no_panic() {
    // stderr closed before versor writes its warning (as `2>&1 | head -1` closes
    // it): the work is done and the run succeeds
    let dir = common::scratch_dir("cli-closed");
    let out = dir.join("angles.csv");
    let mut child = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["convert", "--from", "euler:ZYX", "--to", "euler:ZYX", "--degrees", "-o", out.to_str().unwrap()])
        .args(["10", "90", "20"])
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stderr.take());
    assert!(child.wait().unwrap().success());
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "-10.0 90.0 0.0\n");
    std::fs::remove_dir_all(&dir).unwrap();
    // a listing to a full disk is an error said in one line, not a panic
    if let Ok(full) = std::fs::File::create("/dev/full") {
        let o = Command::new(env!("CARGO_BIN_EXE_versor")).arg("scenes").stdout(full).output().unwrap();
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert_eq!(stderr(&o).trim(), "error: writing to stdout: No space left on device (os error 28)");
    }
}

#[test]
fn scenes_with_a_name_lists_what_that_scene_preset_or_file_starts_from() {
    let listing = |arg: &str| {
        let o = versor(&["scenes", arg], "");
        assert!(o.status.success(), "{}", stderr(&o));
        String::from_utf8(o.stdout).unwrap()
    };
    // a scene: its defaults, and no other scene's
    let gimbal = listing("gimbal");
    assert!(gimbal.starts_with("gimbal\n"), "{gimbal}");
    assert!(gimbal.contains("gimbal.demo = \"none\""), "{gimbal}");
    assert!(!gimbal.contains("hopf.") && !gimbal.contains("camera."), "{gimbal}");
    // a preset: the values its file sets, and the [camera] keys it gives
    let preset = listing("gimbal-lock-ypr");
    let file: toml::Table = std::fs::read_to_string("assets/gimbal-lock-ypr.toml").unwrap().parse().unwrap();
    assert!(preset.starts_with("gimbal-lock-ypr (scene gimbal: "), "{preset}");
    assert_eq!(file["gimbal"]["demo"].as_str(), Some("into-lock"));
    assert!(preset.contains("gimbal.demo = \"into-lock\""), "{preset}");
    let camera = file["camera"].as_table().unwrap();
    assert!(!camera.is_empty());
    for (k, v) in camera {
        let v = v.as_float().or_else(|| v.as_integer().map(|i| i as f64)).unwrap();
        assert!(preset.contains(&format!("camera.{k} = {v:?}")), "camera.{k} = {v:?} missing from:\n{preset}");
    }
    assert_eq!(preset.lines().filter(|l| l.trim_start().starts_with("camera.")).count(), camera.len());
    // a file of one's own
    let dir = common::scratch_dir("scenes-file");
    let f = dir.join("mine.toml");
    std::fs::write(&f, "scene = \"hopf\"\n[hopf]\ncount = 7\n").unwrap();
    let mine = listing(f.to_str().unwrap());
    assert!(mine.contains("(scene hopf)") && mine.contains("hopf.count = 7 "), "{mine}");
    std::fs::remove_dir_all(&dir).unwrap();
    assert_user_error(&versor(&["scenes", "no-such-scene"], ""), "scenes are");
}

#[test]
fn scenes_toml_prints_a_scene_file_that_loads_as_what_it_was_made_from() {
    use versor::scene::{SceneDoc, SceneName, params::PRESETS};
    // a preset: its own file, byte for byte, comments and all
    for p in PRESETS {
        let file = std::fs::read_to_string(format!("assets/{}.toml", p.name)).unwrap();
        assert_eq!(stdout(&versor(&["scenes", p.name, "--toml"], "")), file, "{}", p.name);
    }
    for name in SceneName::ALL {
        let text = stdout(&versor(&["scenes", name.as_str(), "--toml"], ""));
        // loads as the scene at its defaults
        let own = SceneDoc::load(name.as_str()).unwrap();
        assert_eq!(SceneDoc::from_toml(&text, "out.toml").unwrap(), own, "{name}:\n{text}");
        // every parameter written out, each under a comment that says what it does
        let lines: Vec<&str> = text.lines().collect();
        let keys: Vec<usize> =
            (1..lines.len()).filter(|&i| !lines[i].starts_with('#') && lines[i].contains(" = ")).skip(1).collect();
        assert_eq!(keys.len(), own.parameters().len(), "{name}:\n{text}");
        assert!(keys.iter().all(|&i| lines[i - 1].starts_with("# ")), "{name}:\n{text}");
        // the [camera] commented out is the scene's own: uncommented, the same view
        let camera = text.split("# [camera]\n").nth(1).expect("a commented [camera]");
        let uncommented: String =
            camera.lines().map(|l| format!("{}\n", l.trim_start_matches("# ").split(" #").next().unwrap())).collect();
        let placed = SceneDoc::from_toml(&format!("{text}[camera]\n{uncommented}"), "out.toml").unwrap();
        let (a, b) = (&versor::scene::build(&own, 0.0).views[0], &versor::scene::build(&placed, 0.0).views[0]);
        let off_deg = a.eye_direction.normalize().angle_between(b.eye_direction.normalize()).to_degrees();
        assert!(off_deg < 0.1 && (a.eye_distance - b.eye_distance).abs() <= 0.005, "{name}: {off_deg}°\n{uncommented}");
    }
    // a file: what it sets, loading as it does, its camera kept
    let dir = common::scratch_dir("scenes-toml");
    let f = dir.join("mine.toml");
    // (its description holding lines that read as a table and a key, which stay as they are)
    let description = "description = \"\"\"\nall\n[hopf]\ncount = 3\n\"\"\"\n";
    let file = format!("scene = \"hopf\"\ntitle = \"Mine\"\n{description}[hopf]\ncount = 7\n[camera]\ndistance = 20\n");
    std::fs::write(&f, file).unwrap();
    let text = stdout(&versor(&["scenes", f.to_str().unwrap(), "--toml"], ""));
    let mine = SceneDoc::load(f.to_str().unwrap()).unwrap();
    assert_eq!(SceneDoc::from_toml(&text, "out.toml").unwrap(), mine, "{text}");
    assert!(text.contains("# how far the main view stands") && !text.contains("# [camera]"), "{text}");
    // what cannot be one file: refused, and so is a file that does not load
    assert_user_error(&versor(&["scenes", dir.to_str().unwrap(), "--toml"], ""), "--toml prints one scene as a file");
    std::fs::write(&f, "scene = \"hopf\"\n[hopf]\ncont = 7\n").unwrap();
    assert_user_error(&versor(&["scenes", f.to_str().unwrap(), "--toml"], ""), "mine.toml:3:1: unknown field `cont`");
    assert_user_error(&versor(&["scenes", "--toml"], ""), "required");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn scenes_takes_sets_as_render_does_in_its_listing_and_its_file() {
    use versor::scene::{SceneDoc, params::HopfPattern};
    // a scene with two set: the file has them, says so, and loads as render loads them
    let sets = ["--set", "hopf.pattern=random", "--set", "hopf.count=100000"];
    let text = stdout(&versor(&[&["scenes", "hopf"][..], &sets, &["--toml"]].concat(), ""));
    let doc = SceneDoc::from_toml(&text, "out.toml").unwrap();
    assert_eq!((doc.hopf.pattern, doc.hopf.count), (HopfPattern::Random, 100_000), "{text}");
    assert_eq!(doc, SceneDoc::load_with("hopf", &["hopf.pattern=random".into(), "hopf.count=100000".into()]).unwrap());
    assert!(text.contains("#   --set hopf.pattern=random --set hopf.count=100000\n"), "{text}");
    // its commented camera is that of the scene as set: 16 · ∛(count / 1000) away (README)
    let distance = 16.0 * (100_000.0f64 / 1000.0).cbrt();
    assert!(text.contains(&format!("# distance = {:.2} ", distance)), "{distance}\n{text}");
    // a preset with one set: no longer its own file, but all of it kept and the set
    let text = stdout(&versor(&["scenes", "hopf-link", "--set", "hopf.tube_radius=0.1", "--toml"], ""));
    let (mine, own) = (SceneDoc::from_toml(&text, "out.toml").unwrap(), SceneDoc::load("hopf-link").unwrap());
    assert_eq!(mine.hopf.tube_radius, 0.1, "{text}");
    assert_eq!(SceneDoc { hopf: own.hopf.clone(), ..mine.clone() }, own, "{text}");
    assert!(text.starts_with("# from hopf-link --set hopf.tube_radius=0.1\n"), "{text}");
    // the listing
    let listing = stdout(&versor(&["scenes", "hopf-link", "--set", "hopf.tube_radius=0.1"], ""));
    assert!(listing.contains("hopf.tube_radius = 0.1 "), "{listing}");
    // a file on standard input, named so
    let piped = "scene = \"hopf\"\n[hopf]\ncount = 7\n";
    let listing = stdout(&versor(&["scenes", "-", "--set", "hopf.tube_radius=0.2"], piped));
    assert!(listing.starts_with("standard input (scene hopf)\n") && listing.contains("hopf.count = 7 "), "{listing}");
    let text = stdout(&versor(&["scenes", "-", "--set", "hopf.tube_radius=0.2", "--toml"], piped));
    assert!(text.starts_with("# from standard input --set hopf.tube_radius=0.2\n"), "{text}");
    // refused as render refuses them, in one line
    assert_user_error(&versor(&["scenes", "assets/", "--set", "hopf.count=3"], ""), "with a folder of slides");
    assert_user_error(&versor(&["scenes", "gimbal", "--set", "hopf.count=3"], ""), "a parameter of the hopf scene");
    assert_user_error(&versor(&["scenes", "hopf", "--set", "hopf.cont=3", "--toml"], ""), "cont");
    assert_user_error(&versor(&["scenes", "--set", "hopf.count=3"], ""), "required");
}

#[test]
fn view_without_a_display_says_what_needs_none() {
    // (and with no command at all, the same)
    for args in [&["view", "--scene", "hopf"][..], &[]] {
        let o = Command::new(env!("CARGO_BIN_EXE_versor"))
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("WAYLAND_SOCKET")
            .output()
            .unwrap();
        assert_user_error(&o, "cannot open a window");
        assert!(stderr(&o).contains("versor render") && stderr(&o).contains("versor record"), "{args:?}");
    }
    // set but empty is no display either; and a display that cannot be reached is said
    // in winit's words, without a source file of the machine versor was built on
    for (display, wayland) in [("", ""), (":987", "")] {
        let o = Command::new(env!("CARGO_BIN_EXE_versor"))
            .args(["view", "--scene", "hopf"])
            .env("DISPLAY", display)
            .env("WAYLAND_DISPLAY", wayland)
            .env_remove("WAYLAND_SOCKET")
            .output()
            .unwrap();
        assert_user_error(&o, "cannot open a window");
        assert!(!stderr(&o).contains(".rs:") && !stderr(&o).contains("os error at"), "{}", stderr(&o));
        if !display.is_empty() {
            // (which display was asked for)
            assert!(stderr(&o).contains(&format!("no display answers at DISPLAY={display} (")), "{}", stderr(&o));
        }
    }
}

#[test]
fn view_refuses_bad_input_before_opening_a_window() {
    let dir = common::scratch_dir("view");
    let txt = dir.join("shot.txt");
    assert_user_error(
        &versor(&["view", "--exit-after-frames", "1", "--screenshot", txt.to_str().unwrap()], ""),
        "expected a .png",
    );
    let missing = dir.join("no/such/folder/shot.png");
    assert_user_error(
        &versor(&["view", "--exit-after-frames", "1", "--screenshot", missing.to_str().unwrap()], ""),
        "does not exist",
    );
    assert_user_error(&versor(&["view", "--scene", "no-such-scene"], ""), "scenes are");
    assert_user_error(&versor(&["view", "--scene", "hopf", "--set", "hopf.count=-4"], ""), "hopf.count");
    assert_user_error(&versor(&["view", "--exit-after-frames", "0"], ""), "--exit-after-frames");
    assert_user_error(
        &versor(&["view", "--width", "100", "--height", "600"], ""),
        "100: expected a whole number of pixels, 320 to 16384",
    );
    assert_user_error(&versor(&["view", "--width", "1280×720", "--height", "720"], ""), "--width 1280 --height 720");
    assert_user_error(&versor(&["view", "--camera", "10,95"], ""), "--camera 10,95");
    // a negative azimuth is a value, not a flag (F12 prints them so)
    assert_user_error(&versor(&["view", "--camera", "-40,95"], ""), "--camera -40,95");
    assert_user_error(&versor(&["view", "--time", "nan"], ""), "--time NaN");
    assert_user_error(&versor(&["view", "--time", "-2e9"], ""), "within ±1e9");
    // a backend override naming nothing is said before any display is touched
    let o = Command::new(env!("CARGO_BIN_EXE_versor"))
        .args(["view", "--exit-after-frames", "1"])
        .env("DISPLAY", ":987")
        .env("WGPU_BACKEND", "bogus")
        .output()
        .unwrap();
    assert_user_error(&o, "WGPU_BACKEND=\"bogus\" names no backend");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "no file left behind");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_huge_pasted_value_comes_back_as_a_short_line() {
    let huge = "a".repeat(40_000);
    let deep = format!("{}{}", "[".repeat(20_000), "]".repeat(20_000));
    let set = format!("hopf.count=\"{huge}\"");
    let key = format!("hopf.{huge}=1");
    let deep_set = format!("hopf.count={deep}");
    let row = format!("{huge},0,0,1\n");
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (vec!["render", "--scene", "hopf", "--set", &set, "-o", "x.png"], "", "--set hopf.count="),
        (vec!["render", "--scene", "hopf", "--set", &key, "-o", "x.png"], "", "unknown key"),
        (vec!["render", "--scene", "hopf", "--set", &deep_set, "-o", "x.png"], "", "--set hopf.count=[[["),
        (vec!["render", "--scene", &huge, "-o", "x.png"], "", "unknown scene"),
        (vec!["convert", "--from", &huge, "--to", "quat"], "", "--from"),
        (vec!["convert", "--from", "quat", "--to", "matrix"], &row, "row 1"),
    ];
    for (args, stdin, needle) in cases {
        let o = versor(&args, stdin);
        assert_user_error(&o, needle);
        let err = stderr(&o);
        assert!(err.len() < 1000, "{} bytes: {}", err.len(), &err[..300.min(err.len())]);
        assert!(err.contains("characters)"), "the clipped value says how long it was: {err}");
    }
}

/// The README, as the repository holds it.
fn readme() -> String {
    doc("README.md")
}

/// A documentation file of the repository, by its path there.
fn doc(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// A command line split into words as a POSIX shell splits it, for the quoting the
/// README uses (single and double quotes, no expansions).
fn shell_words(line: &str) -> Vec<String> {
    let (mut words, mut word, mut quote, mut started) = (Vec::new(), String::new(), None, false);
    for c in line.chars() {
        match (quote, c) {
            (None, '\'' | '"') => (quote, started) = (Some(c), true),
            (Some(q), _) if c == q => quote = None,
            (None, c) if c.is_whitespace() => {
                if started {
                    words.push(std::mem::take(&mut word));
                }
                started = false;
            }
            _ => {
                word.push(c);
                started = true;
            }
        }
    }
    if started {
        words.push(word);
    }
    words
}

/// Every versor command the READMEs (the top one and the benches') and `--help` show
/// (code lines, the gallery's and the text's whole commands in backticks, each
/// subcommand's examples), with where it stands; the synopsis lines (`NAME|FILE`, `...`)
/// are not commands.
fn documented_commands() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut push = |place: String, line: &str| {
        // a comment, and the shell's redirections, what follows `&&` and the other side of
        // a pipe
        let line = line.split(" #").next().unwrap().split("&&").next().unwrap();
        let line = line.split("| ").find(|part| part.trim_start().starts_with("versor")).unwrap_or(line);
        let line = line.split(" < ").next().unwrap().split(" > ").next().unwrap();
        let line = line.split("  (").next().unwrap().trim();
        // (and a template: `--set hopf.count=N --width W`)
        let placeholder = |w: &str| w.len() == 1 && w.chars().all(|c| c.is_ascii_uppercase());
        let template = line.split([' ', '=']).any(placeholder);
        let synopsis = template || ["NAME|FILE", "FOLDER", "KIND ", "...", "[--"].iter().any(|s| line.contains(s));
        if line.starts_with("versor") && !synopsis {
            out.push((place, line.to_owned()));
        }
    };
    for file in ["README.md", "benches/README.md"] {
        commands_in(file, &doc(file), &mut push);
    }
    for sub in ["view", "render", "record", "convert", "scenes"] {
        let help = stdout(&versor(&[sub, "--help"], ""));
        for line in help.lines().filter(|l| l.starts_with("  versor ")) {
            push(format!("versor {sub} --help"), line);
        }
    }
    out
}

/// The commands of one Markdown file, `file` (named in each place), to `push`: code lines
/// (continued with `\`) and whole commands in backticks in its paragraphs.
fn commands_in(file: &str, text: &str, push: &mut dyn FnMut(String, &str)) {
    let mut in_code = false;
    // a code line continued with `\`, or a paragraph (a command in backticks may
    // run over a line's end), with the line it starts on
    let (mut joined, mut from) = (String::new(), 0);
    let prose = |from: usize, text: &str, push: &mut dyn FnMut(String, &str)| {
        let mut line = from;
        for (k, span) in text.split('`').enumerate() {
            let span = span.strip_prefix("target/release/").unwrap_or(span);
            // (a whole command names its scene; `versor render --theme light` in a
            // sentence names a flag)
            let whole = span.contains("--scene ") || span.starts_with("versor scenes");
            if k % 2 == 1 && span.starts_with("versor ") && whole {
                push(format!("{file}:{line}"), &span.replace('\n', " "));
            }
            line += span.matches('\n').count();
        }
    };
    for (i, line) in text.lines().chain([""]).enumerate() {
        if joined.is_empty() {
            from = i + 1;
        }
        if line.starts_with("```") || (!in_code && line.trim().is_empty()) {
            prose(from, &std::mem::take(&mut joined), push);
            in_code ^= line.starts_with("```");
        } else if in_code {
            joined.push_str(line.trim_start_matches("$ ").trim_end_matches('\\'));
            if !line.ends_with('\\') {
                push(format!("{file}:{from}"), &std::mem::take(&mut joined));
            }
        } else {
            joined.push_str(line);
            joined.push('\n');
        }
    }
}

#[test]
fn every_command_the_readme_and_the_help_show_is_one_versor_takes() {
    use clap::Parser;
    use versor::cli::{Cli, Command, SceneArgs};
    let commands = documented_commands();
    // (so that a change in how they are found cannot pass by finding none)
    assert!(commands.len() > 60, "{} commands found", commands.len());
    assert!(commands.iter().any(|(place, _)| place.starts_with("benches/")), "none from benches/README.md");
    for sub in ["view", "render", "record", "convert", "scenes"] {
        assert!(commands.iter().any(|(_, c)| shell_words(c).get(1).is_some_and(|w| w == sub)), "no {sub} shown");
    }
    for (place, line) in &commands {
        let cli = Cli::try_parse_from(shell_words(line))
            .unwrap_or_else(|e| panic!("{place}: `{line}`: {}", e.to_string().lines().next().unwrap_or("")));
        // the scene, its --set values and the camera, as the command would take them
        let (scene, camera) = match &cli.command {
            // (a folder: a lecture's slides, each of which must load)
            Some(Command::View(a)) if a.scene.as_deref().is_some_and(versor::scene::SceneDoc::is_folder) => {
                let slides = versor::scene::SceneDoc::slides_in(a.scene.as_deref().unwrap_or_default());
                let slides = slides.unwrap_or_else(|e| panic!("{place}: `{line}`: {}", e.0));
                (Some(SceneArgs { scene: slides[0].0.clone(), sets: a.sets.clone() }), a.camera.as_deref())
            }
            Some(Command::Render(a)) if versor::scene::SceneDoc::is_folder(&a.scene.scene) => {
                let slides = versor::scene::SceneDoc::slides_in(&a.scene.scene);
                let slides = slides.unwrap_or_else(|e| panic!("{place}: `{line}`: {}", e.0));
                (Some(SceneArgs { scene: slides[0].0.clone(), sets: a.scene.sets.clone() }), a.camera.as_deref())
            }
            Some(Command::Record(a)) if versor::scene::SceneDoc::is_folder(&a.scene.scene) => {
                let slides = versor::scene::SceneDoc::slides_in(&a.scene.scene);
                let slides = slides.unwrap_or_else(|e| panic!("{place}: `{line}`: {}", e.0));
                (Some(SceneArgs { scene: slides[0].0.clone(), sets: a.scene.sets.clone() }), None)
            }
            Some(Command::View(a)) => {
                let scene = a.scene.clone().map(|scene| SceneArgs { scene, sets: a.sets.clone() });
                (scene, a.camera.as_deref())
            }
            Some(Command::Render(a)) => (Some(a.scene.clone()), a.camera.as_deref()),
            Some(Command::Record(a)) => (Some(a.scene.clone()), None),
            Some(Command::Scenes(a)) if a.scene.as_deref().is_some_and(versor::scene::SceneDoc::is_folder) => {
                let listed = versor::cli::slides_listing(a.scene.as_deref().unwrap_or_default());
                listed.unwrap_or_else(|e| panic!("{place}: `{line}`: {e}"));
                (None, None)
            }
            Some(Command::Scenes(a)) => (a.scene.clone().map(|scene| SceneArgs { scene, sets: Vec::new() }), None),
            _ => (None, None),
        };
        if let Some(scene) = scene {
            let doc = scene.load().unwrap_or_else(|e| panic!("{place}: `{line}`: {e}"));
            let built = versor::scene::build(&doc, 0.0);
            let main = built.views.iter().find(|v| v.main).unwrap();
            versor::cli::parse_camera(camera, main).unwrap_or_else(|e| panic!("{place}: `{line}`: {e}"));
        }
    }
}

#[test]
fn the_readmes_convert_examples_print_what_it_shows() {
    let readme = readme();
    let lines: Vec<&str> = readme.lines().collect();
    let mut checked = 0;
    for (i, line) in lines.iter().enumerate() {
        let Some(cmd) = line.strip_prefix("$ ").filter(|c| c.contains("versor convert") && !c.contains('<')) else {
            continue;
        };
        // what the README prints under it, up to the next prompt or the block's end
        let shown: Vec<&str> =
            lines[i + 1..].iter().take_while(|l| !l.starts_with("$ ") && !l.starts_with("```")).copied().collect();
        let (stdin, cmd) = match cmd.split_once(" | ") {
            Some((printf, cmd)) => {
                let text = shell_words(printf).pop().unwrap();
                (text.replace("\\n", "\n"), cmd)
            }
            None => (String::new(), cmd),
        };
        let words = shell_words(cmd);
        let args: Vec<&str> = words[1..].iter().map(String::as_str).collect();
        let o = versor(&args, &stdin);
        assert!(o.status.success(), "README.md:{}: {}", i + 1, stderr(&o));
        let printed = format!("{}{}", stdout(&o), stderr(&o));
        assert_eq!(printed.lines().collect::<Vec<_>>(), shown, "README.md:{}: `{cmd}`", i + 1);
        checked += 1;
    }
    assert!(checked >= 5, "{checked} examples");
}

#[test]
fn the_readmes_scene_file_is_one_versor_loads() {
    let readme = readme();
    let files: Vec<&str> = readme.split("```toml\n").skip(1).map(|b| b.split("```").next().unwrap()).collect();
    assert!(!files.is_empty(), "no scene file shown");
    let dir = common::scratch_dir("readme-scene");
    for (k, text) in files.iter().enumerate() {
        let path = dir.join(format!("shown-{k}.toml"));
        std::fs::write(&path, text).unwrap();
        // (a key versor does not know is refused, so each of them is taken)
        versor::scene::SceneDoc::load(path.to_str().unwrap()).unwrap_or_else(|e| panic!("{text}\n{}", e.0));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn an_output_that_is_a_pipe_or_a_link_is_written_through_not_replaced() {
    use std::os::unix::fs::FileTypeExt;
    let dir = common::scratch_dir("cli-streams");
    let rows = "0 0 0 1\n0 0 1 0\n";
    // a named pipe: written as it is, its reader given the rows, and still a pipe after
    // (a file renamed onto it would leave a file there and the reader waiting)
    let fifo = dir.join("rows.fifo");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let reader = Command::new("cat").arg(&fifo).stdout(Stdio::piped()).spawn().unwrap();
    let o = versor(&["convert", "--from", "quat:xyzw", "--to", "matrix", "-o", fifo.to_str().unwrap()], rows);
    let waited = std::time::Instant::now();
    let mut reader = reader;
    while reader.try_wait().unwrap().is_none() && waited.elapsed().as_secs() < 10 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let _ = reader.kill();
    let read = reader.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "the pipe was replaced");
    assert_eq!(String::from_utf8_lossy(&read.stdout).lines().count(), 2, "the reader got the rows");
    // numbered frames cannot go into one
    let frames = format!("{}/", fifo.display());
    assert_user_error(&versor(&["render", "--scene", "hopf", "--frames", "2", "-o", &frames], ""), "is not a folder");
    // a link: the file it names is written, and the link stays
    let real = dir.join("real.txt");
    std::fs::write(&real, "old\n").unwrap();
    let link = dir.join("link.txt");
    std::os::unix::fs::symlink("real.txt", &link).unwrap();
    let o = versor(&["convert", "--from", "quat:xyzw", "--to", "matrix", "-o", link.to_str().unwrap()], rows);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink(), "the link was replaced");
    assert_eq!(std::fs::read_to_string(&real).unwrap().lines().count(), 2);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_folder_of_slides_is_checked_before_a_window_opens() {
    let dir = common::scratch_dir("cli-slides");
    let (empty, bad) = (dir.join("empty"), dir.join("bad"));
    std::fs::create_dir_all(&empty).unwrap();
    std::fs::create_dir_all(&bad).unwrap();
    std::fs::write(bad.join("01-fine.toml"), "scene = \"hopf\"\n").unwrap();
    std::fs::write(bad.join("02-typo.toml"), "scene = \"hopf\"\n[hopf]\ncont = 3\n").unwrap();
    let (empty, bad) = (empty.to_str().unwrap(), bad.to_str().unwrap());
    // (a window on an empty folder is a new lecture: tests/app.rs; there is nothing to
    // list, draw or record)
    let nothing = format!("{}/", dir.join("nothing").display());
    for command in [
        &["scenes", empty][..],
        &["render", "--scene", empty, "-o", &nothing],
        &["record", "--scene", empty, "-o", &nothing],
    ] {
        assert_user_error(&versor(command, ""), &format!("{empty}: no scene files (.toml)"));
    }
    assert!(!dir.join("nothing").exists());
    assert_user_error(&versor(&["view", "--scene", bad], ""), &format!("{bad}/02-typo.toml:3:1: unknown field"));
    assert_user_error(
        &versor(&["view", "--scene", "assets", "--set", "hopf.count=3"], ""),
        "--set hopf.count=3: with a folder of slides, set the parameters in its files",
    );
    // versor scenes FOLDER: the slides in the window's order, or why not
    assert_user_error(&versor(&["scenes", bad], ""), "02-typo.toml:3:1: unknown field");
    let listed = stdout(&versor(&["scenes", "assets"], ""));
    let rows: Vec<Vec<&str>> = listed.lines().skip(1).map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(rows.len(), 9, "{listed}");
    assert_eq!(rows[0][..3], ["1", "assets/belt-trick.toml", "double-cover"]);
    assert_eq!(rows[6][..], ["7", "assets/hopf-link.toml", "hopf", "The", "Hopf", "link"]);
    // recorded, it is a folder of recordings (tests/record.rs), not one file
    assert_user_error(
        &versor(&["record", "--scene", "assets", "-o", dir.join("x.rrd").to_str().unwrap()], ""),
        "a folder of slides is recorded to a folder of .rrd files, one a slide (-o DIR/), or sent to a viewer",
    );
    // and rendered, it is a folder of pictures, one a slide at one moment (or, with
    // --frames, a GIF a slide that moves: tests/render.rs)
    let png = dir.join("x.png");
    let folder = format!("{}/", dir.join("x").display());
    for (args, said) in [
        (
            vec!["-o", png.to_str().unwrap()],
            "a folder of slides is drawn to a folder of pictures, one a slide: -o DIR/",
        ),
        (vec!["-o", "-"], "a folder of slides is drawn to a folder of pictures"),
        (vec!["--set", "hopf.count=3", "-o", &folder], "--set hopf.count=3: with a folder of slides"),
        (vec!["--frames", "0", "-o", &folder], "--frames 0: must be at least 1"),
        (vec!["--frames", "12", "--fps", "60", "-o", &folder], "--fps 60: a slide that moves is drawn as a GIF"),
        (vec!["--frames", "12", "--transparent", "-o", &folder], "--transparent: a slide that moves is drawn as a GIF"),
        (vec!["--time", "nan", "-o", &folder], "--time"),
    ] {
        let mut all = vec!["render", "--scene", bad];
        all.extend(args);
        assert_user_error(&versor(&all, ""), said);
    }
    assert_user_error(
        &versor(&["render", "--scene", bad, "-o", dir.join("out/").to_str().unwrap()], ""),
        "02-typo.toml:3:1: unknown field",
    );
    // two slides that would be written under one name: refused, not one lost
    let twins = dir.join("twins");
    std::fs::create_dir_all(&twins).unwrap();
    std::fs::write(twins.join("a.toml"), "scene = \"hopf\"\n").unwrap();
    std::fs::write(twins.join("A.TOML"), "scene = \"gimbal\"\n").unwrap();
    let t = twins.to_str().unwrap();
    for command in ["render", "record"] {
        assert_user_error(
            &versor(&[command, "--scene", t, "-o", &folder], ""),
            &format!("{t}/A.TOML and {t}/a.toml would both be written as a; rename one"),
        );
    }
    assert!(!dir.join("out").exists() && !dir.join("x").exists() && !png.exists(), "nothing written");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn text_from_a_file_reaches_the_terminal_without_its_escape_sequences() {
    let dir = common::scratch_dir("cli-escapes");
    // a title that would turn the terminal red and ring its bell, and a pattern that
    // would clear the screen in the error quoting it
    let file = dir.join("loud.toml");
    std::fs::write(&file, "scene = \"hopf\"\ntitle = \"Red \\u001b[31mALERT\\u0007 日本語\"\n").unwrap();
    let o = versor(&["scenes", file.to_str().unwrap()], "");
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("Red \\u{1b}[31mALERT\\u{7} 日本語"), "{out}");
    assert!(!out.contains(['\u{1b}', '\u{7}']), "{out:?}");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "scene = \"hopf\"\n[hopf]\npattern = \"\\u001b[2Jrandom\"\n").unwrap();
    let o = versor(&["render", "--scene", bad.to_str().unwrap(), "-o", dir.join("x.png").to_str().unwrap()], "");
    assert_user_error(&o, "unknown variant `\\u{1b}[2Jrandom`");
    assert!(!stderr(&o).contains('\u{1b}'), "{:?}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn digits_write_each_number_to_that_many_decimals() {
    // 45° about z: cos 22.5° = 0.92388, sin 22.5° = 0.38268, cos 45° = 0.70711
    let z45 = ["0.9238795", "0", "0", "0.3826834"];
    let one = |to: &str, digits: &str| {
        let mut args = vec!["convert", "--from", "quat", "--to", to, "--degrees", "--digits", digits];
        args.extend(z45);
        let o = versor(&args, "");
        assert!(o.status.success(), "{}", stderr(&o));
        stdout(&o)
    };
    assert_eq!(one("euler:ZYX", "2"), "45.00 0.00 0.00\n", "no -0.00 where a value rounds to zero");
    assert_eq!(one("matrix", "4"), "0.7071 -0.7071 0.0000 0.7071 0.7071 0.0000 0.0000 0.0000 1.0000\n");
    assert_eq!(one("axis-angle", "0"), "0 0 1 45\n");
    // rows too, each with its own separator; and every line of --to all
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec", "--digits", "3"], "1,0,0,0\n# c\n0 1 0 0\n");
    assert_eq!(stdout(&o), "0.000,0.000,0.000\n# c\n3.142 0.000 0.000\n");
    let mut all = vec!["convert", "--from", "quat", "--to", "all", "--digits", "1"];
    all.extend(z45);
    let o = versor(&all, "");
    assert!(stdout(&o).lines().any(|l| l == "mrp         0.0 0.0 0.2"), "{}", stdout(&o));
    // past an f64's 17 decimals, or below none: refused, the range named
    assert_user_error(
        &versor(&["convert", "--from", "quat", "--to", "rotvec", "--digits", "18", "1", "0", "0", "0"], ""),
        "at most 17",
    );
    assert_user_error(
        &versor(&["convert", "--from", "quat", "--to", "rotvec", "--digits", "-1", "1", "0", "0", "0"], ""),
        "0 to 17",
    );
}

#[test]
fn a_folder_of_slides_is_listed_with_a_command_that_opens_it_as_typed() {
    let dir = common::scratch_dir("cli-slide-listing").join("my talk");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("01-link.toml"), "scene = \"hopf\"\ntitle = \"The link\"\n").unwrap();
    let d = dir.to_str().unwrap();
    let listed = versor::cli::slides_listing(d).unwrap();
    // (a folder whose name has a space, quoted for the shell, so that a copy of it runs)
    assert!(listed.contains(&format!("`versor view --scene '{d}'` steps through them")), "{listed}");
    assert!(listed.contains("01-link.toml") && listed.contains("The link"), "{listed}");
    // and loaded as one scene: the commands that take a folder, quoted as well
    let e = versor::scene::SceneDoc::load(d).unwrap_err().0;
    assert!(e.contains(&format!("`versor render --scene '{d}' -o DIR/` draws each")), "{e}");
    std::fs::remove_dir_all(dir.parent().unwrap()).unwrap();
}

#[test]
fn one_rotation_pasted_from_python_numpy_or_a_slide_is_read() {
    let z90 = |args: &[&str]| {
        let o = versor(args, "");
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        numbers(&stdout(&o))
    };
    // 90° about z, as a list, a tuple, numpy's print, scipy's as_quat() (scalar last)
    for (from, values) in [
        ("quat", "[0.7071068, 0, 0, 0.7071068]"),
        ("quat", "(0.7071068, 0, 0, 0.7071068)"),
        ("quat", "[0.7071068 0.        0.        0.7071068]"),
        ("quat:xyzw", "array([0., 0., 0.7071068, 0.7071068])"),
    ] {
        let r = z90(&["convert", "--from", from, "--to", "rotvec", values]);
        assert!((r[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-6 && r[0].abs() < 1e-12, "{values}: {r:?}");
    }
    // a slide's degree signs and minus sign
    let r = z90(&["convert", "--from", "euler:ZYX", "--to", "rotvec", "--degrees", "−90°", "0°", "0°"]);
    assert!((r[2] + 90.0).abs() < 1e-9, "{r:?}");
    // a degree sign without --degrees is not read as radians
    let o = versor(&["convert", "--from", "euler:ZYX", "--to", "rotvec", "5°", "0", "0"], "");
    assert_user_error(&o, "VALUES: 5° 0 0 has a degree sign: add --degrees (angles are radians without it)");
    // rows are data: brackets there are refused, with the tr that removes them
    let o = versor(&["convert", "--from", "quat", "--to", "rotvec"], "[1. 0. 0. 0.]\n");
    assert_user_error(
        &o,
        "row 1: \"[1.\" is not a number (numbers are read without brackets: `tr -d '[]()'` removes them)",
    );
}
