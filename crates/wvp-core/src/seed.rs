//! The numbers the seed's "complete projection example" prints, exactly as printed, and their
//! comparison with what the core computes.
//!
//! The slides come from a spreadsheet with a comma as decimal separator that drops trailing
//! zeros ("0,5", "6,9"): a value is taken to be rounded to the digits it shows, and never fewer
//! than two decimals (the slides' stated precision).

use serde::Serialize;

use crate::pipeline::{MatrixKey, StageKey, Trace};
use crate::scene::PixelY;

/// Which table of the seed: one of the trace's matrices or stages, or the closest pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TableKey {
    /// A matrix, keyed as the trace's.
    Matrix(MatrixKey),
    /// A per-vertex stage (clip and NDC are printed).
    Stage(StageKey),
    /// The closest integer pixels, y up as the slide's table prints them.
    ClosestPixel,
}

impl TableKey {
    /// The stable key: the matrix's or stage's key, or `pixel_y_up_rounded`.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Matrix(k) => k.as_str(),
            Self::Stage(k) => k.as_str(),
            Self::ClosestPixel => "pixel_y_up_rounded",
        }
    }
}

impl std::fmt::Display for TableKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Serialize for TableKey {
    /// As [`TableKey::as_str`].
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

/// A table of the seed, as text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrintedTable {
    /// Which table; for matrices the trace's matrix key.
    pub key: TableKey,
    /// Where it is printed.
    pub location: &'static str,
    /// Rows of cells, as printed (comma decimals).
    pub rows: &'static [&'static [&'static str]],
}

const ID: &[&[&str]] = &[
    &["1", "0", "0", "0"],
    &["0", "1", "0", "0"],
    &["0", "0", "1", "0"],
    &["0", "0", "0", "1"],
];

/// The matrices the complete example prints, keyed as the trace's matrices.
pub const MATRICES: &[PrintedTable] = &[
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldTranslation),
        location: "Complete example, Step I: T",
        rows: &[
            &["1", "0", "0", "3"],
            &["0", "1", "0", "-1"],
            &["0", "0", "1", "-5"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldYaw),
        location: "Complete example, Step I: Ry",
        rows: &[
            &["-0,5", "0", "0,87", "0"],
            &["0", "1", "0", "0"],
            &["-0,87", "0", "-0,5", "0"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldPitch),
        location: "Complete example, Step I: Rx",
        rows: &[
            &["1", "0", "0", "0"],
            &["0", "0,71", "-0,71", "0"],
            &["0", "0,71", "0,71", "0"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldRoll),
        location: "Complete example, Step I: Rz",
        rows: ID,
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldScale),
        location: "Complete example, Step I: S",
        rows: ID,
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::WorldFromObject),
        location: "Complete example, Step I: Mw",
        rows: &[
            &["-0,5", "0,61", "0,61", "3"],
            &["0", "0,71", "-0,71", "-1"],
            &["-0,87", "-0,35", "-0,35", "-5"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ViewRoll),
        location: "Complete example, Step II: Rz",
        rows: ID,
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ViewPitch),
        location: "Complete example, Step II: Rx",
        rows: &[
            &["1", "0", "0", "0"],
            &["0", "0,87", "-0,5", "0"],
            &["0", "0,5", "0,87", "0"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ViewYaw),
        location: "Complete example, Step II: Ry",
        rows: &[
            &["0,71", "0", "0,71", "0"],
            &["0", "1", "0", "0"],
            &["-0,71", "0", "0,71", "0"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ViewTranslation),
        location: "Complete example, Step II: T",
        rows: &[
            &["1", "0", "0", "0"],
            &["0", "1", "0", "-3"],
            &["0", "0", "1", "0"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ViewFromWorld),
        location: "Complete example, Step II: Mv",
        rows: &[
            &["0,71", "0", "0,71", "0"],
            &["0,35", "0,87", "-0,35", "-2,6"],
            &["-0,61", "0,5", "0,61", "-1,5"],
            &["0", "0", "0", "1"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ClipFromView),
        location: "Complete example, Step III: Pp",
        rows: &[
            &["0,8", "0", "0", "0"],
            &["0", "1", "0", "0"],
            &["0", "0", "-1,11", "-1,06"],
            &["0", "0", "-1", "0"],
        ],
    },
    PrintedTable {
        key: TableKey::Matrix(MatrixKey::ClipFromObject),
        location: "Complete example, Step I-II-III: World-View-Projection",
        rows: &[
            &["-0,7727", "0,15", "0,15", "-1,13"],
            &["0,1294", "0,95", "-0,27", "-0,64"],
            &["0,249", "0,26", "1,05", "6,61"],
            &["0,2241", "0,24", "0,95", "6,9"],
        ],
    },
];

/// Clipping coordinates: one column per vertex A, B, C, D; rows x, y, z, w.
pub const CLIP: PrintedTable = PrintedTable {
    key: TableKey::Stage(StageKey::Clip),
    location: "Complete example: Clipping Coordinates",
    rows: &[
        &["-1,4242", "-1,7577", "-0,84", "-0,21"],
        &["-0,0939", "-0,7771", "0,05", "-1,04"],
        &["4,5098", "7,9091", "7,92", "7,41"],
        &["5,0089", "8,0682", "8,08", "7,62"],
    ],
};

/// Normalized screen coordinates: columns A–D; rows x, y, z.
pub const NDC: PrintedTable = PrintedTable {
    key: TableKey::Stage(StageKey::Ndc),
    location: "Complete example, Step IV: Normalized Screen Coordinates",
    rows: &[
        &["-0,28", "-0,22", "-0,10", "-0,03"],
        &["-0,02", "-0,10", "0,01", "-0,14"],
        &["0,90", "0,98", "0,98", "0,97"],
    ],
};

/// Pixel coordinates, closest integers: columns A–D; rows x, y (y up, see the notes).
pub const PIXELS: PrintedTable = PrintedTable {
    key: TableKey::ClosestPixel,
    location: "Complete example, Step V: Pixel Coordinates",
    rows: &[&["343", "375", "430", "466"], &["264", "244", "271", "233"]],
};

/// The vertex order of the per-vertex tables.
pub const VERTEX_ORDER: [&str; 4] = ["A", "B", "C", "D"];

/// Parses a printed cell ("-0,87") into its value and the number of decimals it shows.
#[must_use]
pub fn parse_cell(text: &str) -> Option<(f64, usize)> {
    let t = text.replace(',', ".");
    let decimals = t.split_once('.').map_or(0, |(_, f)| f.len());
    t.parse().ok().map(|v| (v, decimals))
}

/// The tolerance a printed cell implies: half a unit of its last digit, at least 0.005.
#[must_use]
pub fn tolerance(decimals: usize) -> f64 {
    let d = i32::try_from(decimals.max(2)).unwrap_or(2);
    0.5 * 10f64.powi(-d) + 1e-9
}

/// One printed number next to the computed one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Which table.
    pub table: TableKey,
    /// Where it is printed.
    pub location: &'static str,
    /// Row (0-based).
    pub row: usize,
    /// Column (0-based).
    pub col: usize,
    /// The cell as printed.
    pub printed: &'static str,
    /// Its value.
    pub printed_value: f64,
    /// The value the core computed, if any.
    pub computed: Option<f64>,
    /// Half a unit of the printed last digit.
    pub tolerance: f64,
    /// Whether the computed value rounds to the printed one.
    pub matches: bool,
}

fn compare_table(
    table: &PrintedTable,
    value: impl Fn(usize, usize) -> Option<f64>,
    tol_override: Option<f64>,
) -> Vec<Comparison> {
    let mut out = Vec::new();
    for (r, row) in table.rows.iter().enumerate() {
        for (c, cell) in row.iter().enumerate() {
            let Some((printed_value, decimals)) = parse_cell(cell) else {
                continue;
            };
            let computed = value(r, c);
            let tolerance = tol_override.unwrap_or_else(|| tolerance(decimals));
            let matches = computed.is_some_and(|v| (v - printed_value).abs() <= tolerance);
            out.push(Comparison {
                table: table.key,
                location: table.location,
                row: r,
                col: c,
                printed: cell,
                printed_value,
                computed,
                tolerance,
                matches,
            });
        }
    }
    out
}

/// Compares every printed number of the complete example with `trace`.
///
/// Pixel rows are compared as the closest integers in the convention `pixel_y`: with
/// [`PixelY::Up`] the slide's table is reproduced; with [`PixelY::Down`] (the formula) its y row
/// differs, which is the misprint the notes explain.
#[must_use]
pub fn compare(trace: &Trace, pixel_y: PixelY) -> Vec<Comparison> {
    let mut out = Vec::new();
    for table in MATRICES {
        let TableKey::Matrix(key) = table.key else {
            continue;
        };
        if let Some(m) = trace.matrices.get(key) {
            out.extend(compare_table(table, |r, c| Some(m.at(r, c)), None));
        }
    }
    let vertex = |c: usize| trace.vertex(VERTEX_ORDER[c]);
    out.extend(compare_table(
        &CLIP,
        |r, c| vertex(c).map(|v| v.clip[r]),
        None,
    ));
    out.extend(compare_table(
        &NDC,
        |r, c| vertex(c).and_then(|v| v.ndc.as_ref().ok().map(|n| n[r])),
        None,
    ));
    out.extend(compare_table(
        &PIXELS,
        |r, c| {
            vertex(c)
                .and_then(|v| v.pixel_rounded(pixel_y))
                .map(|p| p[r] as f64)
        },
        Some(0.0),
    ));
    out
}
