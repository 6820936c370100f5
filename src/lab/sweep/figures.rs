//! The figures of a sweep (PNG and SVG each): the paper's Fig. 2 (BLR vs vehicles per
//! radius, the delay CDF, BLR vs radius), PRR vs distance, the loss by cause, the
//! per-vehicle-count means of CBR, beacon rate, RSU power and delay, and the compared
//! systems side by side.

use super::{group, mean_ci95, GroupKey, PointResult, SweepConfig};
use crate::lab::plot::{palette, render, Chart, Series};
use std::collections::BTreeMap;
use std::path::Path;

/// The variants that are whole systems rather than ablations, compared side by side.
const SYSTEMS: &[&str] = &["adaptive", "baseline", "dcc-reactive", "dcc-adaptive", "cv2x-sps"];

/// Per-vehicle-count charts: file, summary path, y label, scale, title.
const PER_VEHICLE_METRICS: &[(&str, &str, &str, f64, &str)] = &[
    ("cbr_vs_vehicles", "/cbr_mean", "channel busy ratio", 1.0, "Channel busy ratio (-85 dBm) vs vehicles"),
    ("beacon_rate_vs_vehicles", "/mean_beacon_rate_hz", "beacon rate [Hz]", 1.0, "Mean beacon rate vs vehicles"),
    ("rsu_power_vs_vehicles", "/mean_rsu_power_dbm", "RSU tx power [dBm]", 1.0, "Mean RSU transmit power vs vehicles"),
    ("delay_p85_vs_vehicles", "/delay_s/p85", "85th percentile delay [ms]", 1e3, "85th percentile delay vs vehicles"),
];

/// A chart's points: (x, mean, half-width of the 95 % CI).
type Points = Vec<(f64, f64, f64)>;

/// The top of a y axis with room above the highest point (and its CI).
fn ymax(series: &[Series], floor: f64) -> f64 {
    series.iter().flat_map(|s| s.points.iter().map(|p| p.1 + p.2)).fold(floor, f64::max) * 1.1
}

/// The age-of-information bin of a point group [m].
fn aoi_bin_m(rs: &[&PointResult]) -> f64 {
    rs.first().map_or(50.0, |x| x.config.metrics.aoi_bin_m)
}

/// Draw every figure of a sweep into `dir` (PNG and SVG each); returns their names.
pub fn figures(results: &[PointResult], sw: &SweepConfig, dir: &Path) -> anyhow::Result<Vec<String>> {
    std::fs::create_dir_all(dir)?;
    let mut f = Figures::new(results, sw, dir);
    f.blr_vs_vehicles()?;
    f.awareness_vs_vehicles()?;
    f.delay_cdf()?;
    f.blr_vs_radius()?;
    f.prr_vs_distance()?;
    f.aoi_vs_distance()?;
    f.causes()?;
    f.per_vehicle()?;
    f.systems()?;
    Ok(f.names)
}

/// What every figure of a sweep draws from.
struct Figures<'a> {
    sw: &'a SweepConfig,
    dir: &'a Path,
    groups: BTreeMap<GroupKey, Vec<&'a PointResult>>,
    /// Vehicle counts and radii, ascending.
    vehicles: Vec<u32>,
    radii: Vec<f64>,
    /// The x range of the charts over vehicle counts.
    xr: (f64, f64),
    /// The paper's MAC if the sweep has it, else its first variant.
    main_variant: &'a str,
    /// Figures drawn so far.
    names: Vec<String>,
}

impl<'a> Figures<'a> {
    fn new(results: &'a [PointResult], sw: &'a SweepConfig, dir: &'a Path) -> Figures<'a> {
        let on_traces = !sw.trace_axis.is_empty();
        let mut vehicles =
            if on_traces { sw.trace_axis.iter().map(|t| t.mean_present).collect() } else { sw.vehicles.clone() };
        vehicles.sort_unstable();
        // A trace point's radius is 0: one group of lines, over the traces.
        let mut radii = if on_traces { vec![0.0] } else { sw.radii_m.clone() };
        radii.sort_by(f64::total_cmp);
        let vmin = f64::from(*vehicles.first().unwrap_or(&0));
        let vmax = f64::from(*vehicles.last().unwrap_or(&1));
        let main_variant =
            if sw.variants.iter().any(|v| v == "adaptive") { "adaptive" } else { sw.variants[0].as_str() };
        Figures {
            sw,
            dir,
            groups: group(results),
            vehicles,
            radii,
            xr: (vmin - 5.0, vmax + 5.0),
            main_variant,
            names: Vec::new(),
        }
    }

    /// Whether the sweep runs on SUMO traces (its x axis: the mean vehicles present).
    fn on_traces(&self) -> bool {
        !self.sw.trace_axis.is_empty()
    }

    /// Where the points of radius `r` are, for a title: "radius 250 m", or the traces.
    fn place(&self, r: f64) -> String {
        if self.on_traces() {
            let labels: Vec<&str> = self.sw.trace_axis.iter().map(|t| t.label.as_str()).collect();
            format!("SUMO traces {}", labels.join(", "))
        } else {
            format!("radius {r} m")
        }
    }

    /// The file-name tag of radius `r`: "250m", or "traces".
    fn tag(&self, r: f64) -> String {
        if self.on_traces() {
            "traces".into()
        } else {
            format!("{r}m")
        }
    }

    /// The x axis of the charts over vehicle counts.
    fn x_label(&self) -> String {
        if self.on_traces() { "vehicles present (mean over the run)" } else { "vehicles" }.into()
    }

    /// How far the distance charts reach at radius `r` [m] (a trace: 1 km).
    fn reach_m(&self, r: f64) -> f64 {
        if self.on_traces() {
            1000.0
        } else {
            2.0 * r
        }
    }

    /// The mean of a summary figure over the seeds of a point, and its CI half-width.
    fn metric(&self, r: f64, v: u32, variant: &str, path: &str) -> Option<(f64, f64)> {
        let rs = self.groups.get(&(r.to_bits(), v, variant.to_string()))?;
        let xs: Vec<f64> =
            rs.iter().filter_map(|x| x.summary.pointer(path).and_then(serde_json::Value::as_f64)).collect();
        (!xs.is_empty()).then(|| mean_ci95(&xs))
    }

    /// One line per variant, in the sweep's order and colours.
    fn per_variant(&self, points: &dyn Fn(&str) -> Points) -> Vec<Series> {
        self.sw
            .variants
            .iter()
            .enumerate()
            .map(|(i, variant)| Series {
                name: variant.clone(),
                points: points(variant),
                color: palette(i),
                markers: true,
            })
            .collect()
    }

    /// One line per variant of the points at radius `r` and `v` vehicles (variants
    /// without points left out), from all their seeds at once.
    fn pooled(&self, r: f64, v: u32, markers: bool, points: &dyn Fn(&[&PointResult]) -> Points) -> Vec<Series> {
        self.sw
            .variants
            .iter()
            .enumerate()
            .filter_map(|(i, variant)| {
                let rs = self.groups.get(&(r.to_bits(), v, variant.clone()))?;
                Some(Series { name: variant.clone(), points: points(rs), color: palette(i), markers })
            })
            .collect()
    }

    /// A chart over the vehicle counts, legend upper left, no marker lines.
    fn vehicles_chart(&self, title: String, y_label: &str, y_range: (f64, f64), series: Vec<Series>) -> Chart {
        Chart {
            title,
            x_label: self.x_label(),
            y_label: y_label.into(),
            x_range: self.xr,
            y_range,
            series,
            hlines: vec![],
            vlines: vec![],
            legend_upper_left: true,
        }
    }

    /// BLR vs vehicles, per radius (the paper's Fig. 2a, 2b), all variants.
    fn blr_vs_vehicles(&mut self) -> anyhow::Result<()> {
        for &r in &self.radii {
            let series = self.per_variant(&|variant| {
                self.vehicles
                    .iter()
                    .filter_map(|&v| {
                        self.metric(r, v, variant, "/blr").map(|(m, h)| (f64::from(v), m * 100.0, h * 100.0))
                    })
                    .collect()
            });
            let name = format!("blr_vs_vehicles_{}", self.tag(r));
            render(
                &Chart {
                    title: format!("Beacon loss rate, {} (mean, 95 % CI over seeds)", self.place(r)),
                    x_label: self.x_label(),
                    y_label: "BLR [%]".into(),
                    x_range: self.xr,
                    y_range: (0.0, ymax(&series, 1.0)),
                    series,
                    hlines: vec![(1.0, "1 %".into())],
                    vlines: vec![],
                    legend_upper_left: true,
                },
                &self.dir.join(&name),
            )?;
            self.names.push(name);
        }
        Ok(())
    }

    /// What each vehicle learns of each neighbour: beacons delivered within the
    /// awareness range per neighbour per second vs vehicles, per radius, all variants.
    /// Beside the BLR, it does not reward a system for sending less.
    fn awareness_vs_vehicles(&mut self) -> anyhow::Result<()> {
        for &r in &self.radii {
            let path = "/awareness/delivered_per_neighbour_hz";
            let series = self.per_variant(&|variant| {
                self.vehicles
                    .iter()
                    .filter_map(|&v| self.metric(r, v, variant, path).map(|(m, h)| (f64::from(v), m, h)))
                    .collect()
            });
            let name = format!("awareness_vs_vehicles_{}", self.tag(r));
            let chart = self.vehicles_chart(
                format!("Beacons delivered per neighbour per second in the awareness range, {}", self.place(r)),
                "delivered [1/s per neighbour]",
                (0.0, ymax(&series, 1.0)),
                series,
            );
            render(&chart, &self.dir.join(&name))?;
            self.names.push(name);
        }
        Ok(())
    }

    /// The 99th percentile of the peak age of information vs the distance of the
    /// update, at the largest vehicle count, per radius, all variants (mean over seeds).
    fn aoi_vs_distance(&mut self) -> anyhow::Result<()> {
        let v = self.vehicles.last().copied().unwrap_or(80);
        for &r in &self.radii {
            let series = self.pooled(r, v, true, &|rs| {
                let mut bins: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
                for x in rs {
                    let rows = x.summary.pointer("/peak_aoi_by_distance").and_then(serde_json::Value::as_array);
                    for row in rows.into_iter().flatten() {
                        let at = |p: &str| row.pointer(p).and_then(serde_json::Value::as_f64);
                        if let (Some(d), Some(p99), Some(n)) =
                            (at("/distance_from_m"), at("/peak_aoi_s/p99"), at("/updates"))
                        {
                            if n >= 20.0 && d < self.reach_m(r) {
                                bins.entry(d.to_bits()).or_default().push(p99 * 1e3);
                            }
                        }
                    }
                }
                let bin = aoi_bin_m(rs);
                bins.into_iter()
                    .map(|(d, xs)| {
                        let (m, h) = mean_ci95(&xs);
                        (f64::from_bits(d) + bin / 2.0, m, h)
                    })
                    .collect()
            });
            let name = format!("peak_aoi_vs_distance_{}", self.tag(r));
            render(
                &Chart {
                    title: format!("Peak age of information (p99) vs distance, {}, {v} vehicles", self.place(r)),
                    x_label: "transmitter-receiver distance [m]".into(),
                    y_label: "peak AoI p99 [ms]".into(),
                    x_range: (0.0, self.reach_m(r)),
                    y_range: (0.0, ymax(&series, 100.0)),
                    series,
                    hlines: vec![],
                    vlines: vec![],
                    legend_upper_left: true,
                },
                &self.dir.join(&name),
            )?;
            self.names.push(name);
        }
        Ok(())
    }

    /// Delay CDF per vehicle count at the largest radius (Fig. 2c).
    fn delay_cdf(&mut self) -> anyhow::Result<()> {
        let r = *self.radii.last().unwrap_or(&1000.0);
        let series: Vec<Series> = self
            .vehicles
            .iter()
            .enumerate()
            .filter_map(|(i, &v)| {
                let rs = self.groups.get(&(r.to_bits(), v, self.main_variant.to_string()))?;
                let n = rs.iter().map(|x| x.delay_cdf.len()).min()?;
                let pts = (0..n)
                    .map(|k| (k as f64 * 1e-3, rs.iter().map(|x| x.delay_cdf[k]).sum::<f64>() / rs.len() as f64, 0.0))
                    .collect();
                Some(Series { name: format!("{v} vehicles"), points: pts, color: palette(i), markers: false })
            })
            .collect();
        let name = format!("delay_cdf_{}", self.tag(r));
        render(
            &Chart {
                title: format!("Delay CDF of delivered beacons, {}, {}", self.place(r), self.main_variant),
                x_label: "delay [s]".into(),
                y_label: "CDF".into(),
                x_range: (0.0, 0.6),
                y_range: (0.0, 1.02),
                series,
                hlines: vec![(0.85, "0.85".into())],
                vlines: vec![(0.35, "0.35 s".into())],
                legend_upper_left: false,
            },
            &self.dir.join(&name),
        )?;
        self.names.push(name);
        Ok(())
    }

    /// BLR vs radius at the largest vehicle count (Fig. 2d).
    fn blr_vs_radius(&mut self) -> anyhow::Result<()> {
        if self.on_traces() {
            return Ok(());
        }
        let v = self.vehicles.last().copied().unwrap_or(80);
        let series = self.per_variant(&|variant| {
            self.radii
                .iter()
                .filter_map(|&r| self.metric(r, v, variant, "/blr").map(|(m, h)| (r, m * 100.0, h * 100.0)))
                .collect()
        });
        let rmax = *self.radii.last().unwrap_or(&1000.0);
        render(
            &Chart {
                title: format!("Beacon loss rate vs radius, {v} vehicles"),
                x_label: "radius [m]".into(),
                y_label: "BLR [%]".into(),
                x_range: (0.0, rmax * 1.08),
                y_range: (0.0, ymax(&series, 1.0)),
                series,
                hlines: vec![],
                vlines: vec![],
                legend_upper_left: true,
            },
            &self.dir.join("blr_vs_radius"),
        )?;
        self.names.push("blr_vs_radius".into());
        Ok(())
    }

    /// PRR vs distance at the largest vehicle count, per radius, all variants pooled over seeds.
    fn prr_vs_distance(&mut self) -> anyhow::Result<()> {
        let v = self.vehicles.last().copied().unwrap_or(80);
        for &r in &self.radii {
            let series = self.pooled(r, v, false, &|rs| {
                let mut bins: BTreeMap<u64, (u64, u64)> = BTreeMap::new();
                for x in rs {
                    for &(d, a, ok) in &x.prr {
                        let e = bins.entry(d.to_bits()).or_default();
                        e.0 += a;
                        e.1 += ok;
                    }
                }
                let mut pts: Vec<(f64, f64, f64)> = bins
                    .into_iter()
                    .filter(|(_, (a, _))| *a >= 20)
                    .map(|(d, (a, ok))| (f64::from_bits(d) + 5.0, ok as f64 / a as f64, 0.0))
                    .collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                pts
            });
            let name = format!("prr_vs_distance_{}", self.tag(r));
            render(
                &Chart {
                    title: format!("Packet reception ratio vs distance, {}, {v} vehicles", self.place(r)),
                    x_label: "transmitter-receiver distance [m]".into(),
                    y_label: "PRR".into(),
                    x_range: (0.0, self.reach_m(r)),
                    y_range: (0.0, 1.02),
                    series,
                    hlines: vec![],
                    vlines: vec![],
                    legend_upper_left: false,
                },
                &self.dir.join(&name),
            )?;
            self.names.push(name);
        }
        Ok(())
    }

    /// Where the loss comes from: the BLR of the main variant split by the cause of each
    /// lost pair (they add up to the BLR), per radius.
    fn causes(&mut self) -> anyhow::Result<()> {
        const CAUSES: &[(&str, &str)] = &[
            ("SINR collision", "sinr_collision"),
            ("receiver busy", "receiver_busy"),
            ("half duplex", "half_duplex"),
            ("below SNR", "below_snr"),
            ("never sent", "never_sent"),
            ("late", "late"),
        ];
        for &r in &self.radii {
            let mut series: Vec<Series> = CAUSES
                .iter()
                .enumerate()
                .map(|(i, (label, key))| {
                    let points = self
                        .vehicles
                        .iter()
                        .filter_map(|&v| {
                            let rs = self.groups.get(&(r.to_bits(), v, self.main_variant.to_string()))?;
                            let share = |x: &PointResult| {
                                let lost = x.summary.pointer(&format!("/drop_causes/{key}"))?.as_f64()?;
                                let intended = x.summary.pointer("/pairs/intended")?.as_f64()?;
                                (intended > 0.0).then(|| lost / intended * 100.0)
                            };
                            let xs: Vec<f64> = rs.iter().filter_map(|x| share(x)).collect();
                            (!xs.is_empty()).then(|| {
                                let (m, h) = mean_ci95(&xs);
                                (f64::from(v), m, h)
                            })
                        })
                        .collect();
                    Series { name: label.to_string(), points, color: palette(i), markers: true }
                })
                .collect();
            series.push(Series {
                name: "BLR (all causes)".into(),
                points: self
                    .vehicles
                    .iter()
                    .filter_map(|&v| {
                        self.metric(r, v, self.main_variant, "/blr").map(|(m, h)| (f64::from(v), m * 100.0, h * 100.0))
                    })
                    .collect(),
                color: palette(7),
                markers: false,
            });
            let name = format!("blr_causes_{}", self.tag(r));
            let title = format!("Lost pairs by cause, {}, {} (% of intended pairs)", self.place(r), self.main_variant);
            let y_range = (0.0, ymax(&series, 0.1));
            render(
                &self.vehicles_chart(title, "share of intended pairs lost [%]", y_range, series),
                &self.dir.join(&name),
            )?;
            self.names.push(name);
        }
        Ok(())
    }

    /// CBR, beacon rate, RSU power and p85 delay vs vehicles: the main variant and the
    /// baseline at each radius.
    fn per_vehicle(&mut self) -> anyhow::Result<()> {
        let shown: Vec<&str> =
            [self.main_variant, "baseline"].into_iter().filter(|v| self.sw.variants.iter().any(|x| x == v)).collect();
        for &(file, path, ylabel, scale, title) in PER_VEHICLE_METRICS {
            let mut series = Vec::new();
            for (j, variant) in shown.iter().enumerate() {
                for (i, &r) in self.radii.iter().enumerate() {
                    series.push(Series {
                        name: if self.on_traces() { variant.to_string() } else { format!("{variant}, {r} m") },
                        points: self
                            .vehicles
                            .iter()
                            .filter_map(|&v| {
                                self.metric(r, v, variant, path).map(|(m, h)| (f64::from(v), m * scale, h * scale))
                            })
                            .collect(),
                        color: palette(i + 4 * j),
                        markers: true,
                    });
                }
            }
            let lo = if path == "/mean_rsu_power_dbm" { 15.0 } else { 0.0 };
            let y_range = (lo, ymax(&series, lo + 1.0));
            render(&self.vehicles_chart(title.into(), ylabel, y_range, series), &self.dir.join(file))?;
            self.names.push(file.into());
        }
        Ok(())
    }

    /// The systems compared on the same trajectories (the paper's MAC, plain 802.11p,
    /// ETSI DCC, C-V2X): CBR, beacon rate and p85 delay per radius, one line each.
    fn systems(&mut self) -> anyhow::Result<()> {
        let compared: Vec<(usize, &str)> = self
            .sw
            .variants
            .iter()
            .enumerate()
            .filter(|(_, v)| SYSTEMS.contains(&v.as_str()))
            .map(|(i, v)| (i, v.as_str()))
            .collect();
        if compared.len() > 2 {
            for &r in &self.radii {
                for &(file, path, ylabel, scale, title) in PER_VEHICLE_METRICS {
                    if path == "/mean_rsu_power_dbm" {
                        continue;
                    }
                    let series: Vec<Series> = compared
                        .iter()
                        .map(|&(i, variant)| Series {
                            name: variant.to_string(),
                            points: self
                                .vehicles
                                .iter()
                                .filter_map(|&v| {
                                    self.metric(r, v, variant, path).map(|(m, h)| (f64::from(v), m * scale, h * scale))
                                })
                                .collect(),
                            color: palette(i),
                            markers: true,
                        })
                        .collect();
                    let name = format!("systems_{file}_{}", self.tag(r));
                    let y_range = (0.0, ymax(&series, 0.1));
                    render(
                        &self.vehicles_chart(format!("{title}, {}", self.place(r)), ylabel, y_range, series),
                        &self.dir.join(&name),
                    )?;
                    self.names.push(name);
                }
            }
        }
        Ok(())
    }
}
