//! Which decimal separator a language writes, from its BCP 47 tag (`de-DE`, `pt_BR`, `en`).
//!
//! The table follows CLDR's decimal symbol for each language's default region, with the
//! regions that differ from their language's (Swiss German and Italian, most of Spanish-speaking
//! America: the point; South African English: the comma). Languages not listed write the point.

use super::Separator;

/// Languages (ISO 639 codes) whose default region writes a decimal comma in CLDR.
const COMMA_LANGUAGES: &[&str] = &[
    "af", "az", "be", "bg", "bs", "ca", "cs", "da", "de", "el", "es", "et", "eu", "fi", "fo", "fr",
    "gl", "hr", "hu", "hy", "id", "is", "it", "ka", "kk", "ky", "lb", "lt", "lv", "mk", "nb", "nl",
    "nn", "no", "pl", "pt", "ro", "ru", "sk", "sl", "sq", "sr", "sv", "tk", "tr", "uk", "uz", "vi",
];

/// Language and region pairs that write the other separator than their language.
const REGION_EXCEPTIONS: &[(&str, &str, Separator)] = &[
    ("de", "ch", Separator::Point),
    ("de", "li", Separator::Point),
    ("it", "ch", Separator::Point),
    ("es", "mx", Separator::Point),
    ("es", "us", Separator::Point),
    ("es", "419", Separator::Point),
    ("es", "pr", Separator::Point),
    ("es", "do", Separator::Point),
    ("es", "gt", Separator::Point),
    ("es", "hn", Separator::Point),
    ("es", "ni", Separator::Point),
    ("es", "pa", Separator::Point),
    ("es", "sv", Separator::Point),
    ("en", "za", Separator::Comma),
];

/// The decimal separator that a reader of `tag` (a BCP 47 language tag such as `de-DE`,
/// `pt-BR`, `sr-Latn-RS`, or a POSIX-style `de_DE.UTF-8`) expects; the point for an empty or
/// unknown tag.
#[must_use]
pub fn decimal_for_language(tag: &str) -> Separator {
    let tag = tag
        .split('.')
        .next()
        .unwrap_or_default()
        .to_ascii_lowercase();
    let mut parts = tag.split(['-', '_']);
    let language = parts.next().unwrap_or_default();
    // The region is the first subtag of two letters or three digits (after an optional script).
    let region = parts.find(|p| {
        (p.len() == 2 && p.bytes().all(|b| b.is_ascii_alphabetic()))
            || (p.len() == 3 && p.bytes().all(|b| b.is_ascii_digit()))
    });
    if let Some(region) = region
        && let Some((_, _, sep)) = REGION_EXCEPTIONS
            .iter()
            .find(|(l, r, _)| *l == language && *r == region)
    {
        return *sep;
    }
    if COMMA_LANGUAGES.contains(&language) {
        Separator::Comma
    } else {
        Separator::Point
    }
}

/// The separator for a reader whose preferred languages are `tags`, most preferred first (the
/// browser's `navigator.languages`): the first one's, or the point when there is none.
#[must_use]
pub fn decimal_for_languages<S: AsRef<str>>(tags: &[S]) -> Separator {
    tags.iter()
        .map(AsRef::as_ref)
        .find(|t| !t.trim().is_empty())
        .map_or(Separator::Point, decimal_for_language)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_language_gets_its_separator() {
        use Separator::{Comma, Point};
        for (tag, sep) in [
            ("de-DE", Comma),
            ("de", Comma),
            ("de-AT", Comma),
            ("de-CH", Point),
            ("fr-FR", Comma),
            ("fr-CA", Comma),
            ("es-ES", Comma),
            ("es-AR", Comma),
            ("es-MX", Point),
            ("es-419", Point),
            ("it-IT", Comma),
            ("it-CH", Point),
            ("pt-BR", Comma),
            ("pt-PT", Comma),
            ("nl-NL", Comma),
            ("nl-BE", Comma),
            ("ru-RU", Comma),
            ("pl-PL", Comma),
            ("cs-CZ", Comma),
            ("sv-SE", Comma),
            ("da-DK", Comma),
            ("fi-FI", Comma),
            ("nb-NO", Comma),
            ("tr-TR", Comma),
            ("id-ID", Comma),
            ("vi-VN", Comma),
            ("uk-UA", Comma),
            ("sr-Latn-RS", Comma),
            ("de_DE.UTF-8", Comma),
            ("DE-de", Comma),
            ("en-US", Point),
            ("en-GB", Point),
            ("en-ZA", Comma),
            ("en", Point),
            ("zh-CN", Point),
            ("ja-JP", Point),
            ("ko-KR", Point),
            ("hi-IN", Point),
            ("he-IL", Point),
            ("th-TH", Point),
            ("", Point),
            ("x-klingon", Point),
            ("C", Point),
        ] {
            assert_eq!(decimal_for_language(tag), sep, "{tag}");
        }
    }

    #[test]
    fn the_first_preferred_language_decides() {
        assert_eq!(decimal_for_languages(&["de-DE", "en-US"]), Separator::Comma);
        assert_eq!(decimal_for_languages(&["en-US", "de-DE"]), Separator::Point);
        assert_eq!(decimal_for_languages(&["", "fr"]), Separator::Comma);
        assert_eq!(decimal_for_languages::<&str>(&[]), Separator::Point);
    }
}
