//! The one formatter reproduces each formatter it replaces.

use wvp_core::format::{self, FORMULA, MESSAGE};

/// A spread of values: every decade from 1e-310 to 1e308 with both signs and a few mantissas,
/// values on the rounding edges of 4 decimals and of the 1e9 threshold, and the specials.
fn values() -> Vec<f64> {
    let mut v = vec![
        0.0,
        -0.0,
        f64::MAX,
        -f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        999_999_999.999_9,
        999_999_999.999_96,
        1e9,
        -1e9,
        9.999_95e9,
        0.000_05,
        -0.000_05,
        0.000_049_999,
        -0.000_049_999,
        1.000_05,
        2.5,
        -2.5,
        0.1 + 0.2,
    ];
    for e in -310..=308 {
        for m in [1.0, 1.234_567_89, 5.0, 9.999_99] {
            let x = m * 10f64.powi(e);
            if x.is_finite() {
                v.push(x);
                v.push(-x);
            }
        }
    }
    // Ordinary magnitudes, from the tests' one seeded generator.
    let mut r = crate::rng::Rng::new(0x9e37_79b9_7f4a_7c15);
    for _ in 0..5000 {
        let e = i32::try_from(r.below(24)).unwrap_or(0) - 12;
        v.push((r.unit() - 0.5) * 10f64.powi(e));
    }
    v
}

/// `pipeline::fmt_num` as it was before `format::FORMULA` replaced it: formulas: up to 4 decimals, trailing zeros dropped, − for minus; from
/// 1e9 on, a mantissa with up to 4 decimals and an exponent (`1e308`, `1.2346e9`), where fixed
/// notation would spell out every digit.
fn old_fmt_num(v: f64) -> String {
    fn trim(s: &str) -> &str {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            s
        }
    }
    let s = if v.is_finite() && v.abs() >= 1e9 {
        let e = format!("{v:.4e}");
        match e.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim(mantissa)),
            None => e,
        }
    } else {
        trim(&format!("{v:.4}")).to_string()
    };
    let s = if s == "-0" { "0".to_string() } else { s };
    s.replace('-', "−")
}

#[test]
fn formula_is_the_old_pipeline_fmt_num() {
    for v in values() {
        assert_eq!(FORMULA.format(v), old_fmt_num(v), "{v:e}");
    }
}

#[test]
fn message_is_error_short() {
    for v in values() {
        let old = if v == 0.0 || !v.is_finite() || (1e-5..1e9).contains(&v.abs()) {
            format!("{v}")
        } else {
            format!("{v:e}")
        };
        assert_eq!(MESSAGE.format(v), old, "{v:e}");
        assert_eq!(wvp_core::error::short(v), old, "{v:e}");
    }
}

#[test]
fn one_escaper_for_messages() {
    assert_eq!(format::escape("a\u{1b}[2J\n"), "a\\u{1b}[2J\\n");
}
