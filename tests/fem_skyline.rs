//! The skyline LDLᵀ solver against a dense Cholesky on random SPD matrices with random
//! profiles, its storage, and its errors.
#![allow(clippy::needless_range_loop)]

use p2mesh::solver::{Skyline, MAX_ENTRIES, MAX_WORK};

/// SplitMix64, seeded: reproducible test matrices without a dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

/// A random symmetric, strictly diagonally dominant (so SPD) matrix whose column j has its
/// first nonzero exactly at row `first[j]`; returned dense.
fn random_spd(rng: &mut Rng, n: usize) -> (Vec<usize>, Vec<Vec<f64>>) {
    let first: Vec<usize> = (0..n).map(|j| if rng.below(4) == 0 { j } else { rng.below(j + 1) }).collect();
    let mut a = vec![vec![0.0; n]; n];
    for j in 0..n {
        for i in first[j]..j {
            // Some zeros inside the profile, but never at its top.
            let v = if i == first[j] || rng.below(3) != 0 { rng.unit() } else { 0.0 };
            let v = if i == first[j] && v == 0.0 { 0.5 } else { v };
            a[i][j] = v;
            a[j][i] = v;
        }
    }
    for i in 0..n {
        let off: f64 = (0..n).filter(|&j| j != i).map(|j| a[i][j].abs()).sum();
        a[i][i] = off + 0.1 + rng.unit().abs();
    }
    (first, a)
}

/// Dense Cholesky solve, the reference.
fn dense_solve(a: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
    let n = a.len();
    let mut l = vec![vec![0.0; n]; n];
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        l[j][j] = d.sqrt();
        for i in j + 1..n {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / l[j][j];
        }
    }
    let mut y = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            y[i] -= l[i][k] * y[k];
        }
        y[i] /= l[i][i];
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            y[i] -= l[k][i] * y[k];
        }
        y[i] /= l[i][i];
    }
    y
}

#[test]
fn matches_dense_cholesky_on_random_profiles() {
    let mut rng = Rng(20261214);
    for case in 0..60 {
        let n = 1 + rng.below(40);
        let (first, a) = random_spd(&mut rng, n);
        let mut s = Skyline::new(&first).unwrap();
        assert_eq!(s.storage_len(), (0..n).map(|j| j - first[j] + 1).sum::<usize>(), "case {case}");
        // Assemble in a scrambled order, each entry split across two adds, both triangles used.
        for j in 0..n {
            for i in first[j]..=j {
                if a[i][j] != 0.0 {
                    s.add(j, i, 0.25 * a[i][j]).unwrap();
                    s.add(i, j, 0.75 * a[i][j]).unwrap();
                }
            }
        }
        for j in 0..n {
            for i in 0..n {
                assert_eq!(s.get(i, j), if first[i.max(j)] <= i.min(j) { a[i][j] } else { 0.0 });
            }
        }
        let b: Vec<f64> = (0..n).map(|_| rng.unit()).collect();
        let want = dense_solve(&a, &b);
        let mut x = b.clone();
        s.solve(&mut x).unwrap();
        assert!(s.is_factored());
        for i in 0..n {
            assert!(
                (x[i] - want[i]).abs() < 1e-12 * (1.0 + want[i].abs()),
                "case {case} n {n}: x[{i}] {} vs {}",
                x[i],
                want[i]
            );
        }
        // Residual against the original matrix.
        for i in 0..n {
            let r: f64 = (0..n).map(|j| a[i][j] * x[j]).sum::<f64>() - b[i];
            assert!(r.abs() < 1e-12, "case {case}: residual {r}");
        }
        // A second right-hand side reuses the factor.
        let mut y = vec![1.0; n];
        s.solve(&mut y).unwrap();
        let want = dense_solve(&a, &vec![1.0; n]);
        assert!(y.iter().zip(&want).all(|(p, q)| (p - q).abs() < 1e-12 * (1.0 + q.abs())), "case {case}");
    }
}

#[test]
fn a_diagonal_matrix_stores_only_its_diagonal() {
    let mut s = Skyline::new(&[0, 1, 2, 3]).unwrap();
    assert_eq!(s.storage_len(), 4);
    for i in 0..4 {
        s.add(i, i, (i + 1) as f64).unwrap();
    }
    assert!(s.add(0, 1, 1.0).is_err(), "outside the profile");
    let mut b = vec![1.0, 1.0, 3.0, 8.0];
    s.solve(&mut b).unwrap();
    assert_eq!(b, vec![1.0, 0.5, 1.0, 2.0]);
}

#[test]
fn rejects_what_it_cannot_do() {
    assert_eq!(Skyline::new(&[0, 2]).unwrap_err().code(), "INTERNAL");
    // Indefinite: [[1, 2], [2, 1]].
    let mut s = Skyline::new(&[0, 0]).unwrap();
    s.add(0, 0, 1.0).unwrap();
    s.add(0, 1, 2.0).unwrap();
    s.add(1, 1, 1.0).unwrap();
    let mut b = vec![1.0, 1.0];
    assert!(s.solve(&mut b).is_err());
    // A zero matrix has a zero pivot.
    assert!(Skyline::new(&[0]).unwrap().factor().is_err());
    // Right-hand side of the wrong length.
    let mut s = Skyline::new(&[0]).unwrap();
    s.add(0, 0, 2.0).unwrap();
    assert!(s.solve(&mut [1.0, 2.0]).is_err());
    let mut b = [3.0];
    s.solve(&mut b).unwrap();
    assert_eq!(b, [1.5]);
    assert!(s.add(0, 0, 1.0).is_err(), "add after factor");
    // Out of range ids are errors, not panics.
    let mut s = Skyline::new(&[0, 0]).unwrap();
    assert!(s.add(5, 0, 1.0).is_err());
    assert!(s.set(0, 5, 1.0).is_err());
    assert_eq!(s.get(7, 9), 0.0);
    // A full profile of 30 000 columns needs 4.5e8 entries: over the cap, reported, not allocated.
    let e = Skyline::new(&vec![0; 30_000]).unwrap_err();
    assert_eq!(e.code(), "TOO_LARGE");
    assert!(matches!(e, p2mesh::Error::TooLarge { limit, .. } if limit == MAX_ENTRIES));
    // 12 000 full columns fit in memory (7.2e7 entries) but need 2.9e11 multiply-adds: refused.
    let e = Skyline::new(&vec![0; 12_000]).unwrap_err();
    assert!(matches!(e, p2mesh::Error::TooLarge { limit, .. } if limit == MAX_WORK), "{e:?}");
    // Empty is fine.
    let mut s = Skyline::new(&[]).unwrap();
    assert_eq!(s.storage_len(), 0);
    s.solve(&mut []).unwrap();
}
