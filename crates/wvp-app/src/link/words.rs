//! What serde says about a link's pair (`unknown variant`, `missing field`), in the user's words.

use crate::state::Tab;

/// The names between backticks in `text`: `` `a`, `b` `` gives `["a", "b"]`.
fn backticked(text: &str) -> Vec<&str> {
    text.split('`').skip(1).step_by(2).collect()
}

/// "a", "a or b", "a, b or c".
fn one_of(names: &[&str]) -> String {
    match names {
        [] => "nothing".into(),
        [one] => (*one).into(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// What serde's name of a type means to a person.
fn expected_in_words(expected: &str) -> String {
    match expected {
        "u8" | "u16" | "u32" | "u64" | "usize" => "a whole number from 0 up".into(),
        "i8" | "i16" | "i32" | "i64" | "isize" => "a whole number".into(),
        "f32" | "f64" => "a number".into(),
        "a boolean" => "true or false".into(),
        other => other.trim_start_matches("a ").into(),
    }
}

/// Why the pair `key=value` was refused, from serde's `message` about the state it would make;
/// `tab` is the tab that the link opens.
pub(super) fn plain(message: &str, pair: &str, tab: Tab) -> String {
    let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
    let (first, expected) = message.split_once(", expected ").unwrap_or((message, ""));
    if let Some(rest) = first.strip_prefix("unknown variant `") {
        let got = rest.trim_end_matches('`');
        if key == "tab" || key == "panel" {
            let tabs: Vec<&str> = Tab::ALL.iter().map(|(_, label)| *label).collect();
            return format!(
                "{key}={got} is not a tab of the explorer ({}); opened {}",
                one_of(&tabs),
                tab.label()
            );
        }
        return format!("{key}={got} is not {}", one_of(&backticked(expected)));
    }
    if first.starts_with("unknown field `") {
        return format!(
            "{key} is not a setting of the explorer (a typo, or a link from another version)"
        );
    }
    if let Some(rest) = first.strip_prefix("missing field `") {
        let field = rest.trim_end_matches('`');
        return format!("{key} needs the other settings of its kind as well: “{field}” is missing");
    }
    if first.starts_with("invalid value") || first.starts_with("invalid type") {
        return format!(
            "{key}={value} is not accepted: expected {}",
            expected_in_words(expected)
        );
    }
    message.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serde_messages_become_sentences_about_the_pair() {
        let tab = plain(
            "unknown variant `bogus`, expected one of `pipeline`, `quaternions`, `euler`, `notes`",
            "tab=bogus",
            Tab::Pipeline,
        );
        assert_eq!(
            tab,
            "tab=bogus is not a tab of the explorer (Starship pipeline, Quaternions, Euler \
             angles, Exercises or Seed notes); opened Starship pipeline"
        );
        assert_eq!(
            plain(
                "unknown variant `pink`, expected one of `system`, `light`, `dark`",
                "theme=pink",
                Tab::Pipeline
            ),
            "theme=pink is not system, light or dark"
        );
        assert_eq!(
            plain(
                "invalid value: integer `-5`, expected u32",
                "screen.width=-5",
                Tab::Pipeline
            ),
            "screen.width=-5 is not accepted: expected a whole number from 0 up"
        );
        assert!(
            plain(
                "unknown field `wobble`, expected one of `tab`",
                "wobble=3",
                Tab::Euler
            )
            .starts_with("wobble is not a setting of the explorer")
        );
    }
}
