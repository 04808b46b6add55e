//! `wvp check`: every number the seed's complete example prints, against the computed trace.

use std::fmt::Write as _;

use wvp_core::format::{Decimals, Format, TERMINAL};
use wvp_core::seed::{CLIP, Comparison, NDC, PIXELS, VERTEX_ORDER, compare};
use wvp_core::{PixelY, Trace};

fn convention(y: PixelY) -> &'static str {
    match y {
        PixelY::Up => "pixel y up, as the slide's pixel table",
        PixelY::Down => "pixel y down, as the Step V formula",
    }
}

/// `v` at up to `decimals` decimals, trailing zeros dropped ([`TERMINAL`], trimmed).
pub fn short(v: f64, decimals: usize) -> String {
    Format {
        decimals: Decimals::UpTo(decimals),
        ..TERMINAL.with_decimals(decimals)
    }
    .format(v)
}

/// Which printed cell: the per-vertex tables have a column per vertex and a row per coordinate.
fn cell_name(c: &Comparison) -> String {
    let per_vertex = [CLIP.key, NDC.key, PIXELS.key].contains(&c.table);
    match (
        per_vertex,
        VERTEX_ORDER.get(c.col),
        ["x", "y", "z", "w"].get(c.row),
    ) {
        (true, Some(vertex), Some(coordinate)) => format!("vertex {vertex}, {coordinate}"),
        _ => format!("{}, row {}, column {}", c.table, c.row + 1, c.col + 1),
    }
}

fn summary(out: &mut String, trace: &Trace, y: PixelY) {
    let results: Vec<Comparison> = compare(trace, y);
    let matching = results.iter().filter(|c| c.matches).count();
    let _ = writeln!(
        out,
        "\nWith {}: {matching} of {} printed numbers match",
        convention(y),
        results.len()
    );
    let mismatches: Vec<&Comparison> = results.iter().filter(|c| !c.matches).collect();
    if mismatches.is_empty() {
        return;
    }
    let _ = writeln!(out, "  mismatches");
    for c in mismatches {
        let computed = c
            .computed
            .map_or_else(|| "nothing".to_string(), |v| short(v, 4));
        let _ = writeln!(
            out,
            "  - {}, {}: printed {}, computed {computed}{}",
            c.location,
            cell_name(c),
            c.printed,
            if c.tolerance > 0.0 {
                format!(" (tolerance ±{})", short(c.tolerance, 6))
            } else {
                String::new()
            }
        );
    }
}

/// The report for the starship's trace.
#[must_use]
pub fn render(trace: &Trace) -> String {
    let mut out = String::from(
        "The seed's complete example, every printed number against the computed trace\n\
         (a printed value matches when the computed one rounds to it; pixels as closest integers)\n",
    );
    summary(&mut out, trace, PixelY::Up);
    summary(&mut out, trace, PixelY::Down);
    out.push_str(
        "\nThe pixel table's y grows upwards while the Step V formula's grows downwards: \
         see `wvp notes`, pixel-y-direction.\n",
    );
    out
}

#[cfg(test)]
mod tests {
    use super::short;

    #[test]
    fn short_trims_zeros() {
        assert_eq!(short(0.5, 4), "0.5");
        assert_eq!(short(-0.00001, 4), "0");
        assert_eq!(short(100.0, 0), "100");
        assert_eq!(short(-2.345_67, 4), "-2.3457");
        assert_eq!(short(0.000_05, 6), "0.00005");
        // Before: 309 digits.
        assert_eq!(short(1e308, 4), "1e308");
    }
}
