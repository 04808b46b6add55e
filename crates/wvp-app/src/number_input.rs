//! Numbers typed into an input: what reads as one, and text that does not, said under the input.
//!
//! egui's `DragValue` keeps its old value when the typed text does not parse, and says nothing.
//! The parser here also remembers the text it refused, so that the input can say why its value
//! did not change once the user leaves it.
//!
//! Every input reads both "0,87" and "0.87" ([`wvp_core::format::parse_number`]); the page's
//! decimal separator ([`decimal`], set once a frame by the app from its display settings) is the
//! one the inputs show, and the one that wins where a text could be read either way.

use std::cell::RefCell;
use std::rc::Rc;

use egui::{Id, Key, Response, Ui};
use wvp_core::format::{ParseNumberError, Separator, parse_number};

/// Where the page's decimal separator is kept in egui's memory for the inputs.
fn decimal_id() -> Id {
    Id::unique("wvp.decimal")
}

/// Tells the inputs drawn on `ctx` from now on which decimal separator the page shows: the app
/// calls it at the start of each frame with [`crate::display::Display::decimal`].
pub fn set_decimal(ctx: &egui::Context, decimal: Separator) {
    ctx.data_mut(|d| d.insert_temp(decimal_id(), decimal));
}

/// The page's decimal separator, as last given to [`set_decimal`] (the point before that).
#[must_use]
pub fn decimal(ctx: &egui::Context) -> Separator {
    ctx.data(|d| d.get_temp(decimal_id())).unwrap_or_default()
}

/// The number `text` reads as: a decimal or exponent form such as `2.5`, `-0,1` or `1e-3`, with
/// either decimal separator, U+2212 accepted for the minus sign and a trailing degree sign
/// ignored; [`parse_in`] with the point.
#[must_use]
pub fn parse(text: &str) -> Option<f64> {
    parse_in(text, Separator::Point).ok()
}

/// The number `text` reads as where `decimal` is the page's decimal separator (it decides
/// "1,250": 1.25 with the comma, refused as ambiguous with the point).
///
/// # Errors
/// Why it is not a number, from [`parse_number`].
pub fn parse_in(text: &str, decimal: Separator) -> Result<f64, ParseNumberError> {
    parse_number(text.trim().trim_end_matches('°'), decimal)
}

/// What the user is told when `text` is not a number and the input keeps `kept` (as shown).
#[must_use]
pub fn not_a_number(text: &str, kept: &str) -> String {
    let text = printable(text);
    format!("“{text}” is not a number, so the value stays {kept}: type e.g. 2.5, −0.1 or 1e-3")
}

/// `text` without control characters, cut after 40 characters, for a message.
fn printable(text: &str) -> String {
    text.chars().filter(|c| !c.is_control()).take(40).collect()
}

/// What the user is told when an input refused `text` and keeps `kept` (as shown), with
/// `decimal` the page's separator: why, and what to type instead. With the point and text
/// that is no number at all, the same words as [`not_a_number`].
#[must_use]
pub fn refusal(text: &str, kept: &str, decimal: Separator) -> String {
    let shown = printable(text);
    match parse_in(text, decimal) {
        Err(ParseNumberError::Ambiguous {
            as_decimal,
            as_thousands,
            ..
        }) => format!(
            "“{shown}” could be {as_decimal} or {as_thousands}, so the value stays {kept}: \
             type {as_decimal} or {as_thousands}"
        ),
        Err(ParseNumberError::Grouped(_)) => {
            let example = match decimal {
                Separator::Point => "1234.5",
                Separator::Comma => "1234,5",
            };
            format!(
                "“{shown}” has a thousands separator, so the value stays {kept}: type it \
                 without, e.g. {example}"
            )
        }
        _ => match decimal {
            Separator::Point => not_a_number(text, kept),
            Separator::Comma => format!(
                "“{shown}” is not a number, so the value stays {kept}: type e.g. 2,5 or −0,1 \
                 or 1e-3"
            ),
        },
    }
}

/// What the parser of one input saw in this frame: nothing (it was not called), a number, or
/// text that is not one.
#[derive(Debug, Clone, Default)]
enum Seen {
    #[default]
    Nothing,
    Number,
    Refused(String),
}

/// The parser's record, shared between the parser given to the `DragValue` and the code that
/// adds it.
#[derive(Debug, Clone, Default)]
pub struct Watch(Rc<RefCell<Seen>>);

/// Notes in `seen` what the parser made of `text`.
fn record(seen: &RefCell<Seen>, text: &str, v: Option<f64>) {
    *seen.borrow_mut() = match v {
        Some(_) => Seen::Number,
        None => Seen::Refused(text.to_string()),
    };
}

/// Text an input refused, remembered while the value is the one it kept.
#[derive(Debug, Clone, Default)]
struct Refused {
    text: String,
    kept_bits: u64,
}

impl Watch {
    /// A parser for `DragValue::custom_parser` that reads as [`parse`] does and records what
    /// it saw.
    pub fn parser(&self) -> impl Fn(&str) -> Option<f64> + 'static {
        self.parser_in(Separator::Point)
    }

    /// A parser that reads as [`parse_in`] does with `decimal`, and records what it saw.
    pub fn parser_in(&self, decimal: Separator) -> impl Fn(&str) -> Option<f64> + 'static {
        let seen = self.0.clone();
        move |text| {
            let v = parse_in(text, decimal).ok();
            record(&seen, text, v);
            v
        }
    }

    /// A parser that reads as egui's own does (whitespace anywhere ignored, U+2212 a minus),
    /// for whole-number inputs, and records what it saw.
    pub fn integer_parser(&self) -> impl Fn(&str) -> Option<f64> + 'static {
        self.parser_of(|text| {
            let t: String = text
                .chars()
                .filter(|c| !c.is_whitespace())
                .map(|c| if c == '−' { '-' } else { c })
                .collect();
            t.parse().ok()
        })
    }

    fn parser_of(&self, read: fn(&str) -> Option<f64>) -> impl Fn(&str) -> Option<f64> + 'static {
        let seen = self.0.clone();
        move |text| {
            let v = read(text);
            record(&seen, text, v);
            v
        }
    }

    /// Called after the input (`response`) was added with the value it now holds: the text it
    /// refused, when the user has left it with text that is not a number and the value has
    /// not changed since. Nothing is said while the user is still typing.
    /// It also marks the first input of the frame for the "Skip to the inputs" link.
    pub fn refused(&self, ui: &Ui, response: &Response, value: f64) -> Option<String> {
        crate::skip::mark_id(ui.ctx(), crate::skip::Target::Inputs, response.id);
        let key: Id = response.id.with("refused");
        match std::mem::take(&mut *self.0.borrow_mut()) {
            Seen::Refused(text) => ui.data_mut(|d| {
                d.insert_temp(
                    key,
                    Refused {
                        text,
                        kept_bits: value.to_bits(),
                    },
                );
            }),
            Seen::Number => {
                ui.data_mut(|d| d.remove_temp::<Refused>(key));
            }
            Seen::Nothing => {}
        }
        // Escape abandons the text: nothing was refused.
        if response.lost_focus() && ui.input(|i| i.key_pressed(Key::Escape)) {
            ui.data_mut(|d| d.remove_temp::<Refused>(key));
        }
        let refused = ui.data(|d| d.get_temp::<Refused>(key))?;
        if refused.kept_bits != value.to_bits() {
            // Changed since (dragged, reset): the refusal is old news.
            ui.data_mut(|d| d.remove_temp::<Refused>(key));
            return None;
        }
        (!response.has_focus()).then_some(refused.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_with_either_minus_and_a_degree_sign() {
        assert_eq!(parse("2.5"), Some(2.5));
        assert_eq!(parse(" −1e-3 "), Some(-1e-3));
        assert_eq!(parse("90°"), Some(90.0));
        assert_eq!(parse("abc"), None);
        assert_eq!(parse(""), None);
    }

    #[test]
    fn both_separators_read_and_the_page_decides_what_could_be_either() {
        for sep in [Separator::Point, Separator::Comma] {
            assert_eq!(parse_in("0,75", sep), Ok(0.75));
            assert_eq!(parse_in("0.75", sep), Ok(0.75));
            assert_eq!(parse_in("−0,5°", sep), Ok(-0.5));
        }
        assert_eq!(parse("0,87"), Some(0.87));
        assert_eq!(parse_in("1,250", Separator::Comma), Ok(1.25));
        assert_eq!(parse("1,250"), None);
        assert_eq!(
            refusal("1,250", "3", Separator::Point),
            "“1,250” could be 1.250 or 1250, so the value stays 3: type 1.250 or 1250"
        );
        assert_eq!(
            refusal("abc", "0,5", Separator::Comma),
            "“abc” is not a number, so the value stays 0,5: type e.g. 2,5 or −0,1 or 1e-3"
        );
        assert_eq!(
            refusal("abc", "3", Separator::Point),
            not_a_number("abc", "3")
        );
        assert!(
            refusal("1.234,5", "3", Separator::Comma).ends_with("without, e.g. 1234,5"),
            "{}",
            refusal("1.234,5", "3", Separator::Comma)
        );
    }

    #[test]
    fn the_message_quotes_the_text_without_control_characters() {
        let m = not_a_number("ab\u{1b}c", "3");
        assert!(m.starts_with("“abc” is not a number"), "{m}");
        assert!(m.contains("stays 3"), "{m}");
    }
}
