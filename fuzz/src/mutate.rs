//! A small seeded mutator for the stable runner: no coverage feedback, but
//! the same inputs for the same seed on every machine, so a CI failure
//! replays exactly. Each input is a corpus file with one to four edits of
//! the kinds libFuzzer's own mutator makes on text and binary formats:
//! flipped bits, interesting bytes, inserted and erased runs, copied runs,
//! spliced corpus files, dictionary tokens, and numbers swapped for numbers
//! at the edges of their type.

use alloc::vec::Vec;

/// SplitMix64: tiny, fast, and fully determined by its seed.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number below `n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next_u64() % n as u64) as usize
        }
    }
}

/// Bytes that break parsers more often than others.
const INTERESTING: &[u8] = b"\0\x01\x7f\x80\xff\n\r\t \"'-+.,:;#[]{}eE09";

/// Builds inputs from a corpus.
#[derive(Debug)]
pub struct Mutator<'a> {
    corpus: &'a [Vec<u8>],
    tokens: Vec<&'a str>,
    max_len: usize,
    rng: Rng,
}

impl<'a> Mutator<'a> {
    /// A mutator over `corpus` (which may be empty), splicing `tokens`,
    /// building inputs of at most `max_len` bytes.
    pub fn new(corpus: &'a [Vec<u8>], tokens: Vec<&'a str>, max_len: usize, seed: u64) -> Self {
        Self {
            corpus,
            tokens,
            max_len,
            rng: Rng::new(seed),
        }
    }

    /// The next input: a corpus file with one to four edits.
    pub fn next_input(&mut self) -> Vec<u8> {
        let mut data = self.pick();
        for _ in 0..=self.rng.below(4) {
            self.edit(&mut data);
        }
        data.truncate(self.max_len);
        data
    }

    fn pick(&mut self) -> Vec<u8> {
        let i = self.rng.below(self.corpus.len());
        self.corpus.get(i).cloned().unwrap_or_default()
    }

    fn edit(&mut self, data: &mut Vec<u8>) {
        let at = self.rng.below(data.len() + 1);
        match self.rng.below(8) {
            0 if at < data.len() => data[at] ^= 1 << self.rng.below(8),
            1 if at < data.len() => data[at] = INTERESTING[self.rng.below(INTERESTING.len())],
            2 => {
                let run: Vec<u8> = (0..=self.rng.below(8)).map(|_| self.rng.next_u64() as u8).collect();
                data.splice(at..at, run);
            }
            3 => {
                let end = (at + 1 + self.rng.below(16)).min(data.len());
                data.drain(at.min(end)..end);
            }
            4 if !data.is_empty() => {
                // Copy a run elsewhere: repeated structure (rows, lines, chunks).
                let from = self.rng.below(data.len());
                let end = (from + 1 + self.rng.below(64)).min(data.len());
                let run = data[from..end].to_vec();
                data.splice(at..at, run);
            }
            5 => {
                // Splice: the head of this input, the tail of another.
                let other = self.pick();
                let cut = self.rng.below(other.len() + 1);
                data.truncate(at);
                data.extend_from_slice(&other[cut..]);
            }
            6 => self.swap_number(data),
            _ => {
                let token = self.tokens[self.rng.below(self.tokens.len())];
                data.splice(at..at, token.bytes());
            }
        }
    }

    /// Replaces one run of digits (with its sign, point and exponent) by a
    /// dictionary token.
    fn swap_number(&mut self, data: &mut Vec<u8>) {
        // A number starts at a digit that does not continue a token (not
        // after a digit, letter, '.', '+' or '-': "123.5e7" is one number).
        let in_token = |b: u8| b.is_ascii_alphanumeric() || b".+-".contains(&b);
        let starts: Vec<usize> = (0..data.len())
            .filter(|&i| data[i].is_ascii_digit() && (i == 0 || !in_token(data[i - 1])))
            .collect();
        if starts.is_empty() {
            return;
        }
        let start = starts[self.rng.below(starts.len())];
        let end = (start..data.len()).find(|&i| !in_token(data[i])).unwrap_or(data.len());
        let token = self.tokens[self.rng.below(self.tokens.len())];
        data.splice(start..end, token.bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_inputs_and_another_seed_others() {
        let corpus = alloc::vec![b"width 4\nheight 2\n".to_vec(), b"version 1\n".to_vec()];
        let run = |seed| {
            let mut m = Mutator::new(&corpus, alloc::vec!["1e308", "\n"], 64, seed);
            (0..200).map(|_| m.next_input()).collect::<Vec<_>>()
        };
        assert_eq!(run(7), run(7));
        assert_ne!(run(7), run(8));
        assert!(run(7).iter().all(|i| i.len() <= 64), "max_len holds");
    }

    #[test]
    fn numbers_are_swapped_whole() {
        let corpus = alloc::vec![b"a 123.5e7 b".to_vec()];
        let mut m = Mutator::new(&corpus, alloc::vec!["X"], 64, 1);
        let mut data = corpus[0].clone();
        m.swap_number(&mut data);
        assert_eq!(data, b"a X b");
    }

    #[test]
    fn an_empty_corpus_still_gives_inputs() {
        let mut m = Mutator::new(&[], alloc::vec!["tok"], 8, 3);
        assert!((0..50).all(|_| m.next_input().len() <= 8));
    }
}
