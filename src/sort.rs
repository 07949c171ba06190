//! One stable sort for the whole crate, compiled once.
//!
//! `slice::sort_by` is generic over the element type and the comparator, so
//! every call site gets its own copy of std's driftsort: 5-8 KB of
//! WebAssembly each, 56 KB raw for the crate's sorts
//! (docs/benchmarks/2026-12-18.md, ".wasm size, round two"). None of them is
//! on the hot path (the longest sorts a few thousand Monte Carlo speeds or
//! deck nodes), so here the work is done once, on an index permutation
//! through a `dyn` comparator: a bottom-up merge sort, O(n log n). It is
//! stable, so for a comparator that is a total preorder (every caller's is:
//! `f64::total_cmp`, then ties broken by name or index) the order is exactly
//! the one `sort_by` gives.

use std::cmp::Ordering;

/// The permutation that sorts `n` items stably: `cmp(i, j)` compares items
/// `i` and `j`; item `order[0]` comes first. Equal items keep their order.
pub fn stable_order(n: usize, cmp: &mut dyn FnMut(usize, usize) -> Ordering) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    let mut merged = vec![0; n];
    let mut width = 1;
    while width < n {
        let mut start = 0;
        while start < n {
            let mid = (start + width).min(n);
            let end = (start + 2 * width).min(n);
            let (mut i, mut j) = (start, mid);
            for slot in &mut merged[start..end] {
                // the right run's item goes first only if strictly smaller
                let take_right = j < end && (i == mid || cmp(order[j], order[i]) == Ordering::Less);
                if take_right {
                    *slot = order[j];
                    j += 1;
                } else {
                    *slot = order[i];
                    i += 1;
                }
            }
            start = end;
        }
        std::mem::swap(&mut order, &mut merged);
        width *= 2;
    }
    order
}

/// `v.sort_by(cmp)`: the same order (stable), through [`stable_order`].
pub fn sort_by<T>(v: &mut Vec<T>, mut cmp: impl FnMut(&T, &T) -> Ordering) {
    let order = stable_order(v.len(), &mut |i, j| cmp(&v[i], &v[j]));
    let mut items: Vec<Option<T>> = v.drain(..).map(Some).collect();
    v.extend(order.into_iter().filter_map(|i| items[i].take()));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against std's stable sort, on keys with many ties (the index tells
    /// equal keys apart, so a lost stability would show).
    #[test]
    fn same_order_as_std_stable_sort() {
        let mut state = 12345u64;
        for n in [0, 1, 2, 3, 5, 8, 13, 64, 100, 257, 1000] {
            let mut v: Vec<(u64, usize)> = (0..n)
                .map(|i| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    ((state >> 33) % 7, i)
                })
                .collect();
            let mut expected = v.clone();
            expected.sort_by_key(|a| a.0);
            sort_by(&mut v, |a, b| a.0.cmp(&b.0));
            assert_eq!(v, expected, "n = {n}");
        }
    }

    #[test]
    fn floats_by_total_cmp() {
        let mut v = vec![3.0, -0.0, 0.0, f64::INFINITY, -1.5, 2.0, -0.0, 1e-300];
        let mut expected = v.clone();
        expected.sort_by(f64::total_cmp);
        sort_by(&mut v, f64::total_cmp);
        assert_eq!(
            v.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            expected.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }
}
