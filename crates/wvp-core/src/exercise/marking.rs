//! Marking an answer against a built variant: per cell, per part, with the mistakes named and
//! the error carried forward.

use super::answer::{Answer, Value};
use super::mistake::Mistake;
use super::report::{PartReport, Report};
use super::spec::{Chain, Expect, Expected, PartSpec, Variant};

const SAME_ROTATION: &str = "−q is the same rotation as q";

/// Marks `answer`.
pub(super) fn mark(variant: &Variant, answer: &Answer) -> Report {
    let parts: Vec<PartReport> = variant
        .specs
        .iter()
        .map(|spec| mark_part(variant, spec, answer))
        .collect();
    let score = parts.iter().map(|p| p.score).sum();
    let max = parts.iter().map(|p| p.max).sum();
    let first_wrong = parts.iter().find(|p| !p.right).map(|p| p.id);
    Report {
        topic: variant.topic,
        seed: variant.seed,
        parts,
        score,
        max,
        first_wrong,
    }
}

fn mark_part(variant: &Variant, spec: &PartSpec, answer: &Answer) -> PartReport {
    let value = answer.get(spec.part.id);
    match &spec.expect {
        Expect::Numbers { expected, rotation } => {
            match read_numbers(value, expected.values.len()) {
                Ok(None) => unanswered(spec, expected.values.len()),
                Err(reason) => malformed(spec, expected.values.len(), reason),
                Ok(Some(given)) => mark_numbers(variant, spec, expected, *rotation, &given, answer),
            }
        }
        Expect::Choice { right, mistakes } => mark_choice(spec, right, mistakes, value),
        Expect::Set { right, mistakes } => mark_set(spec, right, mistakes, value),
    }
}

/// A number typed as text: "0,87", "−1.5", " 2 ".
fn parse_number(s: &str) -> Option<f64> {
    let t = s.trim().replace('−', "-").replace(',', ".");
    t.parse::<f64>().ok()
}

/// The numbers of a numeric part: `Ok(None)` when unanswered, `Err` with the reason when
/// the value is not `n` finite numbers.
fn read_numbers(value: Option<&Value>, n: usize) -> Result<Option<Vec<f64>>, String> {
    let numbers = match value {
        None => return Ok(None),
        Some(Value::Numbers(v)) => v.clone(),
        // Numbers typed as text, as a host page may pass them.
        Some(Value::Set(texts)) => texts
            .iter()
            .map(|t| {
                parse_number(t).ok_or_else(|| {
                    format!("“{}” is not a number", crate::format::escape_within(t, 40))
                })
            })
            .collect::<Result<Vec<_>, _>>()?,
        Some(Value::Choice(t)) => match parse_number(t) {
            Some(v) => vec![v],
            None => {
                return Err(format!(
                    "Expected {n} number{}, got the text “{}”",
                    if n == 1 { "" } else { "s" },
                    crate::format::escape_within(t, 40)
                ));
            }
        },
    };
    if numbers.len() != n {
        return Err(format!(
            "Expected {n} number{}, got {}",
            if n == 1 { "" } else { "s" },
            numbers.len()
        ));
    }
    if let Some(i) = numbers.iter().position(|v| !v.is_finite()) {
        return Err(format!("Cell {} is not a finite number", i + 1));
    }
    Ok(Some(numbers))
}

/// Per cell, whether `given` is within `tol` of `values`.
fn cells_within(given: &[f64], values: &[f64], tol: &[f64]) -> Vec<bool> {
    given
        .iter()
        .zip(values)
        .zip(tol)
        .map(|((g, v), t)| (g - v).abs() <= *t)
        .collect()
}

/// Per cell right or wrong, and whether it took −q to be right.
fn compare(given: &[f64], values: &[f64], tol: &[f64], rotation: bool) -> (Vec<bool>, bool) {
    let cells = cells_within(given, values, tol);
    if rotation && !cells.iter().all(|c| *c) {
        let negated: Vec<f64> = values.iter().map(|v| -v).collect();
        let flipped = cells_within(given, &negated, tol);
        if flipped.iter().all(|c| *c) {
            return (flipped, true);
        }
    }
    (cells, false)
}

fn all(cells: &[bool]) -> bool {
    cells.iter().all(|c| *c)
}

/// The mistakes whose result `given` matches, where that result differs from the right one.
fn recognise(given: &[f64], expected: &Expected, rotation: bool, found: &mut Vec<Mistake>) {
    for (mistake, result) in &expected.mistakes {
        if result.len() != given.len() || found.contains(mistake) {
            continue;
        }
        let distinct = !all(&compare(result, &expected.values, &expected.tol, rotation).0);
        if distinct && all(&compare(given, result, &expected.tol, rotation).0) {
            found.push(*mistake);
        }
    }
}

/// The student's values of the chain's earlier parts, when all of them are readable.
fn previous(variant: &Variant, chain: &Chain, answer: &Answer) -> Option<Vec<Vec<f64>>> {
    chain
        .previous
        .iter()
        .map(|id| {
            let spec = variant.spec(id)?;
            let n = spec.part.shape.cells();
            read_numbers(answer.get(*id), n).ok().flatten()
        })
        .collect()
}

fn mark_numbers(
    variant: &Variant,
    spec: &PartSpec,
    expected: &Expected,
    rotation: bool,
    given: &[f64],
    answer: &Answer,
) -> PartReport {
    let (mut cells, flipped) = compare(given, &expected.values, &expected.tol, rotation);
    let mut mistakes = Vec::new();
    let mut notes = Vec::new();
    let mut consistent = false;
    let own = spec.chain.as_ref().and_then(|chain| {
        let prev = previous(variant, chain, answer)?;
        let slices: Vec<&[f64]> = prev.iter().map(Vec::as_slice).collect();
        (chain.derive)(&slices)
    });
    if let Some(own) = &own {
        let (own_cells, _) = compare(given, &own.values, &own.tol, rotation);
        consistent = all(&own_cells);
        // Right means right against the key and against the student's own earlier values:
        // a number that is near the key but not what the student's own numbers give was not
        // computed from them.
        for (c, o) in cells.iter_mut().zip(&own_cells) {
            *c = *c && *o;
        }
    }
    let right = all(&cells);
    if !right {
        recognise(given, expected, rotation, &mut mistakes);
        if let Some(own) = &own {
            recognise(given, own, rotation, &mut mistakes);
        }
    }
    if right && flipped {
        notes.push(SAME_ROTATION.to_string());
    }
    let max = 1.0;
    let score = if right {
        max
    } else if consistent {
        if let Some(chain) = &spec.chain {
            notes.push(format!(
                "Consistent with your {}: marked as carried forward",
                chain.previous.join(", ")
            ));
        }
        max
    } else {
        share(&cells) * max
    };
    PartReport {
        id: spec.part.id,
        answered: true,
        right,
        cells,
        mistakes,
        notes,
        consistent_with_previous: consistent,
        score,
        max,
    }
}

/// The share of right cells.
fn share(cells: &[bool]) -> f64 {
    if cells.is_empty() {
        return 0.0;
    }
    let right = cells.iter().filter(|c| **c).count();
    // Counts of a few dozen cells convert exactly.
    right as f64 / cells.len() as f64
}

fn unanswered(spec: &PartSpec, n: usize) -> PartReport {
    PartReport {
        id: spec.part.id,
        answered: false,
        right: false,
        cells: vec![false; n],
        mistakes: Vec::new(),
        notes: vec!["Not answered".into()],
        consistent_with_previous: false,
        score: 0.0,
        max: 1.0,
    }
}

fn malformed(spec: &PartSpec, n: usize, reason: String) -> PartReport {
    PartReport {
        answered: true,
        notes: vec![reason],
        ..unanswered(spec, n)
    }
}

fn normal(s: &str) -> String {
    s.trim().to_lowercase()
}

fn options(spec: &PartSpec) -> &[String] {
    match &spec.part.shape {
        super::question::Shape::Choice(o) | super::question::Shape::Set(o) => o,
        _ => &[],
    }
}

fn mark_choice(
    spec: &PartSpec,
    right: &str,
    mistakes: &[(Mistake, String)],
    value: Option<&Value>,
) -> PartReport {
    let picked = match value {
        None => return unanswered(spec, 1),
        Some(Value::Choice(c)) => c,
        Some(_) => return malformed(spec, 1, "Expected one of the options".into()),
    };
    if !options(spec).iter().any(|o| normal(o) == normal(picked)) {
        return malformed(
            spec,
            1,
            format!(
                "“{}” is not one of the options",
                crate::format::escape_within(picked, 40)
            ),
        );
    }
    let ok = normal(picked) == normal(right);
    let found = if ok {
        Vec::new()
    } else {
        mistakes
            .iter()
            .filter(|(_, m)| normal(m) == normal(picked) && normal(m) != normal(right))
            .map(|(m, _)| *m)
            .collect()
    };
    let found = unique(found);
    PartReport {
        id: spec.part.id,
        answered: true,
        right: ok,
        cells: vec![ok],
        mistakes: found,
        notes: Vec::new(),
        consistent_with_previous: false,
        score: if ok { 1.0 } else { 0.0 },
        max: 1.0,
    }
}

/// Each mistake of `found` once, in the order of [`Mistake::ALL`] (their declared order).
///
/// By filtering rather than sorting: the lists are a few entries long, and no sort is then
/// compiled for them (about 3 kB of the page's WebAssembly each).
fn unique(found: Vec<Mistake>) -> Vec<Mistake> {
    Mistake::ALL
        .into_iter()
        .filter(|m| found.contains(m))
        .collect()
}

/// Whether `a` and `b` hold the same options, ignoring case, surrounding space, order and
/// repeats (a few entries each: compared by looking up, not by sorting).
fn same_set(a: &[String], b: &[String]) -> bool {
    let a: Vec<String> = a.iter().map(|s| normal(s)).collect();
    let b: Vec<String> = b.iter().map(|s| normal(s)).collect();
    a.iter().all(|x| b.contains(x)) && b.iter().all(|x| a.contains(x))
}

fn mark_set(
    spec: &PartSpec,
    right: &[String],
    mistakes: &[(Mistake, Vec<String>)],
    value: Option<&Value>,
) -> PartReport {
    let opts = options(spec);
    let picked: Vec<String> = match value {
        None => return unanswered(spec, opts.len()),
        Some(Value::Set(v)) => v.clone(),
        // `[]` reads as numbers in untagged JSON: the empty set.
        Some(Value::Numbers(v)) if v.is_empty() => Vec::new(),
        Some(Value::Choice(c)) => vec![c.clone()],
        Some(Value::Numbers(_)) => {
            return malformed(spec, opts.len(), "Expected a set of options".into());
        }
    };
    if let Some(bad) = picked
        .iter()
        .find(|p| !opts.iter().any(|o| normal(o) == normal(p)))
    {
        return malformed(
            spec,
            opts.len(),
            format!(
                "“{}” is not one of the options",
                crate::format::escape_within(bad, 40)
            ),
        );
    }
    let has = |set: &[String], o: &str| set.iter().any(|s| normal(s) == normal(o));
    let cells: Vec<bool> = opts
        .iter()
        .map(|o| has(&picked, o) == has(right, o))
        .collect();
    let ok = all(&cells);
    let found = if ok {
        Vec::new()
    } else {
        mistakes
            .iter()
            .filter(|(_, m)| same_set(m, &picked) && !same_set(m, right))
            .map(|(m, _)| *m)
            .collect()
    };
    let found = unique(found);
    PartReport {
        id: spec.part.id,
        answered: true,
        right: ok,
        score: share(&cells),
        cells,
        mistakes: found,
        notes: Vec::new(),
        consistent_with_previous: false,
        max: 1.0,
    }
}
