//! Marking the Pareto front: the settings no other beats on both time and error.

use super::Measurement;

/// Marks the settings no other setting beats on both time and FLIP error.
pub fn mark_pareto(rows: &mut [Measurement]) {
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.median_ms, r.flip_mean)).collect();
    for (i, r) in rows.iter_mut().enumerate() {
        let (t, e) = pts[i];
        r.pareto = !pts
            .iter()
            .enumerate()
            .any(|(j, &(t2, e2))| j != i && t2 <= t && e2 <= e && (t2 < t || e2 < e));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bench::{Backend, Setting};
    use lightlab_model::scene::Shading;

    #[test]
    fn pareto_front() {
        let mk = |t: f64, e: f64| Measurement {
            scene: String::new(),
            setting: Setting {
                backend: Backend::Gpu,
                shading: Shading::Pixel,
                detail: None,
                specialised: true,
                scale: 1.0,
                samples: 1,
                knob: "",
            },
            label: String::new(),
            triangles: 0,
            width: 1,
            height: 1,
            first_frame_ms: 0.0,
            median_ms: t,
            max_diff: 0,
            rmse: 0.0,
            flip_mean: e,
            share_over_4: 0.0,
            f64_share_over_2: None,
            f64_max_diff: None,
            pareto: false,
        };
        let mut rows = vec![mk(1.0, 0.5), mk(2.0, 0.1), mk(3.0, 0.2), mk(0.5, 0.9)];
        mark_pareto(&mut rows);
        assert_eq!(
            rows.iter().map(|r| r.pareto).collect::<Vec<_>>(),
            vec![true, true, false, true]
        );
    }
}
