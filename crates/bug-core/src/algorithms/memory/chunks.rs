//! The storage under [`super::PointMemory`]: points in one sorted sequence,
//! cut into chunks of at most [`CHUNK`] points.
//!
//! One vector would hold them in the least memory, but growing it takes a
//! block of its new size while the old one is still held, and in a
//! microcontroller's heap (a linked-list allocator, 80 KiB) those blocks
//! of 20 KiB and more fail between the cycle's smaller buffers. Chunks of
//! 1 KiB grow and split without ever asking for more.

use alloc::vec::Vec;

use crate::geom::Point;

/// Most points a chunk holds (a kibibyte of them); a full chunk is split in
/// two before it takes another.
const CHUNK: usize = 64;
/// Points a chunk's room grows by: a few at a time, so a chunk holds little
/// room it does not use (doubling would leave a quarter of it empty on
/// average) and each growth copies at most a kibibyte.
const GROW: usize = 8;

/// A position in the sequence: chunk, then index in it. The end is
/// (number of chunks, 0); every other position has `index` below its
/// chunk's length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Cursor {
    chunk: usize,
    index: usize,
}

/// Points sorted by a key of type `K` their owner computes (the cell), in
/// chunks.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Chunks<K> {
    /// Non-empty chunks, each sorted and before the next.
    chunks: Vec<Vec<Point>>,
    /// The key of each chunk's last point: the search for a chunk compares
    /// these, and computes keys only inside the chunk it lands in.
    lasts: Vec<K>,
    /// Points over all chunks.
    len: usize,
}

impl<K> Default for Chunks<K> {
    fn default() -> Self {
        Self {
            chunks: Vec::new(),
            lasts: Vec::new(),
            len: 0,
        }
    }
}

impl<K: Copy + Ord> Chunks<K> {
    /// The point at `at`, `None` at the end.
    pub(super) fn get(&self, at: Cursor) -> Option<Point> {
        self.chunks.get(at.chunk)?.get(at.index).copied()
    }

    /// The position after `at` (which is not the end).
    pub(super) fn next(&self, at: Cursor) -> Cursor {
        if at.index + 1 < self.chunks[at.chunk].len() {
            Cursor {
                index: at.index + 1,
                ..at
            }
        } else {
            Cursor {
                chunk: at.chunk + 1,
                index: 0,
            }
        }
    }

    /// The end position.
    pub(super) fn end(&self) -> Cursor {
        Cursor {
            chunk: self.chunks.len(),
            index: 0,
        }
    }

    /// The first position whose key is not below `key`; `before(q)` says
    /// whether point `q`'s key is below it.
    pub(super) fn partition_point(&self, key: K, before: impl Fn(Point) -> bool) -> Cursor {
        let chunk = self.lasts.partition_point(|&last| last < key);
        match self.chunks.get(chunk) {
            Some(c) => Cursor {
                chunk,
                index: c.partition_point(|&q| before(q)),
            },
            None => self.end(),
        }
    }

    /// Inserts `p`, whose key is `key`, at `at`, before the point there (at
    /// the end when `at` is the end); splits a full chunk first, with
    /// `key_of` for the key of the first half's new last point.
    pub(super) fn insert(&mut self, at: Cursor, p: Point, key: K, key_of: impl Fn(Point) -> K) {
        let Cursor { mut chunk, mut index } = at;
        if chunk == self.chunks.len() {
            // The end: after the last chunk's last point.
            match self.chunks.last() {
                Some(last) => (chunk, index) = (chunk - 1, last.len()),
                None => {
                    self.chunks.push(Vec::new());
                    self.lasts.push(key);
                }
            }
        }
        if self.chunks[chunk].len() == CHUNK {
            let head = &mut self.chunks[chunk];
            let tail = head.split_off(CHUNK / 2);
            head.shrink_to_fit();
            let head_last = key_of(head[CHUNK / 2 - 1]);
            self.chunks.insert(chunk + 1, tail);
            self.lasts.insert(chunk, head_last);
            if index > CHUNK / 2 {
                (chunk, index) = (chunk + 1, index - CHUNK / 2);
            }
        }
        let c = &mut self.chunks[chunk];
        if c.len() == c.capacity() {
            c.reserve_exact(GROW);
        }
        c.insert(index, p);
        if index + 1 == c.len() {
            self.lasts[chunk] = key;
        }
        self.len += 1;
    }

    /// Keeps the points for which `keep` holds, in order; drops the chunks
    /// left empty and gives back a chunk's unused room once it passes two
    /// growths; `key_of` gives the keys of the chunks' new last points.
    pub(super) fn retain(&mut self, mut keep: impl FnMut(Point) -> bool, key_of: impl Fn(Point) -> K) {
        self.chunks.retain_mut(|c| {
            c.retain(|&q| keep(q));
            if c.capacity() - c.len() > 2 * GROW {
                c.shrink_to_fit();
            }
            !c.is_empty()
        });
        self.lasts.clear();
        self.lasts
            .extend(self.chunks.iter().filter_map(|c| c.last().map(|&q| key_of(q))));
        self.len = self.chunks.iter().map(Vec::len).sum();
    }

    /// Every point, in order.
    pub(super) fn iter(&self) -> impl Iterator<Item = Point> + '_ {
        self.chunks.iter().flatten().copied()
    }

    /// The number of points.
    pub(super) fn len(&self) -> usize {
        self.len
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tests' key: x, which they keep integral.
    fn x(p: Point) -> i64 {
        p.x as i64
    }

    /// Inserts `p` where its key belongs.
    fn put(c: &mut Chunks<i64>, p: Point) {
        let at = c.partition_point(x(p), |q| x(q) < x(p));
        c.insert(at, p, x(p), x);
    }

    /// The cached last keys are the chunks' last points' keys.
    fn lasts_hold(c: &Chunks<i64>) -> bool {
        c.lasts.len() == c.chunks.len()
            && c.chunks
                .iter()
                .zip(&c.lasts)
                .all(|(k, &l)| k.last().map(|&q| x(q)) == Some(l))
    }

    /// Points 0, 1, 2, … on the x axis, kept in x order.
    fn line(n: usize) -> Chunks<i64> {
        let mut c = Chunks::default();
        for i in 0..n {
            put(&mut c, Point::new(i as f64, 0.0));
        }
        c
    }

    #[test]
    fn inserts_in_any_order_keep_one_sorted_sequence_in_chunks_of_at_most_64() {
        let mut c = Chunks::default();
        // 1000 distinct x in a scrambled order (7 is coprime to 1000).
        for i in 0..1000u32 {
            put(&mut c, Point::new(f64::from(i * 7 % 1000), 0.0));
        }
        assert!(lasts_hold(&c));
        let xs: Vec<f64> = c.iter().map(|p| p.x).collect();
        assert_eq!(xs, (0..1000).map(f64::from).collect::<Vec<_>>());
        assert_eq!(c.len(), 1000);
        assert!(
            c.chunks
                .iter()
                .all(|k| !k.is_empty() && k.len() <= CHUNK && k.capacity() <= CHUNK)
        );
    }

    #[test]
    fn cursors_walk_every_point_across_chunk_borders() {
        let c = line(200);
        let mut at = c.partition_point(61, |q| x(q) < 61);
        let mut seen = Vec::new();
        while let Some(p) = c.get(at) {
            seen.push(p.x);
            at = c.next(at);
        }
        assert_eq!(seen, (61..200).map(f64::from).collect::<Vec<_>>());
        assert_eq!(at, c.end());
        assert_eq!(c.partition_point(200, |q| x(q) < 200), c.end());
    }

    #[test]
    fn retain_drops_empty_chunks_and_keeps_the_order() {
        let mut c = line(300);
        c.retain(|p| p.x < 10.0 || p.x >= 250.0, x);
        assert!(lasts_hold(&c));
        let xs: Vec<f64> = c.iter().map(|p| p.x).collect();
        let want: Vec<f64> = (0..10).chain(250..300).map(f64::from).collect();
        assert_eq!(xs, want);
        assert_eq!(c.len(), 60);
        assert!(c.chunks.iter().all(|k| !k.is_empty()));
        c.retain(|_| false, x);
        assert_eq!((c.len(), c.chunks.len()), (0, 0));
    }
}
