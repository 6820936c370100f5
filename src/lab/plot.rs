//! Charts (PNG and SVG) for sweeps and the scenario layout, with plotters and an
//! embedded DejaVu Sans font (no system fonts needed).

use anyhow::{anyhow, Result};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn font() {
    FONT.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
    });
}

/// One line of a chart: points (x, y, half-width of the 95 % CI; 0 for none).
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// Points in x order.
    pub points: Vec<(f64, f64, f64)>,
    /// Colour.
    pub color: RGBColor,
    /// Draw markers at the points.
    pub markers: bool,
}

/// A line chart.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// x axis label, with unit.
    pub x_label: String,
    /// y axis label, with unit.
    pub y_label: String,
    /// x range.
    pub x_range: (f64, f64),
    /// y range.
    pub y_range: (f64, f64),
    /// The lines.
    pub series: Vec<Series>,
    /// Horizontal reference lines (y, label).
    pub hlines: Vec<(f64, String)>,
    /// Vertical reference lines (x, label).
    pub vlines: Vec<(f64, String)>,
    /// Where the legend goes.
    pub legend_upper_left: bool,
}

/// A fixed palette, one colour per series index.
pub fn palette(i: usize) -> RGBColor {
    const P: [RGBColor; 10] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    P[i % P.len()]
}

fn draw_chart<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, c: &Chart) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing failed: {e:?}");
    root.fill(&WHITE).map_err(e)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&c.title, ("sans-serif", 22))
        .margin(18)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(c.x_range.0..c.x_range.1, c.y_range.0..c.y_range.1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&c.x_label)
        .y_desc(&c.y_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    for (y, label) in &c.hlines {
        let style = ShapeStyle::from(&RGBColor(90, 90, 90)).stroke_width(1);
        chart.draw_series(DashedLineSeries::new(vec![(c.x_range.0, *y), (c.x_range.1, *y)], 6, 4, style)).map_err(e)?;
        chart
            .draw_series(std::iter::once(Text::new(label.clone(), (c.x_range.0, *y), ("sans-serif", 13))))
            .map_err(e)?;
    }
    for (x, label) in &c.vlines {
        let style = ShapeStyle::from(&RGBColor(90, 90, 90)).stroke_width(1);
        chart.draw_series(DashedLineSeries::new(vec![(*x, c.y_range.0), (*x, c.y_range.1)], 6, 4, style)).map_err(e)?;
        chart
            .draw_series(std::iter::once(Text::new(label.clone(), (*x, c.y_range.1), ("sans-serif", 13))))
            .map_err(e)?;
    }
    for s in &c.series {
        let color = s.color;
        let style = ShapeStyle::from(&color).stroke_width(2);
        chart
            .draw_series(LineSeries::new(s.points.iter().map(|&(x, y, _)| (x, y)), style))
            .map_err(e)?
            .label(s.name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], ShapeStyle::from(&color).stroke_width(2))
            });
        if s.markers {
            chart.draw_series(s.points.iter().map(|&(x, y, _)| Circle::new((x, y), 3, color.filled()))).map_err(e)?;
        }
        chart
            .draw_series(
                s.points
                    .iter()
                    .filter(|p| p.2 > 0.0)
                    .map(|&(x, y, h)| ErrorBar::new_vertical(x, y - h, y, y + h, ShapeStyle::from(&color), 6)),
            )
            .map_err(e)?;
    }
    let pos = if c.legend_upper_left { SeriesLabelPosition::UpperLeft } else { SeriesLabelPosition::UpperRight };
    finish(&mut chart, &root, pos)
}

/// Draw the legend in the common style and write the picture out.
fn finish<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    root: &DrawingArea<DB, Shift>,
    pos: SeriesLabelPosition,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing failed: {e:?}");
    chart
        .configure_series_labels()
        .position(pos)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

/// Write `<base>.png` and `<base>.svg`.
pub fn render(c: &Chart, base: &Path) -> Result<()> {
    font();
    let png = base.with_extension("png");
    let svg = base.with_extension("svg");
    draw_chart(BitMapBackend::new(&png, (960, 640)).into_drawing_area(), c)?;
    draw_chart(SVGBackend::new(&svg, (960, 640)).into_drawing_area(), c)?;
    Ok(())
}

/// What the layout drawing shows.
#[derive(Debug, Clone)]
pub struct Layout {
    /// Radius [m].
    pub radius_m: f64,
    /// Street spacing [m].
    pub spacing_m: f64,
    /// RSU positions [m].
    pub rsus: Vec<(f64, f64)>,
    /// Vehicle positions and velocities at t = 0 [m], [m/s].
    pub vehicles: Vec<((f64, f64), (f64, f64))>,
    /// Title.
    pub title: String,
    /// On a SUMO trace: its extent (min x, min y, max x, max y) [m], drawn instead of
    /// the circle and the grid.
    pub extent_m: Option<[f64; 4]>,
}

fn draw_layout<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, l: &Layout) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("drawing failed: {e:?}");
    root.fill(&WHITE).map_err(e)?;
    // The square shown: the circle, or the trace's extent with a margin.
    let (cx, cy, r) = match l.extent_m {
        Some([x0, y0, x1, y1]) => {
            (f64::midpoint(x0, x1), f64::midpoint(y0, y1), 0.55 * (x1 - x0).max(y1 - y0).max(1.0))
        }
        None => (0.0, 0.0, l.radius_m * 1.05),
    };
    let mut chart = ChartBuilder::on(&root)
        .caption(&l.title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(cx - r..cx + r, cy - r..cy + r)
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    if let Some([x0, y0, x1, y1]) = l.extent_m {
        let bbox = vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)];
        chart
            .draw_series(LineSeries::new(bbox, ShapeStyle::from(&RGBColor(170, 170, 170)).stroke_width(2)))
            .map_err(e)?
            .label("the trace's extent")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(170, 170, 170)));
    }
    let road = ShapeStyle::from(&RGBColor(170, 170, 170)).stroke_width(2);
    let kmax = if l.extent_m.is_some() { -1 } else { (l.radius_m / l.spacing_m).floor() as i64 };
    for k in -kmax..=kmax {
        let c = k as f64 * l.spacing_m;
        if c.abs() >= l.radius_m {
            continue;
        }
        let h = (l.radius_m * l.radius_m - c * c).sqrt();
        chart.draw_series(LineSeries::new(vec![(-h, c), (h, c)], road)).map_err(e)?;
        chart.draw_series(LineSeries::new(vec![(c, -h), (c, h)], road)).map_err(e)?;
    }
    if l.extent_m.is_none() {
        let circle: Vec<(f64, f64)> = (0..=360)
            .map(|d| {
                let a = f64::from(d).to_radians();
                (l.radius_m * a.cos(), l.radius_m * a.sin())
            })
            .collect();
        chart.draw_series(LineSeries::new(circle, ShapeStyle::from(&BLACK).stroke_width(2))).map_err(e)?;
    }
    let blue = RGBColor(31, 119, 180);
    chart
        .draw_series(l.vehicles.iter().map(|&((x, y), _)| Circle::new((x, y), 4, blue.filled())))
        .map_err(e)?
        .label(format!("vehicles at t = 0 ({})", l.vehicles.len()))
        .legend(move |(x, y)| Circle::new((x + 10, y), 4, blue.filled()));
    let arrow = r * 0.04;
    chart
        .draw_series(l.vehicles.iter().map(|&((x, y), (vx, vy))| {
            let s = (vx * vx + vy * vy).sqrt().max(1e-9);
            PathElement::new(
                vec![(x, y), (x + arrow * vx / s, y + arrow * vy / s)],
                ShapeStyle::from(&blue).stroke_width(2),
            )
        }))
        .map_err(e)?;
    let red = RGBColor(214, 39, 40);
    let sq = r * 0.025;
    chart
        .draw_series(l.rsus.iter().map(|&(x, y)| Rectangle::new([(x - sq, y - sq), (x + sq, y + sq)], red.filled())))
        .map_err(e)?
        .label(format!("RSUs ({})", l.rsus.len()))
        .legend(move |(x, y)| Rectangle::new([(x + 5, y - 5), (x + 15, y + 5)], red.filled()));
    finish(&mut chart, &root, SeriesLabelPosition::UpperRight)
}

/// Draw the layout to `path` (`.png` or `.svg`).
pub fn render_layout(l: &Layout, path: &Path) -> Result<()> {
    font();
    match path.extension().and_then(|x| x.to_str()) {
        Some("png") => draw_layout(BitMapBackend::new(path, (800, 800)).into_drawing_area(), l),
        Some("svg") => draw_layout(SVGBackend::new(path, (800, 800)).into_drawing_area(), l),
        _ => Err(anyhow!("--out {}: the layout is written as .png or .svg", path.display())),
    }
}
