//! The control core on its own: one solve, sampling a 1000-point trajectory, the
//! switching curve sent with it, a default closed-loop simulation, and the jerk-limited
//! solver (jerk only from a moving start; the S-curve with both limits; moving starts
//! with limits, inside them and braked), the time-to-go field: 201 × 201 nodes over the
//! page's ranges (at most 2 ms asked), alone and with its default isochrones,
//! and `/compare`'s three schedules at a chosen duration; the harmonic oscillator (10 and
//! 1,000 switches) and the swing-free crane; and what each model's certificate adds to
//! its solve.
//!
//! `cargo bench --bench control`; the figures are in `bench/README.md`.

use bangbang::control::Arcs;
use bangbang::control::simulate::{Settings, SimConfig, simulate};
use bangbang::control::{ControlBounds, PhaseState, Problem, VelocityLimits, solve};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn control(c: &mut Criterion) {
    let problem = Problem::new(8.0, 2.0, 3.0).expect("a valid problem");
    c.bench_function("solve (8, 2, 3)", |b| b.iter(|| solve(black_box(&problem))));
    c.bench_function("Problem::new + solve (8, 2, 3)", |b| {
        b.iter(|| Problem::new(black_box(8.0), black_box(2.0), black_box(3.0)).map(|p| solve(&p)))
    });
    // The general problem: asymmetric bounds, a moving target, and a trapezoid with a
    // coast at the limit (the most work: every piece of the general solver).
    let general = |start: (f64, f64), target: (f64, f64), limits: Option<(f64, f64)>| {
        Problem::general(
            PhaseState::start(start.0, start.1).expect("finite"),
            PhaseState::target(target.0, target.1).expect("finite"),
            ControlBounds::new(-1.0, 3.0).expect("valid"),
            limits.map(|(low, high)| VelocityLimits::new(low, high).expect("valid")),
        )
        .expect("valid")
    };
    let moving = general((8.0, 2.0), (-1.0, 0.5), None);
    c.bench_function("solve general: asymmetric, moving target", |b| {
        b.iter(|| solve(black_box(&moving)))
    });
    let trapezoid = general((0.0, 0.0), (10.0, 0.0), Some((-1.5, 1.5)));
    c.bench_function("solve general: bang-coast-bang", |b| {
        b.iter(|| solve(black_box(&trapezoid)))
    });
    let too_fast = general((0.0, 5.0), (10.0, 0.0), Some((-2.0, 2.0)));
    c.bench_function("solve general: brake then bang-bang", |b| {
        b.iter(|| solve(black_box(&too_fast)))
    });
    let solution = solve(&problem).expect("solvable");
    c.bench_function("sample 1000 points", |b| {
        b.iter(|| black_box(&solution).sample(black_box(1000)))
    });
    c.bench_function("switching curve 201 points", |b| {
        b.iter(|| black_box(&solution).switching_curve(black_box(201)))
    });
    let config = SimConfig::new(Settings::new(8.0, 2.0, 3.0)).expect("a valid simulation");
    c.bench_function("simulate default (8, 2, 3)", |b| {
        b.iter(|| simulate(black_box(&config)))
    });
}

fn jerk(c: &mut Criterion) {
    use bangbang::control::jerk;
    let moving = jerk::Problem::new(1.0, 0.5, -1.0, 3.0).expect("a valid problem");
    c.bench_function("jerk solve, jerk only (1, 0.5, -1, j 3)", |b| {
        b.iter(|| jerk::solve(black_box(&moving)))
    });
    let limited = jerk::Problem::general(0.0, 0.0, 0.0, 1.0, 10.0, Some(1.0), Some(2.0))
        .expect("a valid problem");
    c.bench_function("jerk solve, S-curve (d 10, j 1, a 1, v 2)", |b| {
        b.iter(|| jerk::solve(black_box(&limited)))
    });
    // Level 3: a moving start with both limits (the profile search), and one braked
    // back from beyond v_max first.
    let inside = jerk::Problem::general(0.3, 0.5, -0.8, 2.0, 6.0, Some(1.0), Some(1.5))
        .expect("a valid problem");
    c.bench_function("jerk solve, moving start with limits", |b| {
        b.iter(|| jerk::solve(black_box(&inside)))
    });
    let braked = jerk::Problem::general(0.0, 3.0, 0.5, 2.0, 6.0, Some(1.0), Some(1.5))
        .expect("a valid problem");
    c.bench_function("jerk solve, braked from beyond v_max", |b| {
        b.iter(|| jerk::solve(black_box(&braked)))
    });
    let solution = jerk::solve(&moving).expect("solvable");
    c.bench_function("jerk sample 1000 points", |b| {
        b.iter(|| black_box(&solution).sample(black_box(1000)))
    });
}

/// `/compare`'s core: the three schedules at a chosen duration, for the
/// patterns of minimum energy (saturated, unsaturated) and a start on the
/// curve, against one solve of the same problem; and sampling all three as `/compare`
/// does by default.
fn criteria(c: &mut Criterion) {
    use bangbang::control::double::compare::compare;
    let problem = Problem::new(8.0, 2.0, 3.0).expect("a valid problem");
    // t_min ≈ 4.07: at 4.5 s minimum energy saturates, at 12 s it does not.
    c.bench_function("compare (8, 2, 3) at 4.5 s", |b| {
        b.iter(|| compare(black_box(&problem), black_box(4.5)))
    });
    c.bench_function("compare (8, 2, 3) at 12 s", |b| {
        b.iter(|| compare(black_box(&problem), black_box(12.0)))
    });
    let asymmetric = Problem::general(
        PhaseState::start(-2.0, 2.0).expect("finite"),
        PhaseState::target(0.0, 0.0).expect("finite"),
        ControlBounds::new(-1.0, 3.0).expect("valid"),
        None,
    )
    .expect("valid");
    c.bench_function("compare on the braking parabola, asymmetric, at 3 s", |b| {
        b.iter(|| compare(black_box(&asymmetric), black_box(3.0)))
    });
    let comparison = compare(&problem, 6.0).expect("long enough");
    c.bench_function(
        "compare: sample the three schedules, 200 points each",
        |b| {
            b.iter(|| {
                black_box(&comparison)
                    .schedules()
                    .map(|schedule| schedule.sample(black_box(200)))
            })
        },
    );
}

fn field(c: &mut Criterion) {
    use bangbang::control::double::field::{Grid, default_levels, isochrone, time_to_go_field};
    let grid = || Grid::new((-10.0, 10.0), 201, (-5.0, 5.0), 201).expect("a grid");
    let classic = Problem::new(0.0, 0.0, 3.0).expect("a valid problem");
    c.bench_function("field 201x201 (textbook problem)", |b| {
        b.iter(|| time_to_go_field(black_box(&classic), grid()))
    });
    let general = Problem::general(
        PhaseState::ORIGIN,
        PhaseState::target(2.0, 0.5).expect("finite"),
        ControlBounds::new(-1.0, 3.0).expect("valid"),
        Some(VelocityLimits::new(-2.0, 2.5).expect("valid")),
    )
    .expect("valid");
    c.bench_function("field 201x201 (moving target, asymmetric, limits)", |b| {
        b.iter(|| time_to_go_field(black_box(&general), grid()))
    });
    c.bench_function(
        "field 201x201 + default isochrones (textbook problem)",
        |b| {
            b.iter(|| {
                let grid = grid();
                let levels = default_levels(black_box(&classic), &grid).expect("levels");
                let curves: Vec<_> = levels
                    .iter()
                    .map(|&t| isochrone(&classic, t).expect("an isochrone"))
                    .collect();
                (time_to_go_field(&classic, grid), curves)
            })
        },
    );
}

fn oscillator_and_crane(c: &mut Criterion) {
    use bangbang::control::{crane, oscillator};
    // R = u_max/ω² = 1: about one switch per 2 of distance from the origin.
    let few = oscillator::Problem::new(19.0, 3.0, 1.0, 1.0).expect("valid");
    assert_eq!(oscillator::solve(&few).expect("solvable").switches(), 10);
    c.bench_function("oscillator solve, 10 switches", |b| {
        b.iter(|| oscillator::solve(black_box(&few)))
    });
    let many = oscillator::Problem::new(1999.0, 3.0, 1.0, 1.0).expect("valid");
    assert_eq!(oscillator::solve(&many).expect("solvable").switches(), 1000);
    c.bench_function("oscillator solve, 1000 switches", |b| {
        b.iter(|| oscillator::solve(black_box(&many)))
    });
    let solution = oscillator::solve(&few).expect("solvable");
    c.bench_function("oscillator sample 1000 points (10 switches)", |b| {
        b.iter(|| black_box(&solution).sample(1000))
    });
    let move_ = crane::Problem::with_length(10.0, 1.0, 5.0).expect("valid");
    c.bench_function("crane solve (10 m, 1 m/s², L 5 m)", |b| {
        b.iter(|| crane::solve(black_box(&move_)))
    });
    let short = crane::Problem::with_omega(1e-6, 1.0, 1.0).expect("valid");
    c.bench_function("crane solve, a short move (series)", |b| {
        b.iter(|| crane::solve(black_box(&short)))
    });
}

/// What `certificate=true` costs each model's solve: the solve alone, then the solve and
/// its costate λ(0), side by side in one run.
fn certificates(c: &mut Criterion) {
    use bangbang::control::certificate::Costate;
    use bangbang::control::{crane, jerk, oscillator};
    let double = Problem::new(8.0, 2.0, 3.0).expect("valid");
    let mut group = c.benchmark_group("certificate");
    group.bench_function("double solve", |b| b.iter(|| solve(black_box(&double))));
    group.bench_function("double solve + certificate", |b| {
        b.iter(|| solve(black_box(&double)).map(|s| s.certificate().map(|c| c.initial())))
    });
    let osc = oscillator::Problem::new(19.0, 3.0, 1.0, 1.0).expect("valid");
    group.bench_function("oscillator solve (10 switches)", |b| {
        b.iter(|| oscillator::solve(black_box(&osc)))
    });
    group.bench_function("oscillator solve + certificate", |b| {
        b.iter(|| oscillator::solve(black_box(&osc)).map(|s| s.certificate().map(|c| c.initial())))
    });
    let move_ = crane::Problem::with_length(10.0, 1.0, 5.0).expect("valid");
    group.bench_function("crane solve", |b| {
        b.iter(|| crane::solve(black_box(&move_)))
    });
    group.bench_function("crane solve + certificate", |b| {
        b.iter(|| crane::solve(black_box(&move_)).map(|s| s.certificate().map(|c| c.initial())))
    });
    let moving = jerk::Problem::new(1.0, 0.5, -1.0, 3.0).expect("valid");
    group.bench_function("jerk solve (jerk only)", |b| {
        b.iter(|| jerk::solve(black_box(&moving)))
    });
    group.bench_function("jerk solve + certificate", |b| {
        b.iter(|| jerk::solve(black_box(&moving)).map(|s| s.certificate().map(|c| c.initial())))
    });
    group.finish();
}

criterion_group!(
    benches,
    control,
    jerk,
    field,
    criteria,
    oscillator_and_crane,
    certificates
);
criterion_main!(benches);
