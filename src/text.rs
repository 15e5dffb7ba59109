//! Numbers and typed text as messages quote them: short enough for one line.

/// `x` as Rust writes it, or in exponent form where that would be a long row of
/// digits: `1e308` typed should not come back as 309 digits.
///
/// ```
/// # use versor::text::short_number;
/// assert_eq!(short_number(2.5), "2.5");
/// assert_eq!(short_number(1e308), "1e308");
/// assert_eq!(short_number(1e-9), "1e-9");
/// ```
#[must_use]
pub fn short_number(x: f64) -> String {
    if x == 0.0 || (1e-4..1e9).contains(&x.abs()) { format!("{x}") } else { format!("{x:e}") }
}

/// `x` to six significant digits, written as [`short_number`] writes it: for a number
/// computed rather than typed (a rotation vector's length), whose last digits are
/// rounding.
///
/// ```
/// # use versor::text::rounded_number;
/// assert_eq!(rounded_number(6.708203932499369), "6.7082");
/// assert_eq!(rounded_number(4.9999999999999995e200), "5e200");
/// assert_eq!(rounded_number(90.0), "90");
/// ```
#[must_use]
pub fn rounded_number(x: f64) -> String {
    // (printed to six digits and read back: the f64 nearest that decimal)
    short_number(format!("{x:.5e}").parse().unwrap_or(x))
}

/// `x` to `places` decimals, with a `+` before a positive one where `signed`, and a
/// value that rounds to zero written without a minus (a readout of −1e-17, a product
/// of sines at gimbal lock, is 0.0000, not −0.0000).
///
/// ```
/// # use versor::text::fixed;
/// assert_eq!(fixed(-1e-17, 4, true), "+0.0000");
/// assert_eq!(fixed(-0.00004, 2, false), "0.00");
/// assert_eq!(fixed(-0.25, 2, true), "-0.25");
/// assert_eq!(fixed(30.0, 2, false), "30.00");
/// ```
#[must_use]
pub fn fixed(x: f64, places: usize, signed: bool) -> String {
    let s = if signed { format!("{x:+.places$}") } else { format!("{x:.places$}") };
    match s.strip_prefix('-') {
        Some(digits) if digits.chars().all(|c| c == '0' || c == '.') => {
            if signed {
                format!("+{digits}")
            } else {
                digits.to_owned()
            }
        }
        _ => s,
    }
}

/// Most characters of typed text a message quotes.
pub const QUOTED_CHARS: usize = 80;

/// `text` as a message quotes it: whole up to [`QUOTED_CHARS`] characters, else its
/// start, an ellipsis and how long it was (a 40,000-character value pasted into
/// `--set` is still one readable line).
///
/// ```
/// # use versor::text::short_text;
/// assert_eq!(short_text("hopf.count=3"), "hopf.count=3");
/// let long = "[".repeat(1000);
/// assert_eq!(short_text(&long), format!("{}… (1000 characters)", "[".repeat(80)));
/// ```
#[must_use]
pub fn short_text(text: &str) -> String {
    match text.char_indices().nth(QUOTED_CHARS) {
        None => text.to_owned(),
        Some((end, _)) => format!("{}… ({} characters)", &text[..end], text.chars().count()),
    }
}

/// `word` as a POSIX shell reads it back: as it is when it holds only letters,
/// digits and `_ - . / , : + = @ %`, else in single quotes (a quote inside written
/// `'\''`), for a command a message suggests to paste.
///
/// ```
/// # use versor::text::shell_word;
/// assert_eq!(shell_word("talks/lock.rrd"), "talks/lock.rrd");
/// assert_eq!(shell_word("my talk.rrd"), "'my talk.rrd'");
/// assert_eq!(shell_word("it's.rrd"), "'it'\\''s.rrd'");
/// assert_eq!(shell_word(""), "''");
/// ```
#[must_use]
pub fn shell_word(word: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || "_-./,:+=@%".contains(c);
    if !word.is_empty() && word.chars().all(plain) {
        word.to_owned()
    } else {
        format!("'{}'", word.replace('\'', "'\\''"))
    }
}

/// `n` and the noun, plural unless `n` is 1: "1 frame", "3 frames".
///
/// ```
/// # use versor::text::count;
/// assert_eq!(count(1, "frame"), "1 frame");
/// assert_eq!(count(3, "fiber"), "3 fibers");
/// ```
#[must_use]
pub fn count(n: u64, noun: &str) -> String {
    format!("{n} {noun}{}", if n == 1 { "" } else { "s" })
}

/// Longest run of non-blank characters a printed message keeps whole.
pub const LONGEST_WORD: usize = 200;

/// `message` with every run of non-blank characters longer than [`LONGEST_WORD`]
/// quoted by [`short_text`]: for the one place errors are printed, so that a huge
/// value pasted into a flag, a file name or a CSV field comes back as one short line
/// wherever a message quotes it.
///
/// ```
/// # use versor::text::clip_long_words;
/// assert_eq!(clip_long_words("error: --fps 0: must be in (0, 1000]"), "error: --fps 0: must be in (0, 1000]");
/// let msg = format!("error: row 1: {:?} is not a number\n", "a".repeat(5000));
/// assert_eq!(clip_long_words(&msg), format!("error: row 1: \"{}… (5002 characters) is not a number\n", "a".repeat(79)));
/// ```
#[must_use]
pub fn clip_long_words(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4096));
    let mut rest = message;
    while !rest.is_empty() {
        let word_end = rest.find(char::is_whitespace).unwrap_or(rest.len());
        let (word, tail) = rest.split_at(word_end);
        if word.chars().count() > LONGEST_WORD {
            out.push_str(&short_text(word))
        } else {
            out.push_str(word)
        }
        let blank_end = tail.find(|c: char| !c.is_whitespace()).unwrap_or(tail.len());
        out.push_str(&tail[..blank_end]);
        rest = &tail[blank_end..];
    }
    out
}

/// `message` without the source locations some libraries put in their errors (winit:
/// "os error at FILE:LINE: "), which name a file of the machine versor was built on
/// and say nothing to the person reading it. Every message the binary prints goes
/// through it.
///
/// ```
/// # use versor::text::without_source_locations;
/// assert_eq!(
///     without_source_locations("winit EventLoopError: os error at /src/linux/mod.rs:765: no display"),
///     "winit EventLoopError: no display"
/// );
/// assert_eq!(without_source_locations("no adapter"), "no adapter");
/// // not followed by a location: kept
/// assert_eq!(without_source_locations("os error at nowhere"), "os error at nowhere");
/// assert_eq!(without_source_locations("os error at startup: no display"), "os error at startup: no display");
/// ```
#[must_use]
pub fn without_source_locations(message: &str) -> String {
    const AT: &str = "os error at ";
    let mut out = String::new();
    let mut rest = message;
    while let Some(k) = rest.find(AT) {
        out.push_str(&rest[..k]);
        let after = &rest[k + AT.len()..];
        // the location is a path and a line number (FILE:LINE), up to the first ": "
        let location = after.find(": ").filter(|&end| {
            after[..end].rsplit_once(':').is_some_and(|(file, line)| {
                !file.is_empty() && !line.is_empty() && line.bytes().all(|b| b.is_ascii_digit())
            })
        });
        match location {
            Some(end) => rest = &after[end + 2..],
            // not a location after all: kept as it is
            None => {
                out.push_str(AT);
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// A usage error as clap writes it (the error, its tips, a usage line, "For more
/// information, try '--help'.", over several lines) as one line: the error and its
/// tips and `more_tips` of versor's own, then where to read more, so that a mistyped
/// flag reads like every other refusal versor prints.
///
/// ```
/// # use versor::text::one_line_usage_error;
/// let clap = "error: unexpected argument '--scnee' found\n\n  tip: a similar argument exists: '--scene'\n\n\
///             Usage: versor render --output <OUT> --scene <NAME|FILE>\n\nFor more information, try '--help'.\n";
/// assert_eq!(
///     one_line_usage_error(clap, &[]),
///     "error: unexpected argument '--scnee' found (tip: a similar argument exists: '--scene'); try '--help'"
/// );
/// assert_eq!(
///     one_line_usage_error(clap, &["a second".to_owned()]),
///     "error: unexpected argument '--scnee' found (tip: a similar argument exists: '--scene'; tip: a second); try '--help'"
/// );
/// let missing = "error: the following required arguments were not provided:\n  --output <OUT>\n\n\
///                Usage: versor render --output <OUT>\n\nFor more information, try '--help'.\n";
/// assert_eq!(
///     one_line_usage_error(missing, &[]),
///     "error: the following required arguments were not provided: --output <OUT>; try '--help'"
/// );
/// ```
#[must_use]
pub fn one_line_usage_error(text: &str, more_tips: &[String]) -> String {
    let mut out = String::new();
    let mut tips: Vec<String> = Vec::new();
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if line.starts_with("Usage:") || line.starts_with("For more information") {
            break;
        }
        if line.starts_with("tip:") {
            tips.push(line.to_owned());
        } else if out.is_empty() {
            out.push_str(line);
        } else {
            // a list under its heading ("…not provided:" then one flag a line)
            out.push_str(if out.ends_with(':') { " " } else { ", " });
            out.push_str(line);
        }
    }
    tips.extend(more_tips.iter().map(|t| format!("tip: {t}")));
    if !tips.is_empty() {
        out.push_str(&format!(" ({})", tips.join("; ")));
    }
    out.push_str("; try '--help'");
    out
}

/// What a reader of UTF-8 text says of UTF-16 text ([`starts_utf16`]), with how to
/// convert it.
pub const UTF16_TEXT: &str =
    "UTF-16 text, not UTF-8 (as Windows PowerShell's `>` writes it): `iconv -f UTF-16 -t UTF-8` converts it";

/// Whether `bytes` open with UTF-16's byte-order mark (FF FE, or FE FF), as the text
/// files that Windows PowerShell's `>` writes do: text to refuse with [`UTF16_TEXT`]
/// rather than as bytes that are not UTF-8.
///
/// ```
/// # use versor::text::starts_utf16;
/// assert!(starts_utf16(&[0xff, 0xfe, b'1', 0]) && starts_utf16(&[0xfe, 0xff]));
/// assert!(!starts_utf16("\u{feff}1,0,0,0".as_bytes()) && !starts_utf16(b"1"));
/// ```
#[must_use]
pub fn starts_utf16(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0xff, 0xfe]) || bytes.starts_with(&[0xfe, 0xff])
}

/// `text` with each control character but the line end and the tab written as an
/// escape (`\u{1b}`): for text from a file (a scene's title, a key in an error
/// message) on its way to a terminal, where an escape sequence would change colours,
/// move the cursor or retitle the window instead of being read.
///
/// ```
/// # use versor::text::printable;
/// assert_eq!(printable("Red \u{1b}[31mALERT\u{7}"), "Red \\u{1b}[31mALERT\\u{7}");
/// assert_eq!(printable("two\tlines\nof 日本語"), "two\tlines\nof 日本語");
/// assert_eq!(printable("\u{9b}2J"), "\\u{9b}2J");
/// ```
#[must_use]
pub fn printable(text: &str) -> std::borrow::Cow<'_, str> {
    let unprintable = |c: char| c.is_control() && c != '\n' && c != '\t';
    if !text.contains(unprintable) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if unprintable(c) {
            out.push_str(&format!("\\u{{{:x}}}", u32::from(c)));
        } else {
            out.push(c);
        }
    }
    std::borrow::Cow::Owned(out)
}

/// `name` as [`meant`] compares names: lower case, `_` and spaces as `-`.
///
/// ```
/// # use versor::text::plain_name;
/// assert_eq!(plain_name("Nested_Tori"), "nested-tori");
/// assert_eq!(plain_name("rotation vector"), "rotation-vector");
/// ```
#[must_use]
pub fn plain_name(name: &str) -> String {
    name.to_lowercase().replace(['_', ' '], "-")
}

/// The one of `names` that `typed` most likely meant, if any: the same but for case
/// and `_` or a space for `-` (`Nested_Tori`), the only name it begins, two letters
/// or more of it (`belt` for `belt-trick`), or one within two edits of it (`hopff`,
/// `cont` for `count`).
///
/// ```
/// # use versor::text::meant;
/// let names = ["hopf", "hopf-link", "belt-trick", "gimbal", "gimbal-lock-ypr"];
/// assert_eq!(meant("Hopf_Link", names), Some("hopf-link"));
/// assert_eq!(meant("belt", names), Some("belt-trick"));
/// assert_eq!(meant("gimbal-lock", names), Some("gimbal-lock-ypr"));
/// assert_eq!(meant("hopff", names), Some("hopf"));
/// assert_eq!(meant("torus", names), None);
/// assert_eq!(meant("hop", names), None, "two names begin with it");
/// assert_eq!(meant("b", names), None, "one letter is no guess");
/// ```
#[must_use]
pub fn meant<'a>(typed: &str, names: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let typed = plain_name(typed.trim());
    if typed.is_empty() {
        return None;
    }
    let names: Vec<&str> = names.into_iter().collect();
    if let Some(same) = names.iter().find(|n| plain_name(n) == typed) {
        return Some(same);
    }
    // (one letter begins too much to be a guess: `R`, which may be a matrix, is no
    // rotation vector)
    let begun: Vec<&str> = names.iter().copied().filter(|n| plain_name(n).starts_with(&typed)).collect();
    match begun.as_slice() {
        [one] if typed.chars().count() > 1 => return Some(one),
        [_, _, ..] => return None,
        [_] | [] => {}
    }
    // (the nearest within two edits, and only if it is the one nearest)
    let mut near: Vec<(usize, &str)> =
        names.iter().map(|n| (strsim::levenshtein(&typed, &plain_name(n)), *n)).filter(|(d, _)| *d <= 2).collect();
    near.sort_by_key(|(d, _)| *d);
    match near.as_slice() {
        [(d, n), rest @ ..] if rest.first().is_none_or(|(e, _)| e > d) && *d < typed.chars().count() => Some(n),
        _ => None,
    }
}

/// " (did you mean NAME?)" for the one of `names` that `typed` most likely meant
/// ([`meant`]), the name after `prefix` (`hopf.` for a key), or "" where none is near:
/// for the end of a message that refuses `typed`.
///
/// ```
/// # use versor::text::did_you_mean;
/// assert_eq!(did_you_mean("Dark", "", ["dark", "light"]), " (did you mean dark?)");
/// assert_eq!(did_you_mean("cont", "hopf.", ["count", "seed"]), " (did you mean hopf.count?)");
/// assert_eq!(did_you_mean("blue", "", ["dark", "light"]), "");
/// ```
#[must_use]
pub fn did_you_mean<'a>(typed: &str, prefix: &str, names: impl IntoIterator<Item = &'a str>) -> String {
    meant(typed, names).map_or_else(String::new, |m| format!(" (did you mean {prefix}{m}?)"))
}

/// `text` with what a pasted vector or matrix brings with it made plain: brackets
/// and parentheses (a Python list, numpy's print, a tuple on a slide) and MATLAB's
/// `;` between rows become spaces, and the minus sign U+2212 (as typeset slides and
/// versor's own messages print it) becomes `-`. A name before the first bracket
/// (`array(`, `q = (`), numpy's `dtype=…` after the numbers, and the readouts'
/// units (`°`, a closing `rad`) are left out. Commas keep their meaning: between
/// values, none left out.
///
/// ```
/// # use versor::text::plain_numbers;
/// assert_eq!(plain_numbers("(−0.5, 0.5)"), " -0.5, 0.5 ");
/// assert_eq!(plain_numbers("[1 0; 0 1]"), " 1 0  0 1 ");
/// // as a Python prompt prints scipy's `R.as_quat()` and a readout names its value
/// assert_eq!(plain_numbers("array([0.5, 0.5], dtype=float32)").trim(), "0.5, 0.5");
/// assert_eq!(plain_numbers("q = (+0.5, −0.5)").trim(), "+0.5, -0.5");
/// // the axis-angle and rotation-vector readouts
/// assert_eq!(plain_numbers("(+0.6, +0.8, 0), 39.13°").trim(), "+0.6, +0.8, 0 , 39.13");
/// assert_eq!(plain_numbers("(0.1, 0.2, 0.3) rad").trim(), "0.1, 0.2, 0.3");
/// ```
#[must_use]
pub fn plain_numbers(text: &str) -> String {
    // a name before the first bracket: letters (and `.`, `=`, spaces), no digit
    let text = match text.find(['[', '(']) {
        Some(i) if text[..i].chars().any(char::is_alphabetic) && !text[..i].chars().any(|c| c.is_ascii_digit()) => {
            &text[i..]
        }
        _ => text,
    };
    let text = match text.find("dtype") {
        Some(k) => text[..k].trim_end().trim_end_matches(','),
        None => text,
    };
    let text = text.trim_end();
    let text = text.strip_suffix("rad").unwrap_or(text);
    text.chars()
        .map(|c| match c {
            '[' | ']' | '(' | ')' | ';' | '°' => ' ',
            '\u{2212}' => '-',
            c => c,
        })
        .collect()
}
