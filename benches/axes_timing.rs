//! Times bangbang's many-axes solve on the inputs `bench/axes_vs_ruckig.py` writes (one
//! problem a line: per axis x0, x_target, v_max, a_max, j_max, space-separated), for
//! that script to set beside Ruckig's on the same inputs. Prints one JSON object: the
//! mean over all inputs of one pass, and each input's least of 5 solves (its worst, and
//! the 99th percentile), in nanoseconds.
//!
//! `cargo bench --bench axes_timing -- FILE SYNC` (SYNC: time, phase or none).

use bangbang::control::axes::{AxisInput, Problem, Synchronization, solve};
use std::hint::black_box;
use std::time::Instant;

fn read(path: &str) -> Vec<Vec<AxisInput>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|error| panic!("{path}: {error}"));
    text.lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| {
            let numbers: Vec<f64> = line
                .split_whitespace()
                .map(|n| n.parse().expect("a number"))
                .collect();
            numbers
                .chunks(5)
                .map(|c| AxisInput {
                    x0: c[0],
                    x_target: c[1],
                    v_max: Some(c[2]),
                    a_max: Some(c[3]),
                    j_max: Some(c[4]),
                    ..AxisInput::default()
                })
                .collect()
        })
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().filter(|a| a != "--bench").collect();
    let (Some(path), Some(sync)) = (args.get(1), args.get(2)) else {
        eprintln!("usage: cargo bench --bench axes_timing -- FILE time|phase|none");
        return;
    };
    let sync = match sync.as_str() {
        "phase" => Synchronization::Phase,
        "none" => Synchronization::None,
        _ => Synchronization::Time,
    };
    let problems: Vec<Problem> = read(path)
        .iter()
        .map(|axes| Problem::new(axes, sync, None).expect("a valid problem"))
        .collect();
    let mut checksum = 0.0;
    for problem in &problems {
        checksum += solve(problem).map_or(0.0, |s| s.t_final);
    }
    let start = Instant::now();
    for problem in &problems {
        checksum += black_box(solve(black_box(problem))).map_or(0.0, |s| s.t_final);
    }
    let mean = start.elapsed().as_nanos() as f64 / problems.len() as f64;
    let mut each: Vec<f64> = problems
        .iter()
        .map(|problem| {
            (0..5)
                .map(|_| {
                    let start = Instant::now();
                    let solution = black_box(solve(black_box(problem)));
                    let elapsed = start.elapsed().as_nanos() as f64;
                    drop(solution);
                    elapsed
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    each.sort_by(f64::total_cmp);
    let p99 = each[(each.len() * 99) / 100 - 1];
    let worst = each[each.len() - 1];
    let median = each[each.len() / 2];
    println!(
        "{{\"inputs\": {}, \"mean_ns\": {mean:.1}, \"median_ns\": {median:.1}, \"p99_ns\": {p99:.1}, \"worst_ns\": {worst:.1}, \"checksum\": {checksum}}}",
        problems.len()
    );
}
