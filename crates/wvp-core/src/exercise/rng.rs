//! The exercises' seeded generator: SplitMix64, so that a seed gives the same variant anywhere.

/// SplitMix64: small, fast, and the same numbers on every platform (no floats in its state).
#[derive(Debug, Clone)]
pub(super) struct Rng(u64);

impl Rng {
    /// The generator for `seed`, with `salt` mixed in (one per topic).
    pub(super) fn new(seed: u64, salt: u64) -> Self {
        let mut r = Self(seed ^ salt);
        // One step first, so that seeds 0, 1, 2 do not start from nearby states.
        r.next_u64();
        r
    }

    /// The next 64 random bits.
    pub(super) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// An index below `n`; 0 for n = 0.
    pub(super) fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            return 0;
        }
        // usize is at most 64 bits on every target this builds for.
        (self.next_u64() % n as u64) as usize
    }

    /// One of `items`, or the default for an empty list.
    pub(super) fn pick<T: Copy + Default>(&mut self, items: &[T]) -> T {
        let i = self.below(items.len());
        items.get(i).copied().unwrap_or_default()
    }

    /// An integer in lo..=hi, as f64.
    pub(super) fn int(&mut self, lo: i32, hi: i32) -> f64 {
        let span = usize::try_from(i64::from(hi) - i64::from(lo) + 1).unwrap_or(1);
        let k = i32::try_from(self.below(span)).unwrap_or(0);
        f64::from(lo + k)
    }

    /// True with probability 1 / n.
    pub(super) fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }
}
