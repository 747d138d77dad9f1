//! A load-robust A/B comparison for benches run on shared machines.
//!
//! Criterion measures two variants one after the other, so a load that drifts between the two
//! measurements shows up as a difference between them. [`interleaved`] instead runs `rounds`
//! rounds, each timing a batch of the baseline and a batch of the candidate back to back (in
//! alternating order), so both halves of a round see the same load; it prints the median of the
//! per-round ratios candidate / baseline, their quartiles and the ratio of the fastest rounds.

use std::time::Instant;

/// The number of rounds of [`interleaved`].
const ROUNDS: usize = 61;

/// Times `iters` calls of `baseline` and of `candidate` per round, [`ROUNDS`] rounds, and prints
/// `interleaved {name}: {label} median of round ratios …` to stderr, where `label` names the
/// ratio (`untraced/baseline`, `exactdq/nalgebra`).
pub fn interleaved(
    name: &str,
    label: &str,
    iters: u32,
    mut baseline: impl FnMut(),
    mut candidate: impl FnMut(),
) {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        for _ in 0..iters {
            f();
        }
        start.elapsed().as_secs_f64()
    };
    // warm up
    time(&mut baseline);
    time(&mut candidate);
    let mut ratios = Vec::with_capacity(ROUNDS);
    let (mut tb, mut tc) = (Vec::new(), Vec::new());
    for round in 0..ROUNDS {
        let (b, c) = if round % 2 == 0 {
            let b = time(&mut baseline);
            (b, time(&mut candidate))
        } else {
            let c = time(&mut candidate);
            (time(&mut baseline), c)
        };
        ratios.push(c / b);
        tb.push(b);
        tc.push(c);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (q1, q3) = {
        let mut r = ratios.clone();
        r.sort_by(f64::total_cmp);
        (r[r.len() / 4], r[3 * r.len() / 4])
    };
    let per = |t: f64| t / f64::from(iters) * 1e9;
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let (fastest_b, fastest_c) = (min(&tb), min(&tc));
    eprintln!(
        "interleaved {name}: {label} median of round ratios {:.4} (quartiles {q1:.4}..{q3:.4}), ratio of the fastest rounds {:.4}; per call: baseline {:.1} ns (fastest {:.1}), candidate {:.1} ns (fastest {:.1})",
        median(&mut ratios),
        fastest_c / fastest_b,
        per(median(&mut tb)),
        per(fastest_b),
        per(median(&mut tc)),
        per(fastest_c),
    );
}
