//! The time-to-go field on the phase plane: the toggle input[name=field] asks /field
//! once for the problem (not the start), shades the plane darker where the time to go is longer,
//! lists the field in the legend in place of the two regions, and a hovering pointer reads the
//! time to go, bilinear from the grid: checked here against a bilinear interpolation of the same
//! /field answer and against /solve from that state.

use crate::harness::{Page, with_page};
use crate::manipulation::{move_to, pixel_of};
use crate::page::{chart_hashes, slide, text_of, wait_for_results_of};
use fantoccini::actions::{InputSource, MouseActions};
use serde_json::{Value, json};

/// The /field requests the page made, as path and query.
async fn field_requests(page: &Page) -> Vec<String> {
    let value = page
        .eval(
            "return performance.getEntriesByType('resource').map((e) => new URL(e.name)) \
           .filter((u) => u.pathname === '/field').map((u) => u.pathname + u.search);",
        )
        .await;
    serde_json::from_value(value).expect("the requests")
}

/// How far the phase canvas is from the chart's background colour around (x, v): the median over
/// a 7×7 block of device pixels, so a thin line or a letter there does not count.
async fn tint_at(page: &Page, x: f64, v: f64) -> f64 {
    page.execute(
        "const [x, v] = [arguments[0], arguments[1]]; \
         return import('/app.js').then(({ charts }) => { \
           const chart = charts.phaseCharts[0]; const k = chart.canvas.width / chart.width; \
           const context = chart.canvas.getContext('2d'); \
           const bg = context.getImageData(Math.round((chart.frame().left - 30) * k), Math.round((chart.frame().top + 2) * k), 1, 1).data; \
           const block = context.getImageData(Math.round(chart.sx(x) * k) - 3, Math.round(chart.sy(v) * k) - 3, 7, 7).data; \
           const tints = []; \
           for (let i = 0; i < block.length; i += 4) tints.push(Math.abs(block[i] - bg[0]) + Math.abs(block[i + 1] - bg[1]) + Math.abs(block[i + 2] - bg[2])); \
           return tints.sort((a, b) => a - b)[tints.length >> 1]; });",
        vec![json!(x), json!(v)],
    )
    .await
    .as_f64()
    .unwrap_or(f64::NAN)
}

/// The time to go at (x, v), bilinear between the four grid points around it.
fn bilinear(field: &Value, x: f64, v: f64) -> f64 {
    let axis = |name: &str| -> Vec<f64> {
        field[name]
            .as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default()
    };
    let (xs, vs) = (axis("x"), axis("v"));
    let j = xs
        .iter()
        .rposition(|&value| value <= x)
        .unwrap_or(0)
        .min(xs.len() - 2);
    let i = vs
        .iter()
        .rposition(|&value| value <= v)
        .unwrap_or(0)
        .min(vs.len() - 2);
    let a = (x - xs[j]) / (xs[j + 1] - xs[j]);
    let b = (v - vs[i]) / (vs[i + 1] - vs[i]);
    let t = |row: usize, column: usize| field["t_final"][row][column].as_f64().unwrap_or(f64::NAN);
    (1.0 - b) * ((1.0 - a) * t(i, j) + a * t(i, j + 1))
        + b * ((1.0 - a) * t(i + 1, j) + a * t(i + 1, j + 1))
}

fn parse_number(text: &str) -> f64 {
    text.replace('\u{2212}', "-").parse().unwrap_or(f64::NAN)
}

#[test]
fn the_field_toggle_shades_the_plane_by_time_to_go_and_the_pointer_reads_it() {
    with_page(|page| async move {
        crate::page::open_paused(&page, "/?x0=8&v0=2&u_max=3").await;
        assert_eq!(
            field_requests(&page).await,
            Vec::<String>::new(),
            "off, nothing is asked"
        );
        let before = chart_hashes(&page).await;
        page.eval("document.querySelector('input[name=\"field\"]').click();")
            .await;
        page.wait_for(
            "the field",
            "document.querySelector('[data-field-top]').textContent.endsWith(' s')",
        )
        .await;
        let asked = field_requests(&page).await;
        assert_eq!(asked.len(), 1, "{asked:?}");
        assert!(
            asked[0].contains("u_max=3") && !asked[0].contains("x0=") && !asked[0].contains("v0="),
            "the problem, not the start: {asked:?}"
        );
        assert_ne!(
            chart_hashes(&page).await[0],
            before[0],
            "the phase plane did not change"
        );
        let legend = page.eval("return { field: [...document.querySelectorAll('[data-field-legend]')].every((e) => !e.hidden), \
                      regions: [...document.querySelectorAll('[data-region-legend]')].every((e) => e.hidden) };").await;
        assert_eq!(
            legend,
            json!({ "field": true, "regions": true }),
            "the legend explains the shading"
        );

        // Longer to go, stronger shade: near the target against far below it.
        let near = tint_at(&page, -0.4, 0.4).await;
        let far = tint_at(&page, 2.0, -7.5).await;
        assert!(
            far > near + 20.0,
            "shade near the target {near}, far from it {far}"
        );

        // The pointer reads the time to go where it is.
        page.eval("document.querySelector('canvas[data-chart=\"phase\"]').scrollIntoView({ block: 'center' });").await;
        let (px, py, _, _) = pixel_of(&page, 5.0, -7.0).await;
        page.client
            .perform_actions(MouseActions::new("mouse".into()).then(move_to(px, py)))
            .await
            .expect("a hover");
        page.wait_for(
            "the readout",
            "document.querySelector('[data-field-readout]').textContent.startsWith('≈')",
        )
        .await;
        let readout = text_of(&page, "[data-field-readout]").await;
        // "≈ 2.345 s to go at x 5.012 m, v −7.003 m/s (bilinear between grid points)"
        let words: Vec<&str> = readout.split_whitespace().collect();
        let (t, x, v) = (
            parse_number(words[1]),
            parse_number(words[7]),
            parse_number(words[10]),
        );
        assert!((x - 5.0).abs() < 0.2 && (v + 7.0).abs() < 0.2, "{readout}");
        let field = page.api_json(&asked[0]).await;
        assert!(
            (t - bilinear(&field, x, v)).abs() <= 0.002,
            "{readout} against the grid's bilinear {}",
            bilinear(&field, x, v)
        );
        let exact: Value = page
            .api_json(&format!("/solve?x0={x}&v0={v}&u_max=3"))
            .await;
        let exact = exact["t_final"].as_f64().unwrap_or(f64::NAN);
        assert!(
            (t - exact).abs() <= 0.05,
            "{readout} against /solve's {exact}"
        );

        // A new start asks nothing; a new problem asks again.
        slide(&page, "x0", 5.0).await;
        let solution: Value = page.api_json("/solve?x0=5&v0=2&u_max=3").await;
        wait_for_results_of(&page, &solution).await;
        assert_eq!(
            field_requests(&page).await.len(),
            1,
            "a new start asked for the field"
        );
        slide(&page, "u_max", 6.0).await;
        page.wait_for("the field of u_max 6", "performance.getEntriesByType('resource').some((e) => e.name.includes('/field') && e.name.includes('u_max=6'))").await;

        // Off, the two regions are back.
        page.eval("document.querySelector('input[name=\"field\"]').click();")
            .await;
        let regions = page.eval("return [...document.querySelectorAll('[data-region-legend]')].every((e) => !e.hidden);").await;
        assert_eq!(regions, json!(true));
    });
}
