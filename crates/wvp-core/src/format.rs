//! Numbers and quoted user text as every crate shows them: one formatter, one escaper.
//!
//! A [`Format`] says how many decimals, when to switch to mantissa and exponent (`1e308`,
//! `2.5e-7`), which minus sign and which decimal separator. Each use has a preset:
//!
//! | preset | used by | example |
//! |---|---|---|
//! | [`MESSAGE`] | error messages ([`crate::error::short`]) | `0.1`, `-0`, `1e308`, `1e-310` |
//! | [`FORMULA`] | formulas and notes (the former `pipeline::fmt_num`) | `0.7071`, `−2`, `1.2346e9` |
//! | [`TABLE`] | the app's tables and the text view | `−0.707`, `∞`, `1e308` |
//! | [`INPUT`] | the app's input fields | `-0.5`, `1234567`, `1.235e7` |
//! | [`TERMINAL`] | the CLI's tables and reports | `-0.71`, `-inf`, `1e308` |
//!
//! Every preset switches to the exponent form from 1e9 up at the latest, so no number is ever
//! spelled out in 309 digits. A decimal comma is one setting away:
//! `Format { decimal: Separator::Comma, ..TABLE }` writes `−0,87`.
//!
//! The way back: [`parse_number`] reads what a person typed, with either separator, and
//! [`parse_numbers`] a pasted matrix ([`parse`]); [`decimal_for_language`] says which separator
//! a reader of a language expects ([`locale`]).

pub mod locale;
pub mod parse;

use std::borrow::Cow;
use std::fmt::Write as _;

pub use locale::{decimal_for_language, decimal_for_languages};
pub use parse::{ParseNumberError, ParseNumbersError, parse_number, parse_numbers};

/// How many digits follow the decimal separator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decimals {
    /// Exactly this many (`0.50` for 2).
    Fixed(usize),
    /// At most this many, trailing zeros and a bare separator dropped (`0.5`, `2`).
    UpTo(usize),
    /// As many as the shortest text that reads back as the same f64 (Rust's `{}` and `{:e}`).
    Shortest,
}

impl Decimals {
    /// The same kind with `n` decimals (`Shortest` stays as it is).
    #[must_use]
    pub const fn with(self, n: usize) -> Self {
        match self {
            Self::Fixed(_) => Self::Fixed(n),
            Self::UpTo(_) => Self::UpTo(n),
            Self::Shortest => Self::Shortest,
        }
    }
}

/// When a number is written as mantissa and exponent, and with how many mantissa decimals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exponent {
    /// Magnitudes at or above this use the exponent form (`f64::INFINITY`: never).
    pub from: f64,
    /// Non-zero magnitudes below this use the exponent form (0: never).
    pub below: f64,
    /// The mantissa's decimals.
    pub mantissa: Decimals,
}

/// The minus sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Minus {
    /// `-`, U+002D: text that a calculator, a spreadsheet or an input field reads back.
    Ascii,
    /// `−`, U+2212: the typographic minus, as wide as the plus sign.
    Unicode,
}

/// The decimal separator (`point` or `comma` in JSON and links).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Separator {
    /// `0.5`.
    #[default]
    Point,
    /// `0,5`, as most of Europe writes it.
    Comma,
}

/// How a number is written. Build one from a preset: `Format { minus: Minus::Ascii, ..TABLE }`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Format {
    /// Decimals of the fixed-point form.
    pub decimals: Decimals,
    /// When to use the exponent form instead.
    pub exponent: Exponent,
    /// The minus sign (also the exponent's: `2.5e−7`).
    pub minus: Minus,
    /// The decimal separator.
    pub decimal: Separator,
    /// Whether −0, and a negative number that rounds to zero, keep their sign (`-0`, `-0.00`);
    /// otherwise they are written as `0`, `0.00`.
    pub signed_zero: bool,
    /// The text of +∞ (−∞ is the minus sign followed by it); NaN is always `NaN`.
    pub infinity: &'static str,
}

/// Error messages: the shortest round-trip text, exponent outside 1e-5 ≤ |v| < 1e9, ASCII
/// minus, −0 kept as typed (`0.5`, `-1`, `-0`, `1e10`, `1.0000000000000002e154`, `inf`).
pub const MESSAGE: Format = Format {
    decimals: Decimals::Shortest,
    exponent: Exponent {
        from: 1e9,
        below: 1e-5,
        mantissa: Decimals::Shortest,
    },
    minus: Minus::Ascii,
    decimal: Separator::Point,
    signed_zero: true,
    infinity: "inf",
};

/// Formulas and notes: up to 4 decimals, exponent from 1e9 up (`1e308`, `1.2346e9`), U+2212
/// minus, no negative zero. What `pipeline::fmt_num` wrote before this module.
pub const FORMULA: Format = Format {
    decimals: Decimals::UpTo(4),
    exponent: Exponent {
        from: 1e9,
        below: 0.0,
        mantissa: Decimals::UpTo(4),
    },
    minus: Minus::Unicode,
    decimal: Separator::Point,
    signed_zero: false,
    infinity: "inf",
};

/// The app's tables and the text view: a fixed number of decimals (3 here; set it with
/// [`Format::with_decimals`]), exponent from 1e9 up, U+2212 minus, `∞`, no negative zero.
pub const TABLE: Format = Format {
    decimals: Decimals::Fixed(3),
    exponent: Exponent {
        from: 1e9,
        below: 0.0,
        mantissa: Decimals::UpTo(3),
    },
    minus: Minus::Unicode,
    decimal: Separator::Point,
    signed_zero: false,
    infinity: "∞",
};

/// The app's input fields: up to 6 decimals, exponent outside 1e-4 ≤ |v| < 1e7 with up to 3
/// mantissa decimals, ASCII minus so the text reads back (`-2.5e-7`, `1234567`, `1.235e7`).
pub const INPUT: Format = Format {
    decimals: Decimals::UpTo(6),
    exponent: Exponent {
        from: 1e7,
        below: 1e-4,
        mantissa: Decimals::UpTo(3),
    },
    minus: Minus::Ascii,
    decimal: Separator::Point,
    signed_zero: false,
    infinity: "inf",
};

/// The CLI: a fixed number of decimals (2 here; set it with [`Format::with_decimals`]),
/// exponent from 1e9 up, ASCII minus so the text pastes into any calculator, no negative zero.
pub const TERMINAL: Format = Format {
    decimals: Decimals::Fixed(2),
    exponent: Exponent {
        from: 1e9,
        below: 0.0,
        mantissa: Decimals::UpTo(2),
    },
    minus: Minus::Ascii,
    decimal: Separator::Point,
    signed_zero: false,
    infinity: "inf",
};

impl Format {
    /// The same format with `n` decimals, in the fixed-point form and the mantissa alike,
    /// each keeping its kind (fixed or up to).
    #[must_use]
    pub const fn with_decimals(self, n: usize) -> Self {
        Self {
            decimals: self.decimals.with(n),
            exponent: Exponent {
                mantissa: self.exponent.mantissa.with(n),
                ..self.exponent
            },
            ..self
        }
    }

    /// `v` written in this format.
    #[must_use]
    pub fn format(&self, v: f64) -> String {
        if v.is_nan() {
            return "NaN".into();
        }
        let s = if v.is_infinite() {
            if v < 0.0 {
                format!("-{}", self.infinity)
            } else {
                self.infinity.to_string()
            }
        } else {
            let a = v.abs();
            if a != 0.0 && (a >= self.exponent.from || a < self.exponent.below) {
                exponent_form(v, self.exponent.mantissa)
            } else {
                fixed_form(v, self.decimals)
            }
        };
        let s = match s.strip_prefix('-') {
            Some(rest) if !self.signed_zero && rest.bytes().all(|b| b == b'0' || b == b'.') => {
                rest.to_string()
            }
            _ => s,
        };
        let s = match self.decimal {
            Separator::Point => s,
            Separator::Comma => s.replace('.', ","),
        };
        match self.minus {
            Minus::Ascii => s,
            Minus::Unicode => s.replace('-', "−"),
        }
    }
}

/// `s` without trailing zeros after its decimal point, nor a bare point.
fn trim(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

fn fixed_form(v: f64, decimals: Decimals) -> String {
    match decimals {
        Decimals::Fixed(n) => format!("{v:.n$}"),
        Decimals::UpTo(n) => trim(&format!("{v:.n$}")).to_string(),
        Decimals::Shortest => format!("{v}"),
    }
}

fn exponent_form(v: f64, mantissa: Decimals) -> String {
    match mantissa {
        Decimals::Fixed(n) => format!("{v:.n$e}"),
        Decimals::UpTo(n) => {
            let s = format!("{v:.n$e}");
            match s.split_once('e') {
                Some((m, e)) => format!("{}e{e}", trim(m)),
                None => s,
            }
        }
        Decimals::Shortest => format!("{v:e}"),
    }
}

/// Whether `c` would act on a terminal or a page instead of being shown: C0/C1 controls
/// (newline, escape, …), and the invisible characters that reorder or break lines
/// (bidirectional overrides and isolates, line and paragraph separators, zero-width characters,
/// the byte order mark).
fn acts_on_display(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200b}'..='\u{200f}' | '\u{2028}'..='\u{202e}' | '\u{2060}'..='\u{2069}' | '\u{feff}')
}

/// `s` with every character that would act on the display written as a Rust escape (`\n`,
/// `\u{1b}`), so a message quoting user input shows what was typed and cannot move the cursor,
/// clear the screen, reorder the text or fake a line of output.
#[must_use]
pub fn escape(s: &str) -> Cow<'_, str> {
    if !s.chars().any(acts_on_display) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for c in s.chars() {
        if acts_on_display(c) {
            let _ = write!(out, "{}", c.escape_debug());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// [`escape`] of the first `max` characters of `s`, followed by `…` when `s` is longer: for
/// quoting text of any length (a pasted link, a key) in a message of a few lines.
#[must_use]
pub fn escape_within(s: &str, max: usize) -> String {
    match s.char_indices().nth(max) {
        Some((end, _)) => format!("{}…", escape(&s[..end])),
        None => escape(s).into_owned(),
    }
}

/// `text`, numbers written with the point and lists with ", " (what the presets write), in
/// the given separator's convention: with the comma, a point between two digits becomes a comma
/// and the list separator ", " becomes "; " (`(0.5, −1)` → `(0,5; −1)`), as
/// [`Separator::Comma`] numbers are listed. For short texts that are numbers and lists only,
/// such as an exercise's givens; prose would lose its commas.
#[must_use]
pub fn in_separator(text: &str, decimal: Separator) -> Cow<'_, str> {
    if decimal == Separator::Point {
        return Cow::Borrowed(text);
    }
    let chars: Vec<char> = text.chars().collect();
    let digit = |i: Option<&char>| i.is_some_and(char::is_ascii_digit);
    let mut out = String::with_capacity(text.len());
    for (i, &c) in chars.iter().enumerate() {
        match c {
            '.' if i > 0 && digit(chars.get(i - 1)) && digit(chars.get(i + 1)) => out.push(','),
            ',' if chars.get(i + 1) == Some(&' ') => out.push(';'),
            _ => out.push(c),
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_decimals_in_the_comma_convention() {
        assert_eq!(
            in_separator("(0.5, −1, 2.25)", Separator::Comma),
            "(0,5; −1; 2,25)"
        );
        assert_eq!(
            in_separator("1 + 0.5i − 3j + 0k", Separator::Comma),
            "1 + 0,5i − 3j + 0k"
        );
        assert_eq!(in_separator("120°", Separator::Comma), "120°");
        // A point that is no decimal point stays, and the point convention changes nothing.
        assert_eq!(in_separator("Ry(45°).", Separator::Comma), "Ry(45°).");
        assert!(matches!(
            in_separator("(0.5, 1)", Separator::Point),
            Cow::Borrowed("(0.5, 1)")
        ));
    }

    #[test]
    fn controls_are_escaped_and_the_rest_kept() {
        assert_eq!(escape("--x\u{1b}[2J"), "--x\\u{1b}[2J");
        assert_eq!(escape("wid\nth\t\r\0"), "wid\\nth\\t\\r\\0");
        assert_eq!(escape("a\u{202e}b\u{85}"), "a\\u{202e}b\\u{85}");
        // Text without controls is borrowed as is, non-ASCII letters and backslashes included.
        assert!(matches!(escape("é × \\n ≤"), Cow::Borrowed("é × \\n ≤")));
    }

    #[test]
    fn long_text_is_cut_after_escaping_what_is_kept() {
        assert_eq!(escape_within("ab\ncd", 3), "ab\\n…");
        assert_eq!(escape_within("abc", 3), "abc");
        assert_eq!(escape_within("ééé€", 2), "éé…");
    }

    #[test]
    fn presets_write_each_use() {
        assert_eq!(MESSAGE.format(0.5), "0.5");
        assert_eq!(MESSAGE.format(-0.0), "-0");
        assert_eq!(MESSAGE.format(1e-5), "0.00001");
        assert_eq!(MESSAGE.format(1e-310), "1e-310");
        assert_eq!(MESSAGE.format(f64::NEG_INFINITY), "-inf");
        assert_eq!(FORMULA.format(-0.00001), "0");
        assert_eq!(FORMULA.format(-2.0), "−2");
        assert_eq!(FORMULA.format(1_234_567_890.0), "1.2346e9");
        assert_eq!(FORMULA.format(f64::NEG_INFINITY), "−inf");
        assert_eq!(TABLE.with_decimals(2).format(-0.004), "0.00");
        assert_eq!(TABLE.with_decimals(2).format(-0.8731), "−0.87");
        assert_eq!(TABLE.format(f64::NEG_INFINITY), "−∞");
        assert_eq!(INPUT.format(12_345_678.0), "1.235e7");
        assert_eq!(INPUT.format(-2.5e-7), "-2.5e-7");
        assert_eq!(TERMINAL.with_decimals(0).format(274.55), "275");
        let up_to = Format {
            decimals: Decimals::UpTo(0),
            ..TERMINAL
        };
        assert_eq!(up_to.format(100.0), "100");
        assert_eq!(
            Format {
                decimals: Decimals::Fixed(2),
                ..FORMULA
            }
            .format(0.5),
            "0.50"
        );
    }

    #[test]
    fn a_decimal_comma_is_one_setting_away() {
        let comma = Format {
            decimal: Separator::Comma,
            ..TABLE
        }
        .with_decimals(2);
        assert_eq!(comma.format(-0.8731), "−0,87");
        assert_eq!(comma.format(1.5e20), "1,5e20");
        assert_eq!(comma.format(-0.001), "0,00");
        assert_eq!(
            Format {
                decimal: Separator::Comma,
                ..FORMULA
            }
            .format(-1.25),
            "−1,25"
        );
    }

    #[test]
    fn no_preset_spells_out_an_extreme_number() {
        let presets = [MESSAGE, FORMULA, TABLE, INPUT, TERMINAL];
        for f in presets
            .iter()
            .flat_map(|p| (0..=8).map(|n| p.with_decimals(n)))
        {
            for v in [
                f64::MAX,
                -f64::MAX,
                1e308,
                1e9,
                -1e200,
                f64::MIN_POSITIVE,
                -5e-324,
                1e-300,
            ] {
                let s = f.format(v);
                assert!(s.chars().count() <= 24, "{f:?} writes {v:e} as {s}");
            }
        }
        assert_eq!(TABLE.with_decimals(2).format(1e308), "1e308");
        assert_eq!(TERMINAL.format(-1e308), "-1e308");
    }
}
