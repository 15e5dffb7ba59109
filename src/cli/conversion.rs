//! `versor convert`: one rotation given as values, or rows from stdin, and the warnings
//! a typed value may call for.

use super::*;

pub(super) fn run_convert(args: &ConvertArgs) -> anyhow::Result<()> {
    let to = match args.to {
        ConvertTo::One(kind) => kind,
        ConvertTo::All => return convert_to_all(args),
    };
    let converter = Converter { from: args.from, to, degrees: args.degrees };
    if !args.values.is_empty() {
        let joined = args.values.join(" ");
        let numbers = values_numbers(&joined, args.degrees)?;
        let result = converter.convert(&numbers).map_err(|e| user_error(format!("VALUES: {e}")))?;
        let sep = if joined.contains(',') { b',' } else { b' ' };
        let mut line = Vec::new();
        convert::format_row(result.as_slice(), sep, args.digits, &mut line);
        write_output(args.output.as_deref(), |w| Ok(w.write_all(&line)?))?;
        if result.gimbal_lock {
            crate::say!("warning: gimbal lock: the third angle was set to 0; the angles still reproduce the rotation");
        }
        warn_values(args, &numbers, result.matrix_off);
        return Ok(());
    }
    if io::stdin().is_terminal() {
        crate::say!("reading rows from stdin (one rotation per row; Ctrl-D to end)");
    }
    let stdin = io::stdin().lock();
    let summary = write_output(args.output.as_deref(), |w| {
        convert::convert_stream(io::BufReader::with_capacity(1 << 16, stdin), w, &converter, args.digits).map_err(|e| {
            match e {
                convert::StreamError::Io(io) => anyhow::Error::from(io),
                other => user_error(format!("{other}{}", stream_hint(&other))),
            }
        })
    })?;
    // "the one row", or "2 of 5 rows (first: row 3)"
    let rows = |count: u64, first: u64| {
        if summary.rows == 1 {
            "the one row".to_owned()
        } else {
            format!("{count} of {} rows (first: row {first})", summary.rows)
        }
    };
    if let Some(first) = summary.first_locked_row {
        crate::say!(
            "warning: gimbal lock in {}: the third angle was set to 0; the angles still reproduce the rotation",
            rows(summary.locked_rows, first)
        );
    }
    if let Some(first) = summary.first_projected_row {
        let what = if summary.projected_rows == 1 { "is" } else { "are" };
        let off = if summary.projected_rows == 1 { "=" } else { "up to" };
        warn_projected(&format!("{} {what}", rows(summary.projected_rows, first)), off, summary.most_off);
    }
    Ok(())
}

/// How to mend a bad row that is most likely something else's way of writing rows of
/// numbers ("" when nothing is known): a spreadsheet's fields between semicolons or
/// numbers in quotes, a header on the first row, or a matrix as three rows of three
/// (numpy's `savetxt` of one).
fn stream_hint(e: &convert::StreamError) -> &'static str {
    use convert::{StreamError, ValueError};
    match e {
        StreamError::Row { error: ValueError::Count { expected: 9, got: 3, .. }, .. } => {
            " (a matrix is one row of 9 numbers, row-major: `paste -d' ' - - -` joins rows of 3 in threes)"
        }
        StreamError::Row { row, error: ValueError::NotANumber(t) } => {
            if t.contains(';') {
                " (fields are separated by commas or spaces: `tr ';' ','` changes semicolons)"
            } else if t.contains('"') {
                " (numbers are read without quotes: `tr -d '\"'` removes them)"
            } else if t.contains(['[', ']', '(', ')']) {
                " (numbers are read without brackets: `tr -d '[]()'` removes them)"
            } else if *row == 1 && t.starts_with(|c: char| c.is_alphabetic() || c == '_') {
                // (a word, as a header names a column: not `0x1` or `1.2.3`)
                " (a header row is read as a comment when it starts with #)"
            } else {
                ""
            }
        }
        _ => "",
    }
}

/// The warnings one rotation given as VALUES may call for: a matrix read as the
/// nearest rotation (`matrix_off`, [`convert::Converted::matrix_off`]) and angles over
/// a turn read as radians.
fn warn_values(args: &ConvertArgs, numbers: &[f64], matrix_off: Option<f64>) {
    if let Some(off) = matrix_off {
        warn_projected("the matrix is", "=", off);
    }
    warn_radians(args, numbers);
    warn_imprecise(args, numbers);
}

/// Says, for one rotation given as VALUES, that an angle is so large that its float
/// holds it only to a coarse step (1e17° is a multiple of 16°), so that the rotation
/// it names is known to no better than that: the value was most likely a slip.
fn warn_imprecise(args: &ConvertArgs, v: &[f64]) {
    let Some((most, step)) = args.from.coarse_angle(v, args.degrees) else { return };
    crate::say!("warning: {}", convert::coarse_angle_note(most, step, args.degrees));
}

/// Says, for one rotation given as VALUES in radians with an angle over a whole turn
/// (`90 0 0` for a yaw of 90°, most likely), that they were read as radians and how
/// `--degrees` reads them. Rows are left alone: an angle unwrapped over many turns is
/// data as it is.
fn warn_radians(args: &ConvertArgs, v: &[f64]) {
    if args.degrees {
        return;
    }
    let Some(most) = args.from.largest_angle(v) else { return };
    // as typed, or (a rotation vector's length, computed) to six digits
    let shown: fn(f64) -> String = if args.from == Kind::Rotvec { crate::text::rounded_number } else { short };
    if !(most > std::f64::consts::TAU && most.is_finite()) {
        return;
    }
    let degrees = most.to_degrees().round();
    // a whole number of degrees as it is; past 1e9 its last digits are rounding, and
    // past 1.8e306 rad it is more than an f64 holds (the radians are said alone)
    let in_degrees = match degrees {
        d if d < 1e9 => format!(" is {}°", short(d)),
        d if d.is_finite() => format!(" is {}°", crate::text::rounded_number(d)),
        _ => String::new(),
    };
    crate::say!(
        "warning: the angles were read as radians ({} rad{in_degrees}, over a whole turn); --degrees reads them as degrees",
        shown(most)
    );
}

/// Says that the matrices `what` names ("the matrix is", "2 of 5 rows (first: row
/// 3) are") were further from orthogonal than rounding leaves a rotation's digits
/// (`off` "=" or "up to" `most_off`), and were read as the nearest rotation.
fn warn_projected(what: &str, off: &str, most_off: f64) {
    crate::say!(
        "warning: {what} not orthogonal to {:.0e} (max |M^T M − I| {off} {most_off:.1e}): read as the nearest rotation",
        convert::MATRIX_ROUNDING
    );
}

/// `convert`'s VALUES, joined by spaces, as numbers, or the line that says why not.
fn values_numbers(joined: &str, degrees: bool) -> anyhow::Result<Vec<f64>> {
    // (a degree sign without --degrees would be read as radians, a small angle silently)
    if joined.contains('°') && !degrees {
        return Err(user_error(format!(
            "VALUES: {} has a degree sign: add --degrees (angles are radians without it)",
            crate::text::short_text(joined.trim())
        )));
    }
    let mut numbers = Vec::new();
    // (one rotation pasted from Python, numpy or a slide: `"[1, 0, 0, 0]"`, `(0.5, −0.5)`)
    let plain = crate::text::plain_numbers(joined);
    convert::parse_numbers(plain.trim(), &mut numbers).map_err(|e| user_error(format!("VALUES: {e}")))?;
    Ok(numbers)
}

/// `versor convert --to all VALUES`: the one rotation in every representation, a line
/// each, named as `--to` names it and aligned, a convention at gimbal lock marked.
fn convert_to_all(args: &ConvertArgs) -> anyhow::Result<()> {
    if args.values.is_empty() {
        return Err(user_error(
            "--to all: one rotation at a time, given as VALUES (a stream of rows takes one --to KIND)",
        ));
    }
    let numbers = values_numbers(&args.values.join(" "), args.degrees)?;
    let kinds = Kind::all();
    let width = kinds.iter().map(|k| k.to_string().len()).max().unwrap_or(0);
    let mut text = Vec::new();
    let mut matrix_off = None;
    for kind in kinds {
        let converter = Converter { from: args.from, to: kind, degrees: args.degrees };
        let value = match converter.convert(&numbers) {
            Ok(result) => {
                let mut row = Vec::new();
                convert::format_row(result.as_slice(), b' ', args.digits, &mut row);
                matrix_off = result.matrix_off;
                let lock = if result.gimbal_lock { "   (gimbal lock: the third angle set to 0)" } else { "" };
                format!("{}{lock}", String::from_utf8_lossy(&row).trim_end())
            }
            Err(convert::ValueError::GibbsHalfTurn) => "none: infinite at a half-turn".to_owned(),
            Err(e) => return Err(user_error(format!("VALUES: {e}"))),
        };
        text.extend_from_slice(format!("{:<width$}  {value}\n", kind.to_string()).as_bytes());
    }
    write_output(args.output.as_deref(), |w| Ok(w.write_all(&text)?))?;
    warn_values(args, &numbers, matrix_off);
    Ok(())
}
