//! Rounding for display only: the core's values are never changed.

/// `v` with `precision` decimals and a real minus sign; "−0.00" is shown as "0.00".
#[must_use]
pub fn num(v: f64, precision: usize) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        };
    }
    let s = format!("{v:.precision$}");
    let negative_zero = s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.');
    if negative_zero {
        s[1..].to_string()
    } else {
        s.replace('-', "−")
    }
}

/// "(x, y, z)" with each component rounded.
#[must_use]
pub fn tuple(v: &[f64], precision: usize) -> String {
    let parts: Vec<String> = v.iter().map(|x| num(*x, precision)).collect();
    format!("({})", parts.join(", "))
}

/// "a + bi − cj + dk" with each component rounded and signs folded in.
#[must_use]
pub fn quaternion(q: wvp_core::Quaternion, precision: usize) -> String {
    let term = |v: f64| {
        if v < 0.0 {
            format!(" − {}", num(-v, precision))
        } else {
            format!(" + {}", num(v, precision))
        }
    };
    format!(
        "{}{}i{}j{}k",
        num(q.a, precision),
        term(q.b),
        term(q.c),
        term(q.d)
    )
}
