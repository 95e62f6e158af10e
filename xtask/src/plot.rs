//! SVG plots of trajectories.

use forearm::scenario::Trajectory;
use plotters::prelude::*;
use std::path::Path;

/// The elbow angle and both tendon forces against time, one panel each.
pub fn trajectory(trajectory: &Trajectory, title: &str, path: &Path) -> Result<(), String> {
    let error = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| error(&e))?;
    let root = root
        .titled(title, ("sans-serif", 20))
        .map_err(|e| error(&e))?;
    let panels = root.split_evenly((2, 1));
    let time = &trajectory.time;
    let span = 0.0..*time.last().unwrap_or(&1.0);
    let series = [
        ("elbow angle θ (rad)", vec![("elbow.angle", "θ", BLUE)]),
        (
            "tendon force Ft (N)",
            vec![
                ("biceps.tendon_force", "biceps", RED),
                ("triceps.tendon_force", "triceps", GREEN),
            ],
        ),
    ];
    for (panel, (label, lines)) in panels.iter().zip(series) {
        let columns: Vec<(Vec<f64>, &str, RGBColor)> = lines
            .iter()
            .map(|(name, legend, colour)| {
                let column = trajectory
                    .column(name)
                    .ok_or_else(|| format!("no column {name}"))?;
                Ok((column, *legend, *colour))
            })
            .collect::<Result<_, String>>()?;
        let (low, high) = columns
            .iter()
            .flat_map(|(c, _, _)| c.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        let pad = 0.05 * (high - low).max(1e-9);
        let mut chart = ChartBuilder::on(panel)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(span.clone(), (low - pad)..(high + pad))
            .map_err(|e| error(&e))?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc(label)
            .draw()
            .map_err(|e| error(&e))?;
        for (column, legend, colour) in columns {
            chart
                .draw_series(LineSeries::new(
                    time.iter().copied().zip(column),
                    colour.stroke_width(2),
                ))
                .map_err(|e| error(&e))?
                .label(legend)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .draw()
            .map_err(|e| error(&e))?;
    }
    root.present().map_err(|e| error(&e))
}
