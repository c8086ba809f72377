//! The trade-off plot: error against frame time, one mark per setting, the Pareto front joined.

use std::path::Path;

use plotters::prelude::*;

use super::Measurement;

fn knob_color(knob: &str) -> RGBColor {
    match knob {
        "scene" => RGBColor(20, 20, 20),
        "shading" => RGBColor(214, 39, 40),
        "detail" => RGBColor(31, 119, 180),
        "pipeline" => RGBColor(255, 127, 14),
        "resolution" => RGBColor(44, 160, 44),
        "backend" => RGBColor(148, 103, 189),
        "multisampling" => RGBColor(23, 190, 207),
        _ => RGBColor(120, 120, 120),
    }
}

/// Ticks at 1, 2 and 5 times each power of ten between `lo` and `hi` (both > 0).
fn ticks_125(lo: f64, hi: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut decade = 10f64.powf(lo.log10().floor());
    while decade <= hi && v.len() < 64 {
        for m in [1.0, 2.0, 5.0] {
            let t = m * decade;
            if t >= lo && t <= hi {
                v.push(t);
            }
        }
        decade *= 10.0;
    }
    v
}

/// A tick label with as few digits as tell the ticks apart (log axes span decades).
fn short(v: f64) -> String {
    if v >= 10.0 {
        format!("{v:.0}")
    } else if v >= 1.0 {
        format!("{v:.1}").trim_end_matches(".0").to_string()
    } else {
        let digits = (-v.log10()).ceil().max(0.0) as usize + 2;
        let t = format!("{v:.digits$}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Draws FLIP error (y, logarithmic) against median frame time (x, logarithmic) for `rows` of one scene
/// into a PNG at `path`. Text uses egui's bundled Ubuntu Light font.
pub fn draw_tradeoff_plot(path: &Path, title: &str, rows: &[Measurement]) -> Result<(), String> {
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let tmin = rows.iter().map(|r| r.median_ms).fold(f64::INFINITY, f64::min).max(1e-3);
    let tmax = rows.iter().map(|r| r.median_ms).fold(0.0, f64::max).max(tmin * 1.5);
    let emax = rows.iter().map(|r| r.flip_mean).fold(0.0, f64::max).max(1e-4) * 1.3;
    let emin = rows
        .iter()
        .map(|r| r.flip_mean)
        .filter(|e| *e > 0.0)
        .fold(f64::INFINITY, f64::min)
        .min(emax / 10.0)
        / 1.3;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(
            (tmin / 1.3..tmax * 1.3)
                .log_scale()
                .with_key_points(ticks_125(tmin / 1.3, tmax * 1.3)),
            (emin..emax).log_scale().with_key_points(ticks_125(emin, emax)),
        )
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("median frame time, ms (log scale)")
        .y_desc("error: mean FLIP vs f64 reference (log scale)")
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| short(*v))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())?;
    let mut front: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.pareto)
        .map(|r| (r.median_ms, r.flip_mean.max(emin)))
        .collect();
    front.sort_by(|a, b| a.0.total_cmp(&b.0));
    chart
        .draw_series(LineSeries::new(front, RGBColor(0, 0, 0).stroke_width(2)))
        .map_err(|e| e.to_string())?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(2)));
    for knob in [
        "scene",
        "shading",
        "detail",
        "pipeline",
        "resolution",
        "multisampling",
        "backend",
    ] {
        let c = knob_color(knob);
        let pts: Vec<&Measurement> = rows.iter().filter(|r| r.setting.knob == knob).collect();
        if pts.is_empty() {
            continue;
        }
        chart
            .draw_series(pts.iter().map(|r| {
                Circle::new(
                    (r.median_ms, r.flip_mean.max(emin)),
                    if r.pareto { 6 } else { 4 },
                    c.filled(),
                )
            }))
            .map_err(|e| e.to_string())?
            .label(knob)
            .legend(move |(x, y)| Circle::new((x + 9, y), 5, c.filled()));
    }
    for r in rows.iter().filter(|r| r.pareto) {
        let text = r.label.replace("gpu-f32 ", "").replace(" specialised", "");
        chart
            .draw_series(std::iter::once(Text::new(
                text,
                (r.median_ms, r.flip_mean.max(emin)),
                ("sans-serif", 12),
            )))
            .map_err(|e| e.to_string())?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())?;
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn ticks_and_labels() {
        assert_eq!(super::ticks_125(0.003, 0.06), vec![0.005, 0.01, 0.02, 0.05]);
        let labels: Vec<String> = [0.002, 0.005, 0.01, 0.05, 0.1, 2.0, 5.0, 20.0, 1.5]
            .into_iter()
            .map(super::short)
            .collect();
        assert_eq!(labels, ["0.002", "0.005", "0.01", "0.05", "0.1", "2", "5", "20", "1.5"]);
    }
}
