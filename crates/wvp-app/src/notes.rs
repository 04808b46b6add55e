//! The seed notes, made when first shown: each topic's notes (with their evidence, which the
//! core computes) when a panel first shows that topic, all of them when the notes tab opens. The
//! first frame shows one topic, so it computes one note, not every note's evidence.

use std::cell::OnceCell;

use wvp_core::notes::{self, SeedNote, Topic};

/// The notes, each topic's made on first use.
#[derive(Default)]
pub struct Notes {
    topics: [OnceCell<Vec<SeedNote>>; 9],
    all: OnceCell<Vec<SeedNote>>,
}

impl Notes {
    /// The notes about `topic`, in the order of the slides.
    pub fn about(&self, topic: Topic) -> &[SeedNote] {
        self.topics[slot(topic)].get_or_init(|| notes::about(topic))
    }

    /// Every note, in the order of the slides.
    pub fn all(&self) -> &[SeedNote] {
        self.all.get_or_init(notes::all)
    }
}

/// Where a topic's notes are kept (a match, so that a new topic cannot be forgotten).
fn slot(topic: Topic) -> usize {
    match topic {
        Topic::Algebra => 0,
        Topic::QuaternionMatrix => 1,
        Topic::Euler => 2,
        Topic::Glm => 3,
        Topic::WorldMatrix => 4,
        Topic::Projection => 5,
        Topic::Wvp => 6,
        Topic::Pixels => 7,
        Topic::Screen => 8,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_topic_gets_its_notes_and_only_those_are_made() {
        let n = Notes::default();
        let world = n.about(Topic::WorldMatrix);
        assert!(!world.is_empty());
        assert!(world.iter().all(|x| x.topic == Topic::WorldMatrix));
        assert!(n.topics[slot(Topic::Pixels)].get().is_none());
        assert!(n.all.get().is_none());
        assert_eq!(n.all().len(), notes::all().len());
    }
}
