//! The command line of `wvp exercise` and `wvp worksheet` (clap derive, as in `args`).
//!
//! A topic is given by its stable id (`world_matrix`), checked against `Topic::ALL` so that a
//! typo gets clap's list of the ids and a suggestion; a seed is any whole number from 0 to
//! 2^64 − 1, the same number as in the page's `#ex=TOPIC&seed=N`.

use std::path::PathBuf;
use std::str::FromStr;

use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Args, Subcommand, ValueEnum, ValueHint};
use wvp_core::exercise::Topic;

/// The most variants one worksheet holds: a class set and then some, while a typo such as
/// `1-30000` is refused rather than printed.
pub const MAX_WORKSHEET_VARIANTS: u64 = 500;

/// `wvp exercise …`.
#[derive(Debug, Clone, PartialEq, Subcommand)]
pub enum ExerciseCommand {
    /// The topics, their ids and titles
    List(ListArgs),
    /// A variant: the statement, the givens and the parts to answer
    #[command(long_about = NEW_ABOUT)]
    New(VariantArgs),
    /// A variant's key: every part's value and the worked solution
    Key(VariantArgs),
    /// Marks an answer (JSON, the part ids of `key` as names) cell by cell
    #[command(long_about = CHECK_ABOUT, after_long_help = ANSWER_FORMAT)]
    Check(CheckArgs),
}

const NEW_ABOUT: &str = "\
Prints a variant of a topic: the statement, the givens (rounded as the student sees them) and
the parts to answer. With --format json the exercise as the engine has it; for the pipeline
topics its \"scene\" is the variant's whole scene in the format of `wvp scene`, so
  wvp exercise new --topic vertex_pipeline --seed 7 --format json | jq .scene > v7.json
  wvp trace --scene v7.json
traces the variant";

const CHECK_ABOUT: &str = "\
Marks an answer to a variant: per part right or wrong, each cell, the mistakes recognised (by
id, e.g. transposed, reversed_order), notes, whether a part is consistent with the student's own
previous part (error carried forward), and the score. Always exits 0 for an answer that was
marked, right or wrong; 2 for an answer file that cannot be read";

const ANSWER_FORMAT: &str = "\
Answer format (JSON object; the names are the part ids `wvp exercise key` prints)
  {\"M_W\": [16 numbers, row by row] or [[4 numbers], [4], [4], [4]],
   \"q\": [a, b, c, d],  \"p_clip\": [x, y, z, w],  \"theta\": 0.5,
   \"locked\": \"yes\",  \"outside\": [\"left\", \"far\"]}
A part left out is marked as not answered; an unknown name is an error";

/// The options of `wvp exercise list`.
#[derive(Debug, Clone, PartialEq, Eq, Args)]
pub struct ListArgs {
    /// The output format
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t)]
    pub format: ExerciseFormat,
}

/// A topic and a seed, and the output format: `wvp exercise new` and `key`.
#[derive(Debug, Clone, PartialEq, Args)]
pub struct VariantArgs {
    /// The topic's id (see `wvp exercise list`)
    #[arg(long, value_name = "TOPIC", value_parser = topic_parser())]
    pub topic: Topic,
    /// The variant: any whole number from 0 up
    #[arg(long, value_name = "N")]
    pub seed: u64,
    /// The output format
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t)]
    pub format: ExerciseFormat,
}

/// The options of `wvp exercise check`.
#[derive(Debug, Clone, PartialEq, Args)]
pub struct CheckArgs {
    /// The variant and the output format
    #[command(flatten)]
    pub variant: VariantArgs,
    /// The answer file (JSON); - reads standard input
    #[arg(long, value_name = "FILE", value_hint = ValueHint::FilePath)]
    pub answer: PathBuf,
}

impl CheckArgs {
    /// Where the answer comes from.
    #[must_use]
    pub fn source(&self) -> AnswerSource {
        if self.answer.as_os_str() == "-" {
            AnswerSource::Stdin
        } else {
            AnswerSource::File(self.answer.clone())
        }
    }
}

/// Where an answer comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AnswerSource {
    /// Standard input (`--answer -`).
    Stdin,
    /// A file.
    File(PathBuf),
}

/// The output format of `wvp exercise`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum ExerciseFormat {
    /// For people
    #[default]
    Text,
    /// The engine's types, serialized
    Json,
}

pub const WORKSHEET_ABOUT: &str = "\
Writes a printable sheet of variants of one topic to standard output, one variant per seed,
numbered by seed: the statement, the givens and a box for each part. The key is a separate
document, written with --key (the values and the worked solution of the same seeds), so the
sheet can be handed out and the key kept:
  wvp worksheet --topic world_matrix --seeds 1-30 > sheet.html
  wvp worksheet --topic world_matrix --seeds 1-30 --key > key.html
HTML prints one variant per page (open it in a browser and print); Markdown is for a course
page or pandoc";

/// The options of `wvp worksheet`.
#[derive(Debug, Clone, PartialEq, Args)]
pub struct WorksheetArgs {
    /// The topic's id (see `wvp exercise list`)
    #[arg(long, value_name = "TOPIC", value_parser = topic_parser())]
    pub topic: Topic,
    /// The seeds: a range A-B (both included) or one number
    #[arg(long, value_name = "A-B")]
    pub seeds: SeedRange,
    /// The output format
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t)]
    pub format: WorksheetFormat,
    /// Write the answer key of the same variants instead of the sheet
    #[arg(long)]
    pub key: bool,
}

/// `wvp worksheet`'s output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum WorksheetFormat {
    /// A standalone HTML page, one variant per printed page
    #[default]
    Html,
    /// Markdown
    Md,
}

/// The seeds of a worksheet, `start..=end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SeedRange {
    /// The first seed.
    pub start: u64,
    /// The last seed, included.
    pub end: u64,
}

impl SeedRange {
    /// Every seed of the range, in order.
    pub fn seeds(self) -> impl Iterator<Item = u64> {
        self.start..=self.end
    }
}

impl FromStr for SeedRange {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let number = |t: &str| {
            t.trim().parse::<u64>().map_err(|_| {
                format!("expected seeds as A-B (e.g. 1-30) or one number, and '{t}' is not a whole number from 0 up")
            })
        };
        let (start, end) = match s.split_once('-') {
            Some((a, b)) => (number(a)?, number(b)?),
            None => {
                let n = number(s)?;
                (n, n)
            }
        };
        if start > end {
            return Err(format!(
                "the range {start}-{end} is empty: the first seed must not be greater than the last"
            ));
        }
        if end - start >= MAX_WORKSHEET_VARIANTS {
            return Err(format!(
                "{start}-{end} is {} variants; a worksheet holds at most {MAX_WORKSHEET_VARIANTS}",
                u128::from(end - start) + 1
            ));
        }
        Ok(Self { start, end })
    }
}

/// Parses a topic id into a [`Topic`]; clap lists the ids on a typo and completes them.
fn topic_parser() -> impl TypedValueParser<Value = Topic> {
    PossibleValuesParser::new(Topic::ALL.map(Topic::id)).try_map(|id: String| {
        Topic::from_id(&id).ok_or_else(|| format!("there is no topic '{id}'"))
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    #[test]
    fn seed_ranges() {
        assert_eq!(
            "1-30".parse::<SeedRange>(),
            Ok(SeedRange { start: 1, end: 30 })
        );
        assert_eq!("7".parse::<SeedRange>().unwrap().seeds().count(), 1);
        assert_eq!(" 3 - 5".parse::<SeedRange>().unwrap().seeds().count(), 3);
        let big = format!("{}-{}", u64::MAX - 1, u64::MAX);
        assert_eq!(big.parse::<SeedRange>().unwrap().seeds().count(), 2);
        for bad in ["", "a-b", "30-1", "1-", "-5", "1-2-3", "0-500", "1.5"] {
            assert!(bad.parse::<SeedRange>().is_err(), "{bad} parsed");
        }
        assert!("0-499".parse::<SeedRange>().is_ok());
        let e = "30-1".parse::<SeedRange>().unwrap_err();
        assert!(e.contains("empty"), "{e}");
    }
}
