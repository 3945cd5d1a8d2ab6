//! The crate's shared sorts. Each call of the standard sort with another element type or
//! comparison closure is a separate copy of its code in the wasm file (3–8 KB each), so the sorts
//! off the hot paths go through one instantiation: [`sort_keyed`] on `(u64 key, u32 id)` pairs.
//! Keys are packed so that integer order is the wanted order ([`f64_key`], [`i64_key`],
//! [`i32_key`], two `u32` in one `u64`); [`sort_by_u64_key`] sorts any vector stably by such a
//! key. Plain `u32` slices keep `sort_unstable` (one more shared instantiation, used in hot loops).

/// Sorts `(key, id)` pairs ascending by key, then id: the one instantiation of the standard
/// unstable sort behind every helper here (equal pairs are identical, so the order is unique).
#[inline(never)]
pub(crate) fn sort_keyed(pairs: &mut [(u64, u32)]) {
    pairs.sort_unstable();
}

/// A key whose unsigned order is `f64::total_cmp`'s (−NaN < −∞ < … < −0 < +0 < … < +∞ < NaN).
pub(crate) fn f64_key(x: f64) -> u64 {
    let bits = x.to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | 1 << 63
    }
}

/// The inverse of [`f64_key`] (the same bits back).
pub(crate) fn f64_from_key(key: u64) -> f64 {
    f64::from_bits(if key >> 63 == 1 { key & !(1 << 63) } else { !key })
}

/// A key whose unsigned order is the signed order of `x`.
pub(crate) fn i64_key(x: i64) -> u64 {
    (x as u64) ^ 1 << 63
}

/// A key whose unsigned order is the signed order of `x`.
pub(crate) fn i32_key(x: i32) -> u32 {
    (x as u32) ^ 1 << 31
}

/// `(a, b)` as one key ordered like the pair.
pub(crate) fn pair_key(a: u32, b: u32) -> u64 {
    (a as u64) << 32 | b as u64
}

/// Sorts `xs` stably by `key` (ties keep their order). At most `u32::MAX` items, like every id
/// in the crate.
pub(crate) fn sort_by_u64_key<T>(xs: &mut [T], key: impl Fn(&T) -> u64) {
    assert!(xs.len() < u32::MAX as usize, "sort_by_u64_key: more than u32::MAX items");
    let mut pairs: Vec<(u64, u32)> = xs.iter().enumerate().map(|(i, x)| (key(x), i as u32)).collect();
    sort_keyed(&mut pairs);
    let mut from: Vec<u32> = pairs.into_iter().map(|(_, i)| i).collect();
    permute(xs, &mut from);
}

/// Sorts `(u32, u32, u32)` triples ascending.
pub(crate) fn sort_u32_triples(xs: &mut [(u32, u32, u32)]) {
    let mut pairs: Vec<(u64, u32)> = xs.iter().map(|&(a, b, c)| (pair_key(a, b), c)).collect();
    sort_keyed(&mut pairs);
    for (x, (ab, c)) in xs.iter_mut().zip(pairs) {
        *x = ((ab >> 32) as u32, ab as u32, c);
    }
}

/// Sorts `f64` values by `f64::total_cmp`.
pub(crate) fn sort_f64(xs: &mut [f64]) {
    let mut pairs: Vec<(u64, u32)> = xs.iter().map(|&x| (f64_key(x), 0)).collect();
    sort_keyed(&mut pairs);
    for (x, (k, _)) in xs.iter_mut().zip(pairs) {
        *x = f64_from_key(k);
    }
}

/// Ids `0..n` ordered by `key(id)`, ties by id (a stable argsort).
pub(crate) fn order_by_key(n: u32, key: impl Fn(u32) -> u64) -> Vec<u32> {
    let mut pairs: Vec<(u64, u32)> = (0..n).map(|i| (key(i), i)).collect();
    sort_keyed(&mut pairs);
    pairs.into_iter().map(|(_, i)| i).collect()
}

/// `ids` ordered by `key(id)`, which must be below `buckets`, ties in their given order (a stable
/// counting sort), and where each key's run starts (`buckets + 1` offsets, the last the length).
/// (Only the renderer uses it.)
#[cfg_attr(not(feature = "render"), allow(dead_code))]
pub(crate) fn counting_sort(ids: &[u32], buckets: usize, key: impl Fn(u32) -> usize) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; buckets + 1];
    for &i in ids {
        start[key(i) + 1] += 1;
    }
    for b in 1..start.len() {
        start[b] += start[b - 1];
    }
    let mut next = start.clone();
    let mut sorted = vec![0u32; ids.len()];
    for &i in ids {
        let k = key(i);
        sorted[next[k] as usize] = i;
        next[k] += 1;
    }
    (sorted, start)
}

/// Sorts ids by `rank(id)`, which must differ for different ids (then the order is unique, and
/// the same as any other sort's). Short slices by insertion, as the standard sort does them;
/// longer ones through [`sort_keyed`].
pub(crate) fn sort_by_rank(xs: &mut [u32], rank: impl Fn(u32) -> u64) {
    if xs.len() <= 20 {
        for i in 1..xs.len() {
            let (v, r) = (xs[i], rank(xs[i]));
            let mut j = i;
            while j > 0 && rank(xs[j - 1]) > r {
                xs[j] = xs[j - 1];
                j -= 1;
            }
            xs[j] = v;
        }
        return;
    }
    let mut pairs: Vec<(u64, u32)> = xs.iter().map(|&v| (rank(v), v)).collect();
    sort_keyed(&mut pairs);
    for (x, (_, v)) in xs.iter_mut().zip(pairs) {
        *x = v;
    }
}

/// Rearranges `xs` so that the new `xs[p]` is the old `xs[from[p]]` (`from` a permutation of
/// `0..xs.len()`, used up as the marks of the cycles done), by swaps along each cycle.
fn permute<T>(xs: &mut [T], from: &mut [u32]) {
    const DONE: u32 = u32::MAX;
    for start in 0..from.len() {
        let mut p = start;
        while from[p] != DONE {
            let q = from[p] as usize;
            from[p] = DONE;
            if q == start {
                break;
            }
            xs.swap(p, q);
            p = q;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (the tests need no crate).
    fn lcg(seed: &mut u64) -> u64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        *seed >> 33
    }

    #[test]
    fn counting_sort_is_the_stable_sort_and_gives_the_runs() {
        let mut seed = 7;
        let buckets = 13;
        let keys: Vec<usize> = (0..500).map(|_| (lcg(&mut seed) % buckets as u64) as usize).collect();
        // A subset of the ids, in a scrambled given order: ties must keep that order.
        let ids: Vec<u32> = (0..500u32).rev().filter(|i| i % 3 != 0).collect();
        let (sorted, start) = counting_sort(&ids, buckets, |i| keys[i as usize]);
        let mut expected = ids.clone();
        expected.sort_by_key(|&i| keys[i as usize]);
        assert_eq!(sorted, expected);
        assert_eq!(start.len(), buckets + 1);
        assert_eq!(start[buckets] as usize, ids.len());
        for b in 0..buckets {
            let run = &sorted[start[b] as usize..start[b + 1] as usize];
            assert!(run.iter().all(|&i| keys[i as usize] == b), "run {b}");
        }
    }

    #[test]
    fn f64_key_orders_like_total_cmp_and_inverts() {
        let xs = [
            f64::NEG_INFINITY,
            -1e300,
            -1.5,
            -f64::MIN_POSITIVE,
            -0.0,
            0.0,
            5e-324,
            1.0,
            1.0 + f64::EPSILON,
            f64::INFINITY,
            f64::NAN,
            -f64::NAN,
        ];
        for &a in &xs {
            assert_eq!(f64_from_key(f64_key(a)).to_bits(), a.to_bits());
            for &b in &xs {
                assert_eq!(f64_key(a).cmp(&f64_key(b)), a.total_cmp(&b), "{a} vs {b}");
            }
        }
    }

    #[test]
    fn integer_keys_order_like_the_signed_values() {
        let xs = [i64::MIN, -7, -1, 0, 1, 42, i64::MAX];
        for &a in &xs {
            for &b in &xs {
                assert_eq!(i64_key(a).cmp(&i64_key(b)), a.cmp(&b));
                let (a, b) = (a.clamp(i32::MIN as i64, i32::MAX as i64) as i32, b.clamp(-9, 9) as i32);
                assert_eq!(i32_key(a).cmp(&i32_key(b)), a.cmp(&b));
            }
        }
        assert_eq!(pair_key(1, 0).cmp(&pair_key(0, u32::MAX)), (1, 0).cmp(&(0, u32::MAX)));
    }

    #[test]
    fn helpers_agree_with_the_standard_sorts() {
        let mut seed = 7;
        for n in [0usize, 1, 2, 3, 17, 100, 1000] {
            // Few distinct keys, so that stability is tested.
            let items: Vec<(u32, u64)> = (0..n).map(|i| ((lcg(&mut seed) % 5) as u32, i as u64)).collect();
            let mut ours = items.clone();
            sort_by_u64_key(&mut ours, |x| x.0 as u64);
            let mut std = items.clone();
            std.sort_by_key(|x| x.0);
            assert_eq!(ours, std);

            let triples: Vec<(u32, u32, u32)> = (0..n)
                .map(|_| ((lcg(&mut seed) % 3) as u32, lcg(&mut seed) as u32 % 4, lcg(&mut seed) as u32))
                .collect();
            let (mut ours, mut std) = (triples.clone(), triples);
            sort_u32_triples(&mut ours);
            std.sort_unstable();
            assert_eq!(ours, std);

            let floats: Vec<f64> = (0..n).map(|_| (lcg(&mut seed) % 9) as f64 - 4.0).collect();
            let (mut ours, mut std) = (floats.clone(), floats.clone());
            sort_f64(&mut ours);
            std.sort_by(f64::total_cmp);
            assert_eq!(
                ours.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                std.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );

            let order = order_by_key(n as u32, |i| f64_key(floats[i as usize]));
            let mut expected: Vec<u32> = (0..n as u32).collect();
            expected.sort_by(|&a, &b| floats[a as usize].total_cmp(&floats[b as usize]).then(a.cmp(&b)));
            assert_eq!(order, expected);
        }
    }

    #[test]
    fn sort_by_rank_agrees_with_the_standard_sort_short_and_long() {
        let mut seed = 11;
        for n in [0usize, 1, 2, 5, 20, 21, 300] {
            let ranks: Vec<u64> = (0..n as u64).map(|v| (lcg(&mut seed) % 7) << 32 | v).collect();
            let mut ids: Vec<u32> = (0..n as u32).rev().collect();
            let mut expected = ids.clone();
            sort_by_rank(&mut ids, |v| ranks[v as usize]);
            expected.sort_unstable_by_key(|&v| ranks[v as usize]);
            assert_eq!(ids, expected);
        }
    }

    #[test]
    fn permute_follows_every_cycle() {
        let mut xs = ['a', 'b', 'c', 'd', 'e', 'f'];
        let mut from = [2, 0, 1, 3, 5, 4];
        permute(&mut xs, &mut from);
        assert_eq!(xs, ['c', 'a', 'b', 'd', 'f', 'e']);
    }
}
