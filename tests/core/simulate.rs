//! The closed-loop simulation: exactness of the integrators against independent
//! closed forms and RK4, the controllers' behaviour under sampling, and determinism.
//! The `/simulate` API is tested in `tests/api/simulate.rs`.

use bangbang::control::Arcs;
use bangbang::control::simulate::{
    Controller, MAX_SEED, MAX_STEPS, MAX_STEPS_WITH_FRICTION, Param, Settings, SimConfig, SimError,
    Simulation, simulate,
};
use bangbang::control::{Problem, solve};
use proptest::prelude::*;

fn run(settings: Settings) -> Simulation {
    simulate(&SimConfig::new(settings).expect("valid settings"))
}

fn ideal(x0: f64, v0: f64, u_max: f64) -> bangbang::control::Solution {
    solve(&Problem::new(x0, v0, u_max).expect("valid problem")).expect("solvable")
}

// ---------------------------------------------------------------- the ideal plant

#[test]
fn switching_curve_with_fine_sampling_settles_within_its_sampling_bound_of_t_final() {
    let (x0, v0, u_max, h, tolerance) = (8.0, 2.0, 3.0, 1e-4, 0.01);
    let solution = ideal(x0, v0, u_max);
    let t_final = solution.t_final();
    let v_switch = solution.switch().expect("a switch").v.abs();
    let m = run(Settings {
        sample_period: h,
        tolerance,
        ..Settings::new(x0, v0, u_max)
    })
    .metrics;
    // The sampled law sees the curve at most δ ≤ h late, so it reaches v = 0 at
    // t_final + 2δ, past the origin by σ₁ ≤ 2|v_switch|·h + U·h² (σ changes at rate 2|v|
    // on the first arc). Recovering from σ₁ takes one more excursion of 2·√(σ₁/U) at
    // speeds up to √(U·σ₁), which can leave the ball; the next miss, 2h·√(U·σ₁), is far
    // inside it. The ball is first entered about tolerance/U before t_final.
    let sigma_1 = 2.0 * v_switch * h + u_max * h * h;
    let upper = t_final + 5.0 * h + 2.0 * (sigma_1 / u_max).sqrt();
    let lower = t_final - tolerance / u_max - 5.0 * h;
    let settle = m.settle_time.expect("it settles");
    eprintln!(
        "switching_curve h = {h}: settle {settle:.5} in [{lower:.5}, {upper:.5}], t_final {t_final:.5}"
    );
    assert!(settle <= upper && settle >= lower, "settle {settle}");
    assert_eq!(m.time_penalty, Some(settle - t_final));
}

#[test]
fn open_loop_with_a_sample_period_that_divides_the_schedule_lands_on_the_origin() {
    // Starting at rest, t_switch = √(x0/U) and t_final = 2·t_switch; these are 1 and 2,
    // 2 and 4, 2 and 4 s, all whole multiples of the chosen periods.
    for (x0, u_max, h) in [(1.0, 1.0, 1e-3), (4.0, 1.0, 0.01), (-2.0, 0.5, 0.004)] {
        let m = run(Settings {
            controller: Controller::OpenLoop,
            sample_period: h,
            ..Settings::new(x0, 0.0, u_max)
        })
        .metrics;
        let v_scale = (u_max * f64::abs(x0)).sqrt();
        assert!(m.final_x.abs() <= 1e-9 * x0.abs(), "x {}", m.final_x);
        assert!(m.final_v.abs() <= 1e-9 * v_scale, "v {}", m.final_v);
        assert_eq!(m.switches, 1);
        // ∫|u| = U·t_final exactly, and no overshoot at all.
        assert!((m.effort - u_max * m.ideal_t_final).abs() <= 1e-9 * m.effort);
        assert!(m.overshoot <= 1e-9 * x0.abs());
    }
}

#[test]
fn open_loop_honours_a_switch_inside_a_sample_period() {
    // t_switch = (2 + √26)/3 is no multiple of 0.02 s; the schedule is exact anyway.
    let m = run(Settings {
        controller: Controller::OpenLoop,
        sample_period: 0.02,
        ..Settings::new(8.0, 2.0, 3.0)
    })
    .metrics;
    assert!(m.final_x.abs() <= 1e-9 * 8.0 && m.final_v.abs() <= 1e-9 * 5.0);
}

#[test]
fn open_loop_with_reduced_authority_ends_where_the_closed_form_says() {
    let (x0, v0, u_max, gain) = (8.0, 2.0, 3.0, 0.9);
    let solution = ideal(x0, v0, u_max);
    let (t_switch, t_final) = (solution.switch().expect("switch").t, solution.t_final());
    let (u1, u2) = (
        solution.first_control().expect("u1"),
        solution.second_control().expect("u2"),
    );
    let sim = run(Settings {
        controller: Controller::OpenLoop,
        gain,
        ..Settings::new(x0, v0, u_max)
    });
    let duration = sim.metrics.duration;
    // Constant acceleration a over τ: x + v·τ + a·τ²/2, v + a·τ; then free flight.
    let (a1, a2) = (gain * u1, gain * u2);
    let x1 = x0 + v0 * t_switch + 0.5 * a1 * t_switch * t_switch;
    let v1 = v0 + a1 * t_switch;
    let tau = t_final - t_switch;
    let x2 = x1 + v1 * tau + 0.5 * a2 * tau * tau;
    let v2 = v1 + a2 * tau;
    let x3 = x2 + v2 * (duration - t_final);
    assert!(
        (sim.metrics.final_v - v2).abs() <= 1e-9 * v1.abs(),
        "v {}",
        sim.metrics.final_v
    );
    assert!(
        (sim.metrics.final_x - x3).abs() <= 1e-9 * x0,
        "x {} vs {x3}",
        sim.metrics.final_x
    );
    assert!(x3.abs() > 0.1, "the reduced authority misses the origin");
}

// ---------------------------------------------------------------- sampled control

#[test]
fn sampled_switching_curve_chatters_where_the_smoothed_laws_do_not() {
    let (x0, v0, u_max, h) = (8.0, 2.0, 3.0, 0.02);
    let metrics = |controller| {
        run(Settings {
            controller,
            sample_period: h,
            ..Settings::new(x0, v0, u_max)
        })
        .metrics
    };
    let chattering = metrics(Controller::SwitchingCurve);
    let layer = metrics(Controller::BoundaryLayer);
    let hybrid = metrics(Controller::Hybrid);
    let fhan = metrics(Controller::Fhan);
    for (name, m) in [
        ("switching_curve", &chattering),
        ("boundary_layer", &layer),
        ("hybrid", &hybrid),
        ("fhan", &fhan),
    ] {
        eprintln!(
            "h = {h}: {name:16} switches {:4}  settle {:?}  overshoot {:.4}  final ({:.1e}, {:.1e})",
            m.switches, m.settle_time, m.overshoot, m.final_x, m.final_v
        );
    }
    // The ideal answer switches once; the sampled bang-bang law flips on and off
    // around the origin until the end.
    assert!(chattering.switches >= 30, "{}", chattering.switches);
    for m in [&layer, &hybrid, &fhan] {
        assert!(m.switches <= 3, "{}", m.switches);
        let settle = m.settle_time.expect("it settles");
        assert!(settle < m.ideal_t_final + 1.5, "settle {settle}");
    }
}

// ---------------------------------------------------------------- exactness

/// u(t) of a rate limiter with slope `rate` that starts at `u_start` at `t_start` and
/// moves towards `target`; also when it gets there.
fn ramp(u_start: f64, target: f64, rate: f64, t_start: f64) -> (impl Fn(f64) -> f64, f64) {
    let reach = t_start + (target - u_start).abs() / rate;
    let u = move |t: f64| {
        let step = rate * (t - t_start);
        u_start + (target - u_start).clamp(-step, step)
    };
    (u, reach)
}

/// Classical RK4 of ẍ = a(t, v) over [t0, t1] in n steps.
fn rk4(x: f64, v: f64, t0: f64, t1: f64, n: usize, accel: &dyn Fn(f64, f64) -> f64) -> (f64, f64) {
    let (mut x, mut v) = (x, v);
    let dt = (t1 - t0) / n as f64;
    for i in 0..n {
        let t = t0 + i as f64 * dt;
        let (k1x, k1v) = (v, accel(t, v));
        let (k2x, k2v) = (v + 0.5 * dt * k1v, accel(t + 0.5 * dt, v + 0.5 * dt * k1v));
        let (k3x, k3v) = (v + 0.5 * dt * k2v, accel(t + 0.5 * dt, v + 0.5 * dt * k2v));
        let (k4x, k4v) = (v + dt * k3v, accel(t + dt, v + dt * k3v));
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    (x, v)
}

#[test]
fn viscous_friction_is_integrated_exactly_with_and_without_a_rate_limit() {
    let (x0, v0, u_max) = (1.0, 0.5, 2.0);
    let (gain, disturbance, viscous, duration) = (1.1, 0.3, 0.7, 3.0);
    let solution = ideal(x0, v0, u_max);
    let t_switch = solution.switch().expect("switch").t;
    let commands = [
        (0.0, solution.first_control().expect("u1")),
        (t_switch, solution.second_control().expect("u2")),
        (solution.t_final(), 0.0),
    ];
    for rate_limit in [None, Some(20.0)] {
        let sim = run(Settings {
            controller: Controller::OpenLoop,
            gain,
            disturbance,
            viscous,
            rate_limit,
            duration: Some(duration),
            ..Settings::new(x0, v0, u_max)
        });
        // RK4 piece by piece, split wherever u(t) has a kink, 20000 steps a piece.
        let (mut x, mut v, mut u_at_start) = (x0, v0, 0.0);
        for (i, &(start, target)) in commands.iter().enumerate() {
            let end = commands.get(i + 1).map_or(duration, |next| next.0);
            let rate = rate_limit.unwrap_or(f64::INFINITY);
            let (u, reach) = if rate.is_finite() {
                let (u, reach) = ramp(u_at_start, target, rate, start);
                (Box::new(u) as Box<dyn Fn(f64) -> f64>, reach)
            } else {
                (Box::new(move |_| target) as Box<dyn Fn(f64) -> f64>, start)
            };
            let accel = |t: f64, v: f64| gain * u(t) + disturbance - viscous * v;
            let kink = reach.clamp(start, end);
            (x, v) = rk4(x, v, start, kink, 20_000, &accel);
            (x, v) = rk4(x, v, kink, end, 20_000, &accel);
            u_at_start = u(end);
        }
        let m = &sim.metrics;
        eprintln!(
            "rate limit {rate_limit:?}: closed form ({}, {}) vs RK4 ({x}, {v})",
            m.final_x, m.final_v
        );
        assert!((m.final_x - x).abs() <= 1e-10, "x {} vs {x}", m.final_x);
        assert!((m.final_v - v).abs() <= 1e-10, "v {} vs {v}", m.final_v);
    }
}

#[test]
fn a_mass_at_rest_that_cannot_overcome_coulomb_friction_never_moves() {
    // |gain·u + disturbance| ≤ 1 + 0.4 < 1.5 = μ for every command the law can give.
    let sim = run(Settings {
        coulomb: 1.5,
        disturbance: 0.4,
        ..Settings::new(1.0, 0.0, 1.0)
    });
    assert!(sim.samples.state.x.iter().all(|&x| x == 1.0));
    assert!(sim.samples.state.v.iter().all(|&v| v == 0.0));
    assert_eq!((sim.metrics.final_x, sim.metrics.final_v), (1.0, 0.0));
    assert_eq!(sim.metrics.settle_time, None);
}

#[test]
fn a_coulomb_stop_happens_at_the_analytic_instant() {
    // No authority (gain 0): v' = f − c·v with f = d − μ while v > 0, so
    // v(t) = v∞ + (v0 − v∞)·e^{−ct}, v∞ = f/c, which is 0 at t* = ln(1 − c·v0/f)/c.
    // Afterwards the mass sticks if |d| ≤ μ, and otherwise moves off the other way with
    // f₂ = d + μ, v(t) = (f₂/c)·(1 − e^{−c(t − t*)}).
    let (x0, v0, mu, c) = (0.0, 2.0, 0.5, 0.3);
    for d in [0.2, -0.8] {
        let sim = run(Settings {
            gain: 0.0,
            disturbance: d,
            coulomb: mu,
            viscous: c,
            duration: Some(6.0),
            samples: 601,
            ..Settings::new(x0, v0, 1.0)
        });
        let f = d - mu;
        let v_inf = f / c;
        let t_stop = (1.0 - c * v0 / f).ln() / c;
        let x_at = |t: f64| x0 + v_inf * t + (v0 - v_inf) * (1.0 - (-c * t).exp()) / c;
        let x_stop = x_at(t_stop);
        let f2 = d + mu;
        let samples = &sim.samples;
        let mut seen_after = false;
        for i in 0..samples.t.len() {
            let t = samples.t[i];
            let (x, v) = (samples.state.x[i], samples.state.v[i]);
            if t < t_stop {
                let v_exact = v_inf + (v0 - v_inf) * (-c * t).exp();
                assert!(v > 0.0 && (v - v_exact).abs() <= 1e-12, "t {t}: v {v}");
                assert!((x - x_at(t)).abs() <= 1e-12, "t {t}: x {x}");
            } else if d.abs() <= mu {
                seen_after = true;
                assert_eq!(v, 0.0, "t {t}");
                assert!((x - x_stop).abs() <= 1e-12, "t {t}: x {x} vs {x_stop}");
            } else {
                seen_after = true;
                let s = t - t_stop;
                let v_exact = f2 / c * (1.0 - (-c * s).exp());
                let x_exact = x_stop + f2 / c * (s - (1.0 - (-c * s).exp()) / c);
                assert!((v - v_exact).abs() <= 1e-12, "t {t}: v {v} vs {v_exact}");
                assert!((x - x_exact).abs() <= 1e-12, "t {t}: x {x} vs {x_exact}");
            }
        }
        assert!(seen_after && t_stop < 6.0);
    }
}

// ---------------------------------------------------------------- determinism and limits

#[test]
fn the_same_seed_gives_the_same_answer_and_another_seed_another() {
    let noisy = |seed| {
        run(Settings {
            noise_std: 0.01,
            seed,
            delay: 0.005,
            ..Settings::new(1.0, 0.0, 1.0)
        })
    };
    assert_eq!(noisy(7), noisy(7));
    assert_ne!(noisy(7).samples.state.x, noisy(8).samples.state.x);
}

#[test]
fn too_many_steps_is_an_error_naming_the_sample_period() {
    let settings = Settings {
        sample_period: 1e-5,
        duration: Some(20.00001),
        ..Settings::new(1.0, 0.0, 1.0)
    };
    let error = SimConfig::new(settings).expect_err("over the limit");
    assert!(matches!(error, SimError::TooManySteps { .. }));
    assert_eq!(error.param(), Param::SamplePeriod);
    let at_limit = SimConfig::new(Settings {
        duration: Some(20.0),
        ..settings
    })
    .expect("at the limit");
    assert_eq!(at_limit.steps(), MAX_STEPS);
}

#[test]
fn friction_lowers_the_step_limit() {
    let settings = Settings {
        sample_period: 1e-4,
        duration: Some(25.0),
        coulomb: 0.1,
        ..Settings::new(1.0, 0.0, 1.0)
    };
    let at_limit = SimConfig::new(settings).expect("at the friction limit");
    assert_eq!(at_limit.steps(), MAX_STEPS_WITH_FRICTION);
    let error = SimConfig::new(Settings {
        duration: Some(25.001),
        ..settings
    })
    .expect_err("over the friction limit");
    assert!(matches!(error, SimError::TooManySteps { .. }));
    assert!(error.to_string().contains("250000"));
    let error = SimConfig::new(Settings {
        viscous: 0.5,
        coulomb: 0.0,
        duration: Some(25.001),
        ..settings
    })
    .expect_err("viscous friction counts too");
    assert_eq!(error.param(), Param::SamplePeriod);
}

#[test]
fn every_out_of_range_setting_is_rejected_with_its_name() {
    let base = Settings::new(1.0, 0.0, 1.0);
    let cases: [(Settings, Param); 8] = [
        (Settings { u_max: 0.0, ..base }, Param::UMax),
        (
            Settings {
                x0: f64::NAN,
                ..base
            },
            Param::X0,
        ),
        (Settings { gain: 11.0, ..base }, Param::Gain),
        (
            Settings {
                coulomb: -1.0,
                ..base
            },
            Param::Coulomb,
        ),
        (Settings { samples: 1, ..base }, Param::Samples),
        (
            Settings {
                seed: MAX_SEED + 1,
                ..base
            },
            Param::Seed,
        ),
        (
            Settings {
                rate_limit: Some(0.0),
                ..base
            },
            Param::RateLimit,
        ),
        (
            Settings {
                duration: Some(f64::INFINITY),
                ..base
            },
            Param::Duration,
        ),
    ];
    for (settings, param) in cases {
        let error = SimConfig::new(settings).expect_err("rejected");
        assert_eq!(error.param(), param, "{error}");
        assert!(error.to_string().contains(param.name()), "{error}");
    }
}

fn any_controller() -> impl Strategy<Value = Controller> {
    prop::sample::select(Controller::ALL.to_vec())
}

prop_compose! {
    /// Any settings within the documented ranges, with at most 10000 steps.
    fn any_settings()(
        x0 in -1e3..=1e3f64, v0 in -1e3..=1e3f64, u_max in 1e-3..=1e3f64,
        x_target in prop_oneof![Just(0.0), -1e3..=1e3f64],
        controller in any_controller(),
        sample_period in 1e-3..=1.0f64, gain in 0.0..=10.0f64,
        disturbance in -1e3..=1e3f64, viscous in prop_oneof![Just(0.0), 0.0..=1e3f64],
        coulomb in prop_oneof![Just(0.0), 0.0..=1e3f64], delay in 0.0..=1.0f64,
        noise_std in prop_oneof![Just(0.0), 0.0..=1e3f64], seed in 0..=MAX_SEED,
        rate_limit in prop::option::of(1e-3..=1e9f64),
        duration in prop::option::of(1e-3..=10.0f64),
        tolerance in 1e-6..=1e3f64, samples in 2usize..=2000,
        width in 1e-6..=1e3f64, handover_radius in 1e-6..=1e3f64,
    ) -> Settings {
        let duration = duration.or(Some(10.0));
        Settings {
            x0, v0, u_max, x_target, controller, sample_period, gain, disturbance, viscous, coulomb,
            delay, noise_std, seed, rate_limit, duration, tolerance, samples, width,
            handover_radius,
        }
    }
}

proptest! {
    #![proptest_config(crate::persisted(256))]

    #[test]
    fn every_valid_configuration_simulates_to_finite_ordered_columns(settings in any_settings()) {
        let config = SimConfig::new(settings).expect("in range");
        let sim = simulate(&config);
        let s = &sim.samples;
        prop_assert_eq!(s.t.len(), settings.samples);
        prop_assert!(s.state.x.len() == s.t.len() && s.state.v.len() == s.t.len() && s.u.len() == s.t.len());
        prop_assert_eq!(s.t[0], 0.0);
        prop_assert_eq!(*s.t.last().expect("points"), config.duration());
        prop_assert!(s.t.windows(2).all(|pair| pair[0] < pair[1]));
        for column in [&s.t, &s.state.x, &s.state.v, &s.u] {
            prop_assert!(column.iter().all(|value| value.is_finite()));
        }
        prop_assert!(s.u.iter().all(|u| u.abs() <= settings.u_max));
        let m = sim.metrics;
        for value in [m.final_x, m.final_v, m.overshoot, m.effort, m.ideal_t_final] {
            prop_assert!(value.is_finite());
        }
        prop_assert!(m.overshoot >= 0.0 && m.effort >= 0.0);
        prop_assert!(m.settle_time.is_none_or(|t| (0.0..=config.duration()).contains(&t)));
        prop_assert_eq!(m.time_penalty.is_some(), m.settle_time.is_some());
    }
}
