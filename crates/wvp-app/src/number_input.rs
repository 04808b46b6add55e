//! Numbers typed into an input: what reads as one, and text that does not, said under the input.
//!
//! egui's `DragValue` keeps its old value when the typed text does not parse, and says nothing.
//! The parser here also remembers the text it refused, so that the input can say why its value
//! did not change once the user leaves it.

use std::cell::RefCell;
use std::rc::Rc;

use egui::{Id, Key, Response, Ui};

/// The number `text` reads as: a decimal or exponent form such as `2.5`, `-0.1` or `1e-3`, with
/// U+2212 accepted for the minus sign and a trailing degree sign ignored.
#[must_use]
pub fn parse(text: &str) -> Option<f64> {
    let t = text.trim().trim_end_matches('°').replace('−', "-");
    t.trim().parse::<f64>().ok()
}

/// What the user is told when `text` is not a number and the input keeps `kept` (as shown).
#[must_use]
pub fn not_a_number(text: &str, kept: &str) -> String {
    let text: String = text.chars().filter(|c| !c.is_control()).take(40).collect();
    format!("“{text}” is not a number, so the value stays {kept}: type e.g. 2.5, −0.1 or 1e-3")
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
        self.parser_of(parse)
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
            *seen.borrow_mut() = match v {
                Some(_) => Seen::Number,
                None => Seen::Refused(text.to_string()),
            };
            v
        }
    }

    /// Called after the input (`response`) was added with the value it now holds: the text it
    /// refused, when the user has left it with text that is not a number and the value has
    /// not changed since. Nothing is said while the user is still typing.
    pub fn refused(&self, ui: &Ui, response: &Response, value: f64) -> Option<String> {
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
    fn the_message_quotes_the_text_without_control_characters() {
        let m = not_a_number("ab\u{1b}c", "3");
        assert!(m.starts_with("“abc” is not a number"), "{m}");
        assert!(m.contains("stays 3"), "{m}");
    }
}
