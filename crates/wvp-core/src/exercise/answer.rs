//! The student's answer and the key: values by part id, and the worked solution.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// One part's value. Untagged in JSON: `[0.5, 1]` (numbers; matrices row by row, quaternions
/// a, b, c, d), `"yaw and roll"` (a choice), `["left", "far"]` (a set; `[]` is the empty set,
/// read as no numbers, which marking takes for it).
///
/// Read as serde's `untagged` would read it (numbers, else a choice, else a set), by a visitor
/// of its own: `untagged` buffers every value in serde's private `Content` first, code that the
/// page would hold only for this.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// Numbers, row by row.
    Numbers(Vec<f64>),
    /// One option of a choice.
    Choice(String),
    /// Options of a set.
    Set(Vec<String>),
}

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ValueVisitor)
    }
}

/// An element of a list: a number or a text.
enum Item {
    Number(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for Item {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ItemVisitor)
    }
}

/// serde's message for a value that fits no variant, as `untagged` words it.
const NO_VARIANT: &str = "data did not match any variant of untagged enum Value";

struct ValueVisitor;

impl<'de> serde::de::Visitor<'de> for ValueVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("numbers, a choice or a set of options")
    }

    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Value, E> {
        Ok(Value::Choice(v.to_owned()))
    }

    fn visit_string<E: serde::de::Error>(self, v: String) -> Result<Value, E> {
        Ok(Value::Choice(v))
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut numbers = Vec::new();
        let mut texts = Vec::new();
        while let Some(item) = seq.next_element::<Item>()? {
            match item {
                Item::Number(x) => numbers.push(x),
                Item::Text(t) => texts.push(t),
            }
        }
        match (numbers.is_empty(), texts.is_empty()) {
            (_, true) => Ok(Value::Numbers(numbers)),
            (true, false) => Ok(Value::Set(texts)),
            (false, false) => Err(serde::de::Error::custom(NO_VARIANT)),
        }
    }

    fn visit_bool<E: serde::de::Error>(self, _: bool) -> Result<Value, E> {
        Err(E::custom(NO_VARIANT))
    }

    fn visit_i64<E: serde::de::Error>(self, _: i64) -> Result<Value, E> {
        Err(E::custom(NO_VARIANT))
    }

    fn visit_u64<E: serde::de::Error>(self, _: u64) -> Result<Value, E> {
        Err(E::custom(NO_VARIANT))
    }

    fn visit_f64<E: serde::de::Error>(self, _: f64) -> Result<Value, E> {
        Err(E::custom(NO_VARIANT))
    }

    fn visit_unit<E: serde::de::Error>(self) -> Result<Value, E> {
        Err(E::custom(NO_VARIANT))
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, _: A) -> Result<Value, A::Error> {
        Err(serde::de::Error::custom(NO_VARIANT))
    }
}

struct ItemVisitor;

impl<'de> serde::de::Visitor<'de> for ItemVisitor {
    type Value = Item;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a number or a text")
    }

    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Item, E> {
        #[allow(clippy::cast_precision_loss)] // as serde reads an integer into an f64
        Ok(Item::Number(v as f64))
    }

    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Item, E> {
        #[allow(clippy::cast_precision_loss)] // as serde reads an integer into an f64
        Ok(Item::Number(v as f64))
    }

    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Item, E> {
        Ok(Item::Number(v))
    }

    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Item, E> {
        Ok(Item::Text(v.to_owned()))
    }

    fn visit_string<E: serde::de::Error>(self, v: String) -> Result<Item, E> {
        Ok(Item::Text(v))
    }
}

/// A student's answer: part id → value. Parts left out are unanswered.
pub type Answer = BTreeMap<String, Value>;

/// The key of a variant: the right value of every part, and the solution step by step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Part id → the right value, at full precision (computed from the rounded givens).
    pub values: BTreeMap<String, Value>,
    /// Every step of the solution, with its numbers.
    pub solution: Vec<SolutionStep>,
}

impl Key {
    /// The key's values as an answer, which [`super::check`] marks with full score.
    #[must_use]
    pub fn answer(&self) -> Answer {
        self.values.clone()
    }
}

/// One step of a worked solution.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolutionStep {
    /// What the step computes: "Ry(120°)".
    pub title: String,
    /// How, with the numbers (matrix rows on lines of their own).
    pub text: String,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What serde's `untagged` reads, the reference for [`Value`]'s own visitor.
    #[derive(Debug, Deserialize)]
    #[serde(untagged)]
    enum Untagged {
        Numbers(Vec<f64>),
        Choice(String),
        Set(Vec<String>),
    }

    impl From<Untagged> for Value {
        fn from(u: Untagged) -> Self {
            match u {
                Untagged::Numbers(v) => Self::Numbers(v),
                Untagged::Choice(c) => Self::Choice(c),
                Untagged::Set(s) => Self::Set(s),
            }
        }
    }

    #[test]
    fn values_read_as_untagged_reads_them() {
        for text in [
            "[0.5, 1, -2e-3, 18446744073709551615]",
            "[]",
            "\"yaw and roll\"",
            "\"\"",
            "[\"left\", \"far\"]",
            "[\"0,87\", \"-0.5\"]",
            "[0.5, \"far\"]",
            "[null]",
            "null",
            "true",
            "1.5",
            "{\"a\": 1}",
            "[[1, 2]]",
            "[true]",
        ] {
            let ours = serde_json::from_str::<Value>(text).ok();
            let reference = serde_json::from_str::<Untagged>(text).ok().map(Value::from);
            assert_eq!(ours, reference, "{text}");
        }
        let e = serde_json::from_str::<Value>("[0.5, \"far\"]").unwrap_err();
        assert!(e.to_string().starts_with(NO_VARIANT), "{e}");
    }
}
